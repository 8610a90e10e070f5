#pragma once
// Joint servo: target angles -> hinge speed commands (rad/s), the last step before the effector
// writer.
//
// Latency: the command answered to the perception at t acts from t + 0.02 to t + 0.04 (it first
// shows at t + 0.04), while the previous command still moves the joint until t + 0.02. The
// servo therefore works on the PREDICTED angle, where the joint is when its command takes over,
//   predicted = angle + kCycle_s x previous speed,
//   speed     = gain x (target - predicted), clamped to the joint's maximum speed.
// For a still target the predicted error then shrinks by (1 - gain kCycle_s) per cycle: no
// overshoot for gain <= 1 / kCycle_s = 50 /s, which reaches the target with one command (a
// servo on the measured angle alone oscillates above 12.5 /s, since its closed loop
// e[k+2] = e[k+1] - gain kCycle_s e[k] has complex poles there).
//
// What it does at a joint limit. The server clamps the speed to the joint's maximum and gives
// it to the hinge motor only if the joint is strictly inside its limits: a command that arrives
// while the joint is at or past a limit is DROPPED, and the last accepted speed persists. A servo
// that drives a joint into its stop can therefore leave the motor pushing into the stop with no
// way to take the command back until something moves the joint. So this servo never drives a
// joint into a stop by its own commands:
//   1. the target is clamped to [lower + margin, upper - margin] (the "inner" range);
//   2. it caps a speed towards a limit so that one cycle of it, starting at the predicted
//      angle, ends inside the inner range:
//      speed <= (upper - margin - predicted) / kCycle_s (and symmetrically), never below 0 in
//      that direction. The joint then stays strictly inside its limits, so the server accepts
//      the next command too;
//   3. a joint found at or past a limit (pushed or bounced there) gets a speed pointing back
//      inside (its predicted angle is the measured one: the command in flight meets the stop
//      and is dropped). The server drops it while the joint sits on the stop, but it is the right
//      command as soon as the joint leaves the stop; the joint is flagged in at_limit.
// Joints the robot type does not have (the toes of types 0-3) get speed 0.
//
// Allocation-free; all arrays are fixed size.

#include <bitset>
#include <cstddef>

#include "strider/common/joints.hpp"
#include "strider/common/params.hpp"
#include "strider/protocol/effector_command.hpp"
#include "strider/robot/robot_model.hpp"

namespace strider::control {

// Per-joint constants, from the robot data (robot::RobotModel's hinges).
struct JointServoLimits {
  std::size_t joint_count = kJointCountNoToes;  // joints [0, joint_count) exist
  JointArray<double> lower_rad{};
  JointArray<double> upper_rad{};
  JointArray<double> max_speed_rad_s{};
};
// The robot type's hinges: its joint count, stops and max speeds.
JointServoLimits servo_limits(const robot::RobotModel& model);

struct JointServoParams {
  double gain_per_s = 0.0;        // speed per unit of angle error
  double limit_margin_rad = 0.0;  // targets and predicted angles stay this far inside each limit
};
// Declares gain_per_s and limit_margin_deg in `block`.
void declare_block(params::Block& block, JointServoParams& p);

struct JointServoOutput {
  JointArray<double> speed_rad_s{};
  std::bitset<kJointCount> at_limit;     // the joint was at or past a limit
  std::bitset<kJointCount> speed_capped; // the speed was reduced by the max speed or a limit
};

struct JointServoInput {
  JointArray<double> angle_rad{};             // measured (Perception)
  JointArray<double> target_rad{};            // desired
  JointArray<double> previous_speed_rad_s{};  // the speeds sent last cycle (still in flight)
};

// One servo step for every joint of the type.
JointServoOutput servo_step(const JointServoInput& in, const JointServoLimits& limits, const JointServoParams& params);

// The same for one joint (exposed for tests and for callers servoing a subset).
struct JointSpeed {
  double speed_rad_s = 0.0;
  bool at_limit = false;
  bool capped = false;
};
struct JointState {
  double angle_rad = 0.0;
  double target_rad = 0.0;
  double previous_speed_rad_s = 0.0;
};
JointSpeed servo_joint(const JointState& joint, double lower_rad, double upper_rad, double max_speed_rad_s,
                       const JointServoParams& params);

// The servo of one robot with its memory: the speeds it sent last cycle (still in flight when the
// next perception arrives) and the command it writes. Whoever owns the joints owns one (the
// motion stage; a walk-only loop such as a scenario's).
class JointServo {
 public:
  JointServo(const JointServoLimits& limits, const JointServoParams& params);

  // Speeds from the measured angles towards the targets at gain_per_s (the params' margin).
  const protocol::EffectorCommand& step(const JointArray<double>& angle_rad, const JointArray<double>& target_rad,
                                        double gain_per_s);
  // The joint speeds of the last step (its at-limit and capped flags).
  const JointServoOutput& output() const { return out_; }
  const JointServoLimits& limits() const { return limits_; }

 private:
  JointServoLimits limits_;
  JointServoParams params_;
  JointServoInput in_;
  JointServoOutput out_;
  protocol::EffectorCommand command_;
};

}  // namespace strider::control
