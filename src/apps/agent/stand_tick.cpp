#include "stand_tick.hpp"

namespace strider::agent {

StandTick::StandTick(const PostureParams& posture, const control::JointServoLimits& limits)
    : posture_(posture), limits_(limits) {
  in_.target_rad = posture_.angle_rad;
}

protocol::EffectorCommand StandTick::step(const protocol::Perception& perception) {
  for (std::size_t i = 0; i < kJointCount; ++i)
    if (perception.joint_present[i]) in_.angle_rad[i] = perception.joint_angle_rad[i];
  in_.previous_speed_rad_s = last_.speed_rad_s;
  last_ = control::servo_step(in_, limits_, posture_.servo);

  protocol::EffectorCommand cmd;
  for (std::size_t i = 0; i < limits_.joint_count && i < kJointCount; ++i) cmd.set_speed(joint_at(i), last_.speed_rad_s[i]);
  return cmd;
}

}  // namespace strider::agent
