#pragma once
// Direct arm joint targets for the arm planner: shoulder pitch, shoulder roll, elbow yaw and
// elbow roll per side, clamped to the joint limits of the robot model.
//
// Signs are SimSpark's (robot_model.hpp): shoulder pitch + raises the arm (0 = arm pointing
// forward); shoulder roll, elbow yaw and elbow roll have the same axis on both sides, so the
// mirror image of a left arm pose has the same pitch and the opposite roll/yaw angles
// (mirrored()). Limits (FACTS.md): shoulder pitch +-120 deg, shoulder roll L [-1, 95] R [-95, 1],
// elbow yaw +-120, elbow roll L [-90, 1] R [-1, 90] deg.

#include "strider/common/joints.hpp"
#include "strider/robot/robot_model.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>

namespace strider::robot {

struct ArmAngles {
  double shoulder_pitch_rad = 0.0;
  double shoulder_roll_rad = 0.0;
  double elbow_yaw_rad = 0.0;
  double elbow_roll_rad = 0.0;
};

// The same posture on the other side.
constexpr ArmAngles mirrored(const ArmAngles& a) {
  return {a.shoulder_pitch_rad, -a.shoulder_roll_rad, -a.elbow_yaw_rad, -a.elbow_roll_rad};
}

// The arm joints' limits, in arm_joints(side) order, built once from the model.
struct ArmTargetModel {
  std::array<std::array<double, 4>, 2> lower_rad{};  // [side][joint], side 0 left, 1 right
  std::array<std::array<double, 4>, 2> upper_rad{};
};

inline ArmTargetModel make_arm_target_model(const RobotModel& model) {
  ArmTargetModel m;
  for (const Side side : {Side::Left, Side::Right}) {
    const auto s = static_cast<std::size_t>(side == Side::Left ? 0 : 1);
    const auto joints = arm_joints(side);
    for (std::size_t i = 0; i < 4; ++i) {
      m.lower_rad[s][i] = model.hinge(joints[i]).lower_rad;
      m.upper_rad[s][i] = model.hinge(joints[i]).upper_rad;
    }
  }
  return m;
}

struct ArmTargetStatus {
  bool limit_clamped = false;  // at least one angle was outside its limits and was clamped
  bool invalid_input = false;  // a non-finite angle (that joint's target is left unchanged)
};

// Writes one arm's targets (clamped) into joint_targets_rad at arm_joints(side).
inline ArmTargetStatus set_arm_targets(const ArmTargetModel& model, Side side, const ArmAngles& a,
                                       JointArray<double>& joint_targets_rad) {
  ArmTargetStatus status;
  const auto s = static_cast<std::size_t>(side == Side::Left ? 0 : 1);
  const auto joints = arm_joints(side);
  const std::array<double, 4> wanted{a.shoulder_pitch_rad, a.shoulder_roll_rad, a.elbow_yaw_rad,
                                     a.elbow_roll_rad};
  for (std::size_t i = 0; i < 4; ++i) {
    if (!std::isfinite(wanted[i])) {
      status.invalid_input = true;
      continue;
    }
    const double clamped = std::clamp(wanted[i], model.lower_rad[s][i], model.upper_rad[s][i]);
    if (clamped != wanted[i]) status.limit_clamped = true;
    joint_targets_rad[strider::index(joints[i])] = clamped;
  }
  return status;
}

}  // namespace strider::robot
