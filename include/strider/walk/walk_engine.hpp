#pragma once
// The walk tick: one 20 ms cycle of the walking engine, Perception in, EffectorCommand out
// (DESIGN.md, "The data flow of one 20 ms cycle"; paper, section 7 and its figure of the overall
// architecture):
//
//   Perception -> estimate (FK of the measured joints + IMU + foot loads)
//     -> state machine (Idle, Initialize, SingleSupport, DoubleSupport, Emergency)
//     -> heading tracker (heading_tracker.hpp) -> the step angle, closed loop on the IMU
//     -> planners: footstep -> ZMP (eq. 7) -> swing -> sinusoids (eq. 3) -> hip (eq. 9)
//     -> LQG per axis (section 4)  -> corrected COM / torso targets
//     -> leg IK + arm targets      -> the analytical joint targets
//     -> residual policy           -> arm residuals; COM height for the next cycle's planners
//     -> joint servo               -> EffectorCommand (hinge speeds)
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
// Start-up: for the first startup_s the servo runs at startup_servo_gain_per_s and the state
// machine sees no walk request, so a robot spawned or beamed in the zero pose settles into the
// bent-knee stance instead of being thrown into it at the walk's servo gain.
//
// Allocation: everything is built in the constructor (gains, IK constants, workspaces, the
// command); tick() allocates nothing (a test counts operator new).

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

// A pose on the ground plus height, in the plan frame.
struct PlanFoot {
  double x_m = 0.0;
  double y_m = 0.0;
  double z_m = 0.0;
  double yaw_rad = 0.0;
};

// What the tick did, for logs and tests (copied, never allocated).
struct WalkTelemetry {
  WalkPhase phase;
  estimation::EstimatedState estimate;
  SafetySignals safety;
  WalkCommand command;                                      // after the lag filter
  Eigen::Vector3d plan_p_com_reference_m = Eigen::Vector3d::Zero();  // planners' COM
  Eigen::Vector3d plan_p_com_target_m = Eigen::Vector3d::Zero();     // after the LQG (to IK)
  Eigen::Vector3d plan_p_com_measured_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d odometry_p_com_reference_m = Eigen::Vector3d::Zero();  // planners' COM, odometry frame
  Eigen::Vector2d plan_p_zmp_reference_m = Eigen::Vector2d::Zero();
  Eigen::Vector2d plan_p_zmp_commanded_m = Eigen::Vector2d::Zero();  // LQG's u
  PlanFoot other_foot;                                      // the non-support foot's target
  double torso_lean_x_rad = 0.0;                            // targets
  double torso_lean_y_rad = 0.0;
  bool lqg_active = false;
  bool ik_exact = true;                                     // both legs solved without clamping
  JointArray<double> analytical_target_rad{};               // after IK and arm targets
  JointArray<double> joint_target_rad{};                    // after the policy
  double policy_com_height_m = 0.0;                         // for the next cycle
  double heading_rad = 0.0;            // measured (heading_tracker.hpp), world frame of the IMU
  double heading_reference_rad = 0.0;  // the tracker's reference
  double step_angle_rad = 0.0;         // the step angle the footstep planner got at the last step start
  std::uint64_t ticks = 0;
  std::uint64_t ik_clamped = 0;        // cycles with a leg IK reach or limit clamp
  std::uint64_t lqg_rejected = 0;      // measurements the LQG refused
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
  const protocol::EffectorCommand& tick(const protocol::Perception& perception);

  const WalkTelemetry& telemetry() const { return telemetry_; }
  const planning::FeetState& feet() const { return feet_; }
  // The residual policy the tick runs (a trainer swaps its network and sets its exploration
  // between ticks).
  policy::ResidualPolicy& policy() { return policy_; }
  const policy::ResidualPolicy& policy() const { return policy_; }

 private:
  struct AxisReference {
    planning::StateVector state;
    planning::InputVector input;
  };

  void perceive(const protocol::Perception& perception);
  MachineInput machine_input();
  void begin_step(const WalkPhase& phase);
  void plan(const WalkPhase& phase);
  void control(const WalkPhase& phase);
  void solve_targets();
  void apply_policy(const protocol::Perception& perception);
  void servo(const protocol::Perception& perception);

  planning::FootPose to_odometry(const PlanFoot& f) const;
  PlanFoot to_plan(const planning::FootPose& f) const;
  void measure_in_plan_frame();
  double measured_heading_rad() const;  // mean yaw of both soles, attitude filter's world frame

  // Constants.
  WalkEngineConfig config_;
  planning::ZmpParams zmp_params_;        // derived from config_.walk.planners
  planning::SwingParams swing_params_;
  planning::SinusoidParams sinusoid_params_;
  robot::KinematicModel kinematics_;
  std::array<robot::LegIkModel, 2> leg_ik_;
  robot::ArmTargetModel arms_;
  control::JointServoLimits servo_limits_;
  planning::DynamicsModel dynamics_;
  planning::HipModel hip_model_;
  double sole_length_m_ = 0.0;
  double sole_width_m_ = 0.0;

  // Stages with state.
  CommandFilter command_filter_;
  HeadingTracker heading_;
  WalkStateMachine machine_;
  estimation::EstimatorWorkspace estimator_ws_;
  control::LqgController lqg_x_;
  control::LqgController lqg_y_;
  policy::ResidualPolicy policy_;

  // Caller's request.
  WalkCommand command_target_;
  bool walk_requested_ = false;

  // Per-cycle data (preallocated members; nothing is created in tick()).
  robot::FkResult fk_measured_;
  robot::FkResult fk_target_;
  estimation::EstimatorInput estimator_in_;
  planning::FeetState feet_;
  planning::FootPose support_pose_;      // plan frame origin, odometry frame
  planning::FootPose step_support_;      // f_i of the current step
  planning::FootPose step_target_;       // f_{i+1}
  planning::FootPose step_swing_start_;  // the swing foot at lift-off
  Eigen::Vector2d step_x0_m_ = Eigen::Vector2d::Zero();  // COM at the step start, plan frame
  Eigen::Vector2d odometry_step_end_m_ = Eigen::Vector2d::Zero();  // x_f of the step, odometry frame
  bool step_end_valid_ = false;          // the last cycle was a step (its x_f starts the next one)
  Eigen::Vector3d odometry_p_com_reference_m_ = Eigen::Vector3d::Zero();
  Eigen::Vector2d initialize_start_m_ = Eigen::Vector2d::Zero();
  PlanFoot emergency_other_start_;
  Eigen::Vector3d emergency_com_start_m_ = Eigen::Vector3d::Zero();
  double emergency_depth_m_ = 0.0;       // how far Emergency has lowered the COM (< 0: raised)
  bool emergency_depth_capped_ = false;  // the IK clamped during this Emergency: no deeper
  int recovery_steps_left_ = 0;          // steps in place still to come (set on entering Emergency)
  Eigen::Vector3d plan_v_com_measured_m_s_ = Eigen::Vector3d::Zero();
  double measured_lean_x_rad_ = 0.0, measured_lean_y_rad_ = 0.0;
  double measured_lean_x_rate_rad_s_ = 0.0, measured_lean_y_rate_rad_s_ = 0.0;
  double nominal_com_height_m_ = 0.0;   // this cycle's planned height before the policy offset
  double com_height_offset_m_ = 0.0;    // the policy's output of the last cycle
  // While walking the policy's offset is the setpoint of each step (paper, section 8.3: "one
  // variable to define the setpoint of the COM height at each step"): taken at the step's start
  // and approached linearly over its single support (reached in its last cycle), from the offset
  // applied when it began.
  double step_offset_from_m_ = 0.0, step_offset_to_m_ = 0.0;
  double applied_com_height_offset_m_ = 0.0;  // in this cycle's plan
  double controller_error_m_ = 0.0;     // the last cycle's LQG COM estimate - reference
  AxisReference ref_x_, ref_y_;
  planning::SinusoidOutput sinusoids_;
  bool lqg_active_ = false;
  double startup_elapsed_s_ = 0.0;  // time since the first tick
  JointArray<double> previous_angle_rad_{};
  bool has_previous_angle_ = false;
  policy::PolicyInput policy_in_;
  policy::PolicyOutput policy_out_;
  control::JointServoInput servo_in_;
  protocol::EffectorCommand command_;
  WalkTelemetry telemetry_;
};

}  // namespace strider::walk
