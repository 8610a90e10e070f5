#pragma once
// The agent's tick until the walking engine replaces it: Perception -> EffectorCommand, holding
// the standing posture of params/posture.yaml through the joint servo. One call per cycle,
// allocation-free.

#include "agent_config.hpp"
#include "strider/control/joint_servo.hpp"
#include "strider/protocol/effector_command.hpp"
#include "strider/protocol/perception.hpp"

namespace strider::agent {

class StandTick {
 public:
  StandTick(const PostureParams& posture, const control::JointServoLimits& limits);

  // Hinge speeds for every joint of the robot type. A joint missing from the perception keeps
  // its last measured angle.
  protocol::EffectorCommand step(const protocol::Perception& perception);

  const control::JointServoOutput& last_output() const { return last_; }

 private:
  PostureParams posture_;
  control::JointServoLimits limits_;
  control::JointServoInput in_;
  control::JointServoOutput last_;
};

}  // namespace strider::agent
