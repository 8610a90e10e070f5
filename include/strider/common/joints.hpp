#pragma once
// The NAO's hinge joints, in one order used everywhere inside Strider (arrays indexed by
// JointId). The names are SimSpark's perceptor (HJ) and effector names.
//
// Sign conventions are SimSpark's (see ../shared/simspark/FACTS.md): hip pitch + moves the
// thigh forward, knee - flexes, ankle pitch + lifts the toes, shoulder pitch + raises the arm
// (0 = arm pointing forward), positive hip roll on both legs shifts the torso to the robot's right.

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string_view>

namespace strider {

enum class JointId : std::uint8_t {
  HeadYaw, HeadPitch,
  LShoulderPitch, LShoulderRoll, LElbowYaw, LElbowRoll,
  RShoulderPitch, RShoulderRoll, RElbowYaw, RElbowRoll,
  LHipYawPitch, LHipRoll, LHipPitch, LKnee, LAnklePitch, LAnkleRoll,
  RHipYawPitch, RHipRoll, RHipPitch, RKnee, RAnklePitch, RAnkleRoll,
  LToe, RToe,  // robot type 4 only
};

inline constexpr std::size_t kJointCount = 24;      // all joints of every type
inline constexpr std::size_t kJointCountNoToes = 22;  // types 0-3

constexpr std::size_t index(JointId j) { return static_cast<std::size_t>(j); }
constexpr JointId joint_at(std::size_t i) { return static_cast<JointId>(i); }

template <typename T>
using JointArray = std::array<T, kJointCount>;

enum class Side : std::uint8_t { Left, Right };

[[nodiscard]] constexpr Side other(Side s) { return s == Side::Left ? Side::Right : Side::Left; }

struct JointNames {
  std::string_view perceptor;  // HJ name, e.g. "llj3"
  std::string_view effector;   // hinge effector name, e.g. "lle3"
  std::string_view label;      // readable, e.g. "LHipPitch"
};

inline constexpr std::array<JointNames, kJointCount> kJointNames{{
    {"hj1", "he1", "HeadYaw"},         {"hj2", "he2", "HeadPitch"},
    {"laj1", "lae1", "LShoulderPitch"}, {"laj2", "lae2", "LShoulderRoll"},
    {"laj3", "lae3", "LElbowYaw"},      {"laj4", "lae4", "LElbowRoll"},
    {"raj1", "rae1", "RShoulderPitch"}, {"raj2", "rae2", "RShoulderRoll"},
    {"raj3", "rae3", "RElbowYaw"},      {"raj4", "rae4", "RElbowRoll"},
    {"llj1", "lle1", "LHipYawPitch"},   {"llj2", "lle2", "LHipRoll"},
    {"llj3", "lle3", "LHipPitch"},      {"llj4", "lle4", "LKnee"},
    {"llj5", "lle5", "LAnklePitch"},    {"llj6", "lle6", "LAnkleRoll"},
    {"rlj1", "rle1", "RHipYawPitch"},   {"rlj2", "rle2", "RHipRoll"},
    {"rlj3", "rle3", "RHipPitch"},      {"rlj4", "rle4", "RKnee"},
    {"rlj5", "rle5", "RAnklePitch"},    {"rlj6", "rle6", "RAnkleRoll"},
    {"llj7", "lle7", "LToe"},           {"rlj7", "rle7", "RToe"},
}};

constexpr const JointNames& names(JointId j) { return kJointNames[index(j)]; }

constexpr std::optional<JointId> joint_from_perceptor(std::string_view name) {
  for (std::size_t i = 0; i < kJointCount; ++i)
    if (kJointNames[i].perceptor == name) return joint_at(i);
  return std::nullopt;
}

constexpr std::optional<JointId> joint_from_effector(std::string_view name) {
  for (std::size_t i = 0; i < kJointCount; ++i)
    if (kJointNames[i].effector == name) return joint_at(i);
  return std::nullopt;
}

// Number of joints a robot type has (type 4 adds the two toes).
constexpr std::size_t joint_count_for_type(int robot_type) {
  return robot_type == 4 ? kJointCount : kJointCountNoToes;
}

// The joint on the other side (LHipRoll <-> RHipRoll); head joints map to themselves.
constexpr JointId mirror(JointId j) {
  const auto i = index(j);
  if (i >= index(JointId::LShoulderPitch) && i <= index(JointId::LElbowRoll)) return joint_at(i + 4);
  if (i >= index(JointId::RShoulderPitch) && i <= index(JointId::RElbowRoll)) return joint_at(i - 4);
  if (i >= index(JointId::LHipYawPitch) && i <= index(JointId::LAnkleRoll)) return joint_at(i + 6);
  if (i >= index(JointId::RHipYawPitch) && i <= index(JointId::RAnkleRoll)) return joint_at(i - 6);
  if (j == JointId::LToe) return JointId::RToe;
  if (j == JointId::RToe) return JointId::LToe;
  return j;
}

// The sign a joint's angle takes on its mirror twin (mirror(j)): roll and yaw joints flip
// (their ranges are mirror images, FACTS.md), pitch joints and the hip yaw-pitch keep it.
constexpr int mirror_sign(JointId j) {
  switch (j) {
    case JointId::HeadYaw:
    case JointId::LShoulderRoll: case JointId::RShoulderRoll:
    case JointId::LElbowYaw: case JointId::RElbowYaw:
    case JointId::LElbowRoll: case JointId::RElbowRoll:
    case JointId::LHipRoll: case JointId::RHipRoll:
    case JointId::LAnkleRoll: case JointId::RAnkleRoll:
      return -1;
    default:
      return 1;
  }
}

// The six leg joints of one side, hip yaw-pitch first, ankle roll last.
constexpr std::array<JointId, 6> leg_joints(Side side) {
  const std::size_t first = side == Side::Left ? index(JointId::LHipYawPitch) : index(JointId::RHipYawPitch);
  return {joint_at(first), joint_at(first + 1), joint_at(first + 2),
          joint_at(first + 3), joint_at(first + 4), joint_at(first + 5)};
}

// The four arm joints of one side: shoulder pitch, shoulder roll, elbow yaw, elbow roll.
constexpr std::array<JointId, 4> arm_joints(Side side) {
  const std::size_t first = side == Side::Left ? index(JointId::LShoulderPitch) : index(JointId::RShoulderPitch);
  return {joint_at(first), joint_at(first + 1), joint_at(first + 2), joint_at(first + 3)};
}

}  // namespace strider
