#pragma once
// The walk tick's contracts (walk_engine.hpp): each stage's input and output, in the order of the
// tick. A stage reads only its input struct, the engine's constants and its own state (passed to
// it explicitly), and returns its output; WalkTelemetry is the aggregate of the outputs. What a
// stage deliberately reads of the last cycle comes in PreviousCycle, each value with the reason.
//
// Frames: "plan" is the plan frame of walk_engine.hpp (the current support sole, x along it);
// "odometry" the footstep planner's frame.

#include <Eigen/Core>

#include "strider/common/joints.hpp"
#include "strider/estimation/estimated_state.hpp"
#include "strider/estimation/state_estimator.hpp"
#include "strider/planning/dynamics_model.hpp"
#include "strider/protocol/perception.hpp"
#include "strider/walk/command.hpp"
#include "strider/walk/state_machine.hpp"

namespace strider::walk {

// A pose on the ground plus height, in the plan frame.
struct PlanFoot {
  double x_m = 0.0;
  double y_m = 0.0;
  double z_m = 0.0;
  double yaw_rad = 0.0;
};

// ---- Outputs -------------------------------------------------------------------------------

// The estimate in the plan frame: the LQG's measurement and the safety signals' COM.
struct PlanMeasurement {
  Eigen::Vector3d plan_p_com_m = Eigen::Vector3d::Zero();      // whole-body COM (FK + IMU)
  Eigen::Vector3d plan_v_com_m_s = Eigen::Vector3d::Zero();
  double torso_lean_x_rad = 0.0;         // sagittal lean (pitch), sinusoid_planner.hpp's sign
  double torso_lean_y_rad = 0.0;         // frontal lean to the left
  double torso_lean_x_rate_rad_s = 0.0;  // from the gyro
  double torso_lean_y_rate_rad_s = 0.0;
};

// Heading tracker (heading_tracker.hpp).
struct HeadingOutput {
  double heading_rad = 0.0;            // measured: mean yaw of both soles, world frame of the IMU
  double reference_rad = 0.0;          // the tracker's reference
  double step_angle_rad = 0.0;         // for a step starting this cycle: the command's, corrected by the tracker
};

// The LQG's reference on one axis: x_r and u_r of the hip trajectory (eq. 9).
struct AxisReference {
  planning::StateVector state;
  planning::InputVector input;
};

// Planners: footstep -> ZMP -> swing -> sinusoids -> hip (DESIGN.md's WalkReference).
struct WalkReference {
  Eigen::Vector3d plan_p_com_m = Eigen::Vector3d::Zero();      // the planned COM
  Eigen::Vector3d odometry_p_com_m = Eigen::Vector3d::Zero();  // the same, odometry frame (z as planned)
  Eigen::Vector2d plan_p_zmp_m = Eigen::Vector2d::Zero();      // eq. (7) while stepping
  PlanFoot other_foot;                  // the non-support foot's target
  PlanFoot polygon_foot;                // the support polygon's other sole: the landing place in
                                        // SingleSupport, else other_foot
  double torso_lean_x_rad = 0.0;        // planned (sinusoids)
  double torso_lean_y_rad = 0.0;
  double left_arm_swing_rad = 0.0;      // sinusoids; 0 unless stepping
  double right_arm_swing_rad = 0.0;
  AxisReference x, y;                   // the LQGs' references (stepping only)
  Eigen::Vector2d odometry_p_step_end_m = Eigen::Vector2d::Zero();  // x_f of eq. (9) (stepping only)
  double com_height_offset_m = 0.0;     // the policy's COM-height offset in this plan
  double nominal_com_height_m = 0.0;    // this plan's COM height without that offset
  double step_angle_rad = 0.0;          // the angle the footstep planner got at the last step start
  int recovery_steps_left = 0;          // steps in place still to come after an Emergency
};

// LQG (section 4): the corrected COM / torso targets for IK.
struct CorrectedTargets {
  Eigen::Vector3d plan_p_com_m = Eigen::Vector3d::Zero();  // to IK
  double torso_lean_x_rad = 0.0;
  double torso_lean_y_rad = 0.0;
  Eigen::Vector2d plan_p_zmp_m = Eigen::Vector2d::Zero();  // the LQG's u (the reference when off)
  bool active = false;                  // the LQG ran (stepping, enabled)
  bool rejected = false;                // it refused this cycle's measurement
  double error_m = 0.0;                 // |estimated COM - reference| (x, y); 0 when off
};

// Leg IK + arm targets (DESIGN.md's JointTargets): the analytical joint targets.
struct JointTargets {
  JointArray<double> angle_rad{};
  bool ik_exact = true;                 // both legs solved without clamping
};

// ---- What a cycle reads of the last one ----------------------------------------------------

struct PreviousCycle {
  WalkPhase phase;            // until the state machine steps, the plan frame is the last one
  // The last plan: its other foot places the measurement and starts an Emergency; its polygon
  // bounds the COM; its COM starts the next (continuity); its x_f and offset start the next step;
  // its steps in place to come zero the command.
  WalkReference reference;
  double com_height_offset_m = 0.0;     // the policy's output, read by the planners (paper, section 7)
  double controller_error_m = 0.0;      // the LQG's, a trigger of the state machine (after its update)
  bool ik_exact = true;                 // a clamped crouch goes no deeper (the IK runs after the plan)
  JointArray<double> joint_angle_rad{}; // measured: the policy's joint speeds are differences
  bool has_joint_angle = false;
  double odometry_yaw_rad = 0.0;        // the feet's mean yaw, odometry frame (the odometry's heading)
};

// ---- Inputs ---------------------------------------------------------------------------------

struct CommandInput {
  const WalkCommand& target;            // the caller's
  bool recovering;                      // steps in place after an Emergency: the zero command
};

struct MeasureInput {
  const estimation::EstimatedState& estimate;
  const Eigen::Vector3d& torso_gyro_rad_s;
  Side plan_support;                    // the plan frame's support foot
  const PlanFoot& plan_other_foot;      // where the plan puts the other foot
};

struct SafetyInput {
  bool walk_requested;                  // the caller's, after the start-up
  const WalkCommand& command;
  const estimation::EstimatedState& estimate;
  const Eigen::Vector3d& torso_gyro_rad_s;
  const PlanMeasurement& measured;      // in the last plan frame
  const PreviousCycle& previous;
};

struct HeadingInput {
  const WalkPhase& phase;
  const WalkCommand& command;
  const estimation::EstimatedState& estimate;
  const estimation::EstimatorInput& sensed;  // the soles' orientation in the torso
  bool recovering;                      // a step in place keeps the command's angle
};

struct PlanInput {
  const WalkPhase& phase;
  const WalkCommand& command;
  double step_angle_rad;                // HeadingOutput's
  bool recovering;
  const PreviousCycle& previous;
};

struct ControlInput {
  const WalkPhase& phase;
  const WalkReference& reference;
  const PlanMeasurement& measured;      // in this plan's frame
};

struct TargetsInput {
  Side support;
  const WalkReference& reference;       // the other foot, the arm swing
  const CorrectedTargets& corrected;    // the COM and the torso lean
};

struct ResidualInput {
  const protocol::Perception& perception;
  const WalkCommand& command;
  const JointTargets& targets;
  double nominal_com_height_m;
  const PreviousCycle& previous;
};

}  // namespace strider::walk
