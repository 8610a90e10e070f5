#pragma once
// The residual policy's observation and action layouts (paper, section 8.3, table "State space
// for the stability optimization", and section 7). One fixed order, written once here; the
// trainer and the weights files follow it.
//
// Observation (67 values, all SI, robot frame x forward / y left / z up):
//   block           size  unit     meaning
//   TurnRate          1   rad/s    commanded turn rate alpha, counter-clockwise positive
//   Gyro              3   rad/s    torso angular velocity (x, y, z)
//   Accelerometer     3   m/s^2    torso proper acceleration (x, y, z), +9.81 on z at rest
//   JointAngle       20   rad      measured angle of each observed joint
//   JointSpeed       20   rad/s    measured speed of each observed joint
//   JointTarget      20   rad      target of the analytical controller (after LQG + IK)
// The 20 observed joints are all NAO hinges except the head (hj1, hj2) and the toes (llj7,
// rlj7), in JointId order: 8 arm joints then 12 leg joints (kObservedJoints).
//
// Action (9 values): residuals added to the 8 arm joint targets (left shoulder pitch, shoulder
// roll, elbow yaw, elbow roll, then the same for the right arm; rad), then the COM height offset
// (m) from the planners' nominal COM height, used by the planners in the next cycle.

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string_view>

#include "strider/common/joints.hpp"

namespace strider::policy {

enum class ObservationBlock : std::uint8_t {
  TurnRate, Gyro, Accelerometer, JointAngle, JointSpeed, JointTarget,
};

struct ObservationBlockLayout {
  ObservationBlock block;
  std::size_t offset;  // first index of the block in the observation vector
  std::size_t size;
  std::string_view name;
  std::string_view unit;
};

inline constexpr std::size_t kObservedJointCount = 20;

// The observed joints: every hinge but the head and the toes, in JointId order.
inline constexpr std::array<JointId, kObservedJointCount> kObservedJoints{{
    JointId::LShoulderPitch, JointId::LShoulderRoll, JointId::LElbowYaw, JointId::LElbowRoll,
    JointId::RShoulderPitch, JointId::RShoulderRoll, JointId::RElbowYaw, JointId::RElbowRoll,
    JointId::LHipYawPitch, JointId::LHipRoll, JointId::LHipPitch, JointId::LKnee,
    JointId::LAnklePitch, JointId::LAnkleRoll,
    JointId::RHipYawPitch, JointId::RHipRoll, JointId::RHipPitch, JointId::RKnee,
    JointId::RAnklePitch, JointId::RAnkleRoll,
}};

inline constexpr std::array<ObservationBlockLayout, 6> kObservationLayout{{
    {ObservationBlock::TurnRate, 0, 1, "turn_rate", "rad/s"},
    {ObservationBlock::Gyro, 1, 3, "gyro", "rad/s"},
    {ObservationBlock::Accelerometer, 4, 3, "accelerometer", "m/s^2"},
    {ObservationBlock::JointAngle, 7, kObservedJointCount, "joint_angle", "rad"},
    {ObservationBlock::JointSpeed, 27, kObservedJointCount, "joint_speed", "rad/s"},
    {ObservationBlock::JointTarget, 47, kObservedJointCount, "joint_target", "rad"},
}};

inline constexpr std::size_t kObservationSize = 67;

constexpr const ObservationBlockLayout& layout(ObservationBlock b) {
  return kObservationLayout[static_cast<std::size_t>(b)];
}

// Index of element `i` of block `b` in the observation vector.
constexpr std::size_t observation_index(ObservationBlock b, std::size_t i) {
  return layout(b).offset + i;
}

// Position of a joint in kObservedJoints (nullopt for head and toes).
constexpr std::optional<std::size_t> observed_slot(JointId j) {
  for (std::size_t i = 0; i < kObservedJointCount; ++i)
    if (kObservedJoints[i] == j) return i;
  return std::nullopt;
}

enum class ActionSlot : std::uint8_t {
  LShoulderPitch, LShoulderRoll, LElbowYaw, LElbowRoll,
  RShoulderPitch, RShoulderRoll, RElbowYaw, RElbowRoll,
  ComHeightOffset,
};

inline constexpr std::size_t kArmResidualCount = 8;
inline constexpr std::size_t kActionSize = 9;

// The joint each arm residual is added to, in ActionSlot order.
inline constexpr std::array<JointId, kArmResidualCount> kResidualJoints{{
    JointId::LShoulderPitch, JointId::LShoulderRoll, JointId::LElbowYaw, JointId::LElbowRoll,
    JointId::RShoulderPitch, JointId::RShoulderRoll, JointId::RElbowYaw, JointId::RElbowRoll,
}};

constexpr std::size_t index(ActionSlot a) { return static_cast<std::size_t>(a); }

}  // namespace strider::policy
