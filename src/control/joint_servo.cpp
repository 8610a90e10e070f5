#include "strider/control/joint_servo.hpp"

#include <algorithm>
#include <cmath>

#include "strider/common/units.hpp"

namespace strider::control {

JointServoLimits servo_limits(const robot::RobotModel& model) {
  JointServoLimits l;
  l.joint_count = model.joint_count();
  for (std::size_t j = 0; j < model.joint_count(); ++j) {
    const robot::Hinge& h = model.hinge(joint_at(j));
    l.lower_rad[j] = h.lower_rad;
    l.upper_rad[j] = h.upper_rad;
    l.max_speed_rad_s[j] = h.max_speed_rad_s;
  }
  return l;
}

void declare_block(params::Block& block, JointServoParams& p) {
  block.real("gain_per_s", p.gain_per_s,
             {.unit = params::kPerSecond, .def = 40.0, .min = 0.0, .max = 50.0,
              .doc = "Servo gain: hinge speed = gain x (target - predicted angle); 50 /s (1 / cycle) reaches a still target in one command."});
  block.real("limit_margin_deg", p.limit_margin_rad,
             {.unit = params::kDegrees, .def = 0.5, .min = 0.0, .max = 10.0,
              .doc = "Targets and predicted angles are kept this far inside each joint limit."});
}

JointSpeed servo_joint(const JointState& joint, double lower_rad, double upper_rad, double max_speed_rad_s,
                       const JointServoParams& params) {
  JointSpeed out;
  const double angle = joint.angle_rad;
  if (!std::isfinite(angle) || !std::isfinite(joint.target_rad) || !std::isfinite(joint.previous_speed_rad_s)) {
    out.capped = true;
    return out;  // no measurement or no target: hold still
  }
  const double margin = std::min(params.limit_margin_rad, 0.5 * (upper_rad - lower_rad));
  const double inner_lower = lower_rad + margin;
  const double inner_upper = upper_rad - margin;
  out.at_limit = angle <= lower_rad || angle >= upper_rad;

  // Where the joint is when this command takes over from the one in flight (which the server
  // drops if the joint is at a limit when it arrives: there, the angle itself).
  const double predicted = out.at_limit ? angle : angle + kCycle_s * joint.previous_speed_rad_s;
  const double wanted = params.gain_per_s * (joint.target_rad - predicted);
  const double target = std::clamp(joint.target_rad, inner_lower, inner_upper);
  double speed = std::clamp(params.gain_per_s * (target - predicted), -max_speed_rad_s, max_speed_rad_s);
  // One cycle of this command must end inside the inner range.
  if (speed > 0.0) speed = std::min(speed, std::max(0.0, inner_upper - predicted) / kCycle_s);
  if (speed < 0.0) speed = std::max(speed, -std::max(0.0, predicted - inner_lower) / kCycle_s);
  out.speed_rad_s = speed;
  out.capped = speed != wanted;
  return out;
}

JointServoOutput servo_step(const JointServoInput& in, const JointServoLimits& limits, const JointServoParams& params) {
  JointServoOutput out;
  const std::size_t n = std::min(limits.joint_count, kJointCount);
  for (std::size_t i = 0; i < n; ++i) {
    const JointSpeed s = servo_joint({in.angle_rad[i], in.target_rad[i], in.previous_speed_rad_s[i]},
                                     limits.lower_rad[i], limits.upper_rad[i], limits.max_speed_rad_s[i], params);
    out.speed_rad_s[i] = s.speed_rad_s;
    out.at_limit[i] = s.at_limit;
    out.speed_capped[i] = s.capped;
  }
  return out;
}

JointServo::JointServo(const JointServoLimits& limits, const JointServoParams& params)
    : limits_(limits), params_(params) {
  for (std::size_t j = 0; j < limits_.joint_count; ++j) command_.set_speed(joint_at(j), 0.0);
}

const protocol::EffectorCommand& JointServo::step(const JointArray<double>& angle_rad,
                                                  const JointArray<double>& target_rad, double gain_per_s) {
  in_.angle_rad = angle_rad;
  in_.target_rad = target_rad;
  in_.previous_speed_rad_s = out_.speed_rad_s;
  JointServoParams p = params_;
  p.gain_per_s = gain_per_s;
  out_ = servo_step(in_, limits_, p);
  for (std::size_t j = 0; j < limits_.joint_count; ++j) command_.set_speed(joint_at(j), out_.speed_rad_s[j]);
  return command_;
}

}  // namespace strider::control
