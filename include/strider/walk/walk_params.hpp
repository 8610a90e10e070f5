#pragma once
// The walk stage's own parameters (file params/walk_machine.yaml): the state machine's
// Initialize timer and emergency bounds, the command filter, the residual-policy file, the
// joint servo and the state estimator's filters. The
// step and double-support times belong to the planners (params/walk.yaml) and reach the state
// machine as plain numbers (PhaseTimings).

#include <filesystem>
#include <optional>
#include <string>

#include "strider/common/params.hpp"
#include "strider/control/joint_servo.hpp"
#include "strider/estimation/state_estimator.hpp"
#include "strider/walk/heading_tracker.hpp"
#include "strider/walk/state_machine.hpp"

namespace strider::walk {

struct EmergencyParams {
  EmergencyLimits limits;
  double crouch_depth_m = 0.03;  // how far the COM is lowered in Emergency
};

struct WalkMachineParams {
  double startup_s = 1.0;                  // start-up: the servo is gentle, no step
  double startup_servo_gain_per_s = 5.0;   // the servo's gain during start-up
  double initialize_s = 0.4;
  double initialize_shift_fraction = 0.5;  // Initialize moves the COM this part of the way from
                                           // the feet's midpoint to the first support foot
  EmergencyParams emergency;
  double command_time_constant_s = 0.3;
  double command_reversing_time_constant_s = 0.8;
  HeadingTrackerParams heading;  // closed-loop turning (heading_tracker.hpp)
  std::string policy_file;  // empty: no policy, zero residuals; relative paths from the repo root
  double min_com_height_m = 0.15;  // bounds on the COM height the policy may set
  double max_com_height_m = 0.35;
  // Bounds on the LQG's feedback correction of the planned COM and torso lean (per axis): the
  // IK target is the planned next state plus the correction clamped to these.
  double max_com_correction_m = 0.02;
  double max_lean_correction_rad = 0.087;
  control::JointServoParams servo;  // the walk's joint servo (gain, limit margin)
  estimation::EstimatorParams estimator;  // the estimation stage's (attitude, support, COM velocity)
};

void declare_params(params::Block& root, WalkMachineParams& p);

// Where the weights file of walk_machine.policy.file (`file`) is: nullopt when it is empty; a
// relative path is taken from the parameter folder's parent (the repository root for the
// shipped params/). The agent and the scenarios load the policy from it.
std::optional<std::filesystem::path> resolve_policy_path(const std::string& file,
                                                         const std::filesystem::path& params_dir);

}  // namespace strider::walk
