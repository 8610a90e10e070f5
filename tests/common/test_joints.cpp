#include <gtest/gtest.h>

#include <set>
#include <string>

#include "strider/common/joints.hpp"

namespace strider {
namespace {

TEST(Joints, NamesAreUniqueAndRoundTrip) {
  std::set<std::string> seen;
  for (std::size_t i = 0; i < kJointCount; ++i) {
    const auto j = joint_at(i);
    EXPECT_TRUE(seen.insert(std::string(names(j).perceptor)).second);
    EXPECT_EQ(joint_from_perceptor(names(j).perceptor), j);
    EXPECT_EQ(joint_from_effector(names(j).effector), j);
  }
  EXPECT_FALSE(joint_from_perceptor("llj8").has_value());
}

TEST(Joints, MirrorIsAnInvolutionThatSwapsSides) {
  for (std::size_t i = 0; i < kJointCount; ++i) {
    const auto j = joint_at(i);
    EXPECT_EQ(mirror(mirror(j)), j);
    const auto p = names(j).perceptor, q = names(mirror(j)).perceptor;
    if (p[0] == 'l') { EXPECT_EQ(q[0], 'r'); }
    if (p[0] == 'r') { EXPECT_EQ(q[0], 'l'); }
    EXPECT_EQ(p.substr(1), q.substr(1));
  }
}

TEST(Joints, LegAndArmGroups) {
  EXPECT_EQ(leg_joints(Side::Right)[3], JointId::RKnee);
  EXPECT_EQ(arm_joints(Side::Left)[3], JointId::LElbowRoll);
  EXPECT_EQ(joint_count_for_type(4), 24u);
  EXPECT_EQ(joint_count_for_type(0), 22u);
}

}  // namespace
}  // namespace strider
