#pragma once
// The walk tick: one 20 ms cycle of the walking engine, Perception in, joint targets out
// (DESIGN.md, "The data flow of one 20 ms cycle"; paper, section 7 and its figure of the overall
// architecture):
//
//   stage (state it keeps)                     -> its output (walk_stages.hpp)
//   Perception -> FK of the measured joints, IMU, foot loads -> EstimatorInput
//     -> estimate (filters)                    -> EstimatedState
//     -> command lag filter (filter)           -> WalkCommand
//     -> measure in the last plan frame        -> PlanMeasurement
//     -> safety signals                        -> MachineInput
//     -> state machine (its state)             -> WalkPhase (Idle, Initialize, Single/DoubleSupport, Emergency)
//     -> heading tracker (heading_tracker.hpp) -> HeadingOutput: the step angle, closed loop on the IMU
//     -> planners (feet, step start, Emergency start): footstep -> ZMP (eq. 7) -> swing
//        -> sinusoids (eq. 3) -> hip (eq. 9)   -> WalkReference
//        (a new step: measure again, in its plan frame)
//     -> LQG per axis (section 4) (the LQGs)   -> CorrectedTargets: the COM / torso targets
//     -> leg IK + arm targets (last targets)   -> JointTargets: the analytical joint targets
//     -> residual policy (its network)         -> arm residuals; COM height for the next cycle
//                                              -> WalkOutput: the joint targets and the servo gain
// The joint servo (control::JointServo) is not the walk's: whoever owns the joints runs it (the
// motion stage, motion/motion_stage.hpp, which also puts the head where it wants it).
// Each stage is a function of its input struct (and of its own state, passed to it) returning
// its output; WalkTelemetry holds every output of the last tick. The feedback from one cycle to
// the next (the policy's COM height to the planners, the LQG's error to the safety signals, the
// IK's clamp to the Emergency crouch, the last plan and its frame, the steps in place after an
// Emergency, joint angles) is PreviousCycle, written at the end of the tick: no
// stage reads the last cycle any other way, its own state aside.
//
// Frames. Footsteps live in the odometry frame of the footstep planner (x, y on the ground, yaw;
// its origin is the feet's midpoint at construction). Each cycle is planned and controlled in
// the PLAN FRAME: the current support foot's sole, x along that foot, z up (the estimator's
// levelled support frame, estimated_state.hpp). The LQG axes are the plan frame's x (sagittal)
// and y (frontal). When the support foot changes, the plan frame changes, and both LQGs are
// restarted from the measured state in the new frame (their integrators start empty every step).
// The LQG's x_c is taken to be the whole-body COM (measured by FK + IMU). Its target for the
// next cycle reaches IK as the planned next state plus its feedback correction clamped to
// max_com_correction_m / max_lean_correction_rad (walk_params.hpp): a robot that cannot follow
// the model then meets the controller-error emergency instead of a run-away target.
//
// What each state plans (plan frame):
//   Idle           COM over the feet's midpoint at the nominal height (+ the policy's offset;
//                  height changes are rate limited), feet where they are.
//   Initialize     COM moved smoothly (cosine blend) initialize_shift_fraction of the way from
//                  the midpoint to the first support foot.
//   SingleSupport  on entry: the footstep planner places the swing foot from the filtered walk
//   DoubleSupport  command, its step angle corrected by the heading tracker. Then ZMP, swing
//                  spline, sinusoids and the hip trajectory (x_0 = the COM reference at the step
//                  start, x_f midway between the feet), tracked by the LQG.
//   Emergency      stop stepping: the other foot is lowered to the ground where it is (over the
//                  crouch time), the COM moves to the middle of the feet and is lowered by
//                  crouch_depth_m, or less where the leg IK clamps a joint (the COM then rises
//                  at the Idle rate until the legs reach it), arms at their posture, the LQG is
//                  off (restarted on the next step). The walk after it plans its first two
//                  steps with the zero command (feet back side by side), then the filtered
//                  command rises from zero. See state_machine.hpp for the trigger and the way
//                  back to Idle.
// Torso yaw: half the other foot's yaw (between the feet).
// Start-up: for the first startup_s the walk asks for startup_servo_gain_per_s and the state
// machine sees no walk request, so a robot spawned or beamed in the zero pose settles into the
// bent-knee stance instead of being thrown into it at the walk's servo gain.
//
// Allocation: everything is built in the constructor (gains, IK constants, workspaces); tick()
// allocates nothing (a test counts operator new).

#include <array>
#include <cstdint>
#include <filesystem>
#include <optional>

#include <Eigen/Core>

#include "strider/control/joint_servo.hpp"
#include "strider/control/lqg.hpp"
#include "strider/control/walk_params.hpp"
#include "strider/estimation/state_estimator.hpp"
#include "strider/planning/dynamics_model.hpp"
#include "strider/planning/footstep_planner.hpp"
#include "strider/planning/hip_planner.hpp"
#include "strider/planning/sinusoid_planner.hpp"
#include "strider/planning/swing_planner.hpp"
#include "strider/planning/zmp_planner.hpp"
#include "strider/policy/residual_policy.hpp"
#include "strider/protocol/effector_command.hpp"
#include "strider/protocol/perception.hpp"
#include "strider/robot/arm_targets.hpp"
#include "strider/robot/kinematics.hpp"
#include "strider/robot/leg_ik.hpp"
#include "strider/robot/robot_model.hpp"
#include "strider/walk/command.hpp"
#include "strider/walk/heading_tracker.hpp"
#include "strider/walk/state_machine.hpp"
#include "strider/walk/walk_params.hpp"
#include "strider/walk/walk_stages.hpp"

namespace strider::walk {

struct WalkEngineConfig {
  control::WalkParams walk;             // planners + LQG (params/walk.yaml, the control stage's)
  WalkMachineParams machine;            // params/walk_machine.yaml (with the estimator's)
  robot::ArmAngles left_arm_posture;    // the right arm takes the mirror image
};

// The parameter schemas' defaults (walk, estimator, walk machine with its joint servo); arms hanging by
// the sides.
WalkEngineConfig default_walk_engine_config();

// default_walk_engine_config() with params_dir/walk.yaml and params_dir/walk_machine.yaml loaded
// over it (params::Error names the file and key on any problem). A walk_file (a walk.yaml-like
// file, e.g. params/walk_ga_two_mass.yaml) is read instead of params_dir/walk.yaml.
WalkEngineConfig load_walk_engine_config(const std::filesystem::path& params_dir,
                                         const std::optional<std::filesystem::path>& walk_file = std::nullopt);

// The walk file of a robot type: params_dir/walk_type<T>.yaml where the folder has one (a type
// whose body does not carry the default walk, e.g. type 2's longer legs at the default step),
// else params_dir/walk.yaml.
std::filesystem::path walk_file_for_type(const std::filesystem::path& params_dir, int robot_type);

// What the tick did, for logs and tests (copied, never allocated): each stage's output of the
// last cycle, in the tick's order.
struct WalkTelemetry {
  estimation::EstimatorInput sensed;     // perception: FK of the measured joints, IMU, foot loads
  estimation::EstimatedState estimate;   // estimation
  WalkCommand command;                   // after the lag filter
  PlanMeasurement measured;              // the estimate in the plan frame (a new step's, once planned)
  SafetySignals safety;                  // the state machine's input
  WalkPhase phase;                       // state machine
  HeadingOutput heading;                 // heading tracker
  WalkReference reference;               // planners
  CorrectedTargets control;              // LQG
  JointTargets targets;                  // leg IK + arm targets (the analytical targets)
  policy::PolicyOutput policy;           // residual policy: the servo's targets, the next COM height
  // The walk's odometry of this cycle: the planned COM's displacement (dx, dy) in the frame of the
  // robot's heading before it, and the heading's change (the mean yaw of the feet), from the
  // reference in the footstep planner's odometry frame. Planned, not measured: the robot realises
  // less of it.
  Eigen::Vector3d odometry_delta = Eigen::Vector3d::Zero();
  std::uint64_t ticks = 0;
  std::uint64_t ik_clamped = 0;          // cycles with a leg IK reach or limit clamp
  std::uint64_t lqg_rejected = 0;        // measurements the LQG refused
};

// What the walk asks of the joints each cycle.
struct WalkOutput {
  JointArray<double> target_rad{};  // every joint's target (after the residual policy); the head straight
  double servo_gain_per_s = 0.0;    // the servo gain they are meant for (start-up's soft one, then the walk's)
};

class WalkEngine {
 public:
  // Builds every model, gain and workspace. Throws std::invalid_argument for inconsistent
  // timings (naming them), control::DareError from the LQG design, robot::RobotModelError from
  // the IK model.
  WalkEngine(const robot::RobotModel& model, const WalkEngineConfig& config,
             policy::ResidualPolicy policy = policy::ResidualPolicy());

  // The caller's walk command (smoothed by the lag filter) and whether to walk at all.
  void set_command(const WalkCommand& command, bool walk);

  // One cycle. No heap allocation.
  const WalkOutput& tick(const protocol::Perception& perception);

  const WalkTelemetry& telemetry() const { return telemetry_; }
  const WalkEngineConfig& config() const { return config_; }
  // The standing posture (Idle's joint targets at construction: COM over the feet at the walking
  // height, arms at their posture).
  const JointArray<double>& stance() const { return stance_rad_; }
  const planning::FeetState& feet() const { return planner_.feet; }
  // The residual policy the tick runs (a trainer swaps its network and sets its exploration
  // between ticks).
  policy::ResidualPolicy& policy() { return policy_; }
  const policy::ResidualPolicy& policy() const { return policy_; }

 private:
  // ---- Per-stage state, kept between cycles ----
  // The current step's start values (begin_step's).
  struct StepStart {
    planning::FootPose target;       // f_{i+1}
    planning::FootPose swing_start;  // the swing foot at lift-off
    Eigen::Vector2d plan_x0_m = Eigen::Vector2d::Zero();  // x_0 of eq. (9), plan frame
    // While walking the policy's offset is the setpoint of each step (paper, section 8.3: "one
    // variable to define the setpoint of the COM height at each step"): taken at the step's
    // start and approached linearly over its single support (reached in its last cycle), from
    // the offset applied when it began.
    double com_offset_from_m = 0.0, com_offset_to_m = 0.0;
    double step_angle_rad = 0.0;     // the footstep planner's alpha (before its limits)
  };
  struct EmergencyStart {
    PlanFoot other_foot;             // where the other foot was on entry
    Eigen::Vector3d plan_p_com_m = Eigen::Vector3d::Zero();  // the COM reference on entry
    double depth_m = 0.0;            // how far the crouch has lowered the COM (< 0: raised)
    bool depth_capped = false;       // the IK clamped during this Emergency: no deeper
  };
  struct PlannerState {
    planning::FeetState feet;        // the footstep planner's s (odometry frame)
    planning::FootPose support_pose; // the plan frame's origin, odometry frame
    StepStart step;
    Eigen::Vector2d initialize_start_m = Eigen::Vector2d::Zero();  // COM when Initialize began
    EmergencyStart emergency;
    int recovery_steps_left = 0;     // steps in place still to come (set on entering Emergency)
  };
  struct ControllerState {
    control::LqgController x, y;     // sagittal, frontal
    bool active = false;             // running in this plan frame (restarted at each step)
  };
  struct TargetState {
    JointArray<double> angle_rad{};  // the last targets: a joint given a non-finite target keeps its last
    robot::FkResult fk;              // their FK: the COM offset the next IK starts from
  };

  // ---- Stages: each reads the constants below, its input and its own state ----
  static WalkCommand filter_command(const CommandInput& in, CommandFilter& filter);
  static PlanMeasurement measure(const MeasureInput& in);
  MachineInput machine_input(const SafetyInput& in) const;
  HeadingOutput track_heading(const HeadingInput& in, HeadingTracker& tracker) const;
  WalkReference plan(const PlanInput& in, PlannerState& s) const;
  void begin_step(const PlanInput& in, PlannerState& s) const;  // plan's footstep planner, at a step start
  CorrectedTargets control(const ControlInput& in, ControllerState& s) const;
  JointTargets solve_targets(const TargetsInput& in, TargetState& s) const;
  policy::PolicyOutput apply_policy(const ResidualInput& in, policy::ResidualPolicy& policy) const;

  // ---- Constants ----
  WalkEngineConfig config_;
  planning::ZmpParams zmp_params_;        // derived from config_.walk.planners
  planning::SwingParams swing_params_;
  planning::SinusoidParams sinusoid_params_;
  robot::KinematicModel kinematics_;
  std::array<robot::LegIkModel, 2> leg_ik_;
  robot::ArmTargetModel arms_;
  planning::DynamicsModel dynamics_;
  planning::HipModel hip_model_;
  JointArray<double> stance_rad_{};

  // ---- State ----
  estimation::EstimatorWorkspace estimator_;  // the estimator's filters
  robot::FkResult fk_measured_;               // make_estimator_input's scratch
  CommandFilter command_filter_;
  WalkStateMachine machine_;
  HeadingTracker heading_;
  PlannerState planner_;
  ControllerState controller_;
  TargetState targets_;
  policy::ResidualPolicy policy_;
  double startup_elapsed_s_ = 0.0;  // time since the first tick, up to startup_s

  // The caller's request.
  WalkCommand command_target_;
  bool walk_requested_ = false;

  // ---- The cycle's data ----
  PreviousCycle previous_;           // what the next cycle reads of this one
  WalkOutput output_;
  WalkTelemetry telemetry_;
};

// One cycle of the walk driving the joints alone (a scenario, the trainer, a test; the agent's
// motion stage does this itself): its targets through the caller's servo.
inline const protocol::EffectorCommand& tick_alone(WalkEngine& walk, control::JointServo& servo,
                                                   const protocol::Perception& perception) {
  const WalkOutput& w = walk.tick(perception);
  return servo.step(perception.joint_angle_rad, w.target_rad, w.servo_gain_per_s);
}

}  // namespace strider::walk
