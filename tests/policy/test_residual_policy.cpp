// The residual policy: observation layout, zero residuals without a network or with an all-zero
// one, residuals land on exactly the arm joints, COM-height scaling and bounds, no allocation.
#include <gtest/gtest.h>

#include <random>
#include <set>

#include "allocation_counter.hpp"
#include "strider/policy/policy_file.hpp"
#include "strider/policy/residual_policy.hpp"
#include "strider_test_paths.hpp"

namespace strider::policy {
namespace {

PolicyInput random_input(unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  PolicyInput in;
  in.turn_rate_rad_s = u(rng);
  in.torso_gyro_rad_s = {u(rng), u(rng), u(rng)};
  in.torso_accel_m_s2 = {u(rng), u(rng), 9.81 + u(rng)};
  for (std::size_t j = 0; j < kJointCount; ++j) {
    in.joint_angle_rad[j] = u(rng);
    in.joint_speed_rad_s[j] = 5 * u(rng);
    in.joint_target_rad[j] = u(rng);
  }
  in.nominal_com_height_m = 0.25;
  return in;
}

TEST(ObservationLayout, BlocksAreContiguousAndCoverSixtySeven) {
  std::size_t next = 0;
  for (std::size_t b = 0; b < kObservationLayout.size(); ++b) {
    EXPECT_EQ(static_cast<std::size_t>(kObservationLayout[b].block), b);
    EXPECT_EQ(kObservationLayout[b].offset, next);
    next += kObservationLayout[b].size;
  }
  EXPECT_EQ(next, kObservationSize);
  EXPECT_EQ(kObservationSize, 1u + 3u + 3u + 20u + 20u + 20u);  // the paper's table
}

TEST(ObservationLayout, ObservedJointsAreAllButHeadAndToes) {
  std::set<JointId> seen(kObservedJoints.begin(), kObservedJoints.end());
  EXPECT_EQ(seen.size(), kObservedJointCount);
  for (JointId excluded : {JointId::HeadYaw, JointId::HeadPitch, JointId::LToe, JointId::RToe}) {
    EXPECT_EQ(seen.count(excluded), 0u) << names(excluded).label;
    EXPECT_FALSE(observed_slot(excluded).has_value());
  }
  EXPECT_EQ(seen.size() + 4, kJointCount);
  for (std::size_t i = 0; i < kObservedJointCount; ++i) EXPECT_EQ(observed_slot(kObservedJoints[i]), i);
}

TEST(ObservationLayout, ValuesLandWhereTheTableSays) {
  PolicyInput in = random_input(1);
  Observation obs;
  build_observation(in, obs);
  EXPECT_EQ(obs[0], in.turn_rate_rad_s);
  EXPECT_EQ(obs[1], in.torso_gyro_rad_s.x());
  EXPECT_EQ(obs[3], in.torso_gyro_rad_s.z());
  EXPECT_EQ(obs[4], in.torso_accel_m_s2.x());
  EXPECT_EQ(obs[6], in.torso_accel_m_s2.z());
  // First and last observed joint of each joint block, counted by hand: 7 + 20 = 27, 27 + 20 = 47.
  EXPECT_EQ(obs[7], in.joint_angle_rad[index(JointId::LShoulderPitch)]);
  EXPECT_EQ(obs[26], in.joint_angle_rad[index(JointId::RAnkleRoll)]);
  EXPECT_EQ(obs[27], in.joint_speed_rad_s[index(JointId::LShoulderPitch)]);
  EXPECT_EQ(obs[46], in.joint_speed_rad_s[index(JointId::RAnkleRoll)]);
  EXPECT_EQ(obs[47], in.joint_target_rad[index(JointId::LShoulderPitch)]);
  EXPECT_EQ(obs[66], in.joint_target_rad[index(JointId::RAnkleRoll)]);
  EXPECT_EQ(obs[7 + 10], in.joint_angle_rad[index(JointId::LHipPitch)]);
}

TEST(ResidualPolicy, NoNetworkLeavesTargetsAndNominalComHeight) {
  ResidualPolicy policy = ResidualPolicy::from_file(std::nullopt);
  EXPECT_FALSE(policy.has_network());
  const PolicyInput in = random_input(2);
  PolicyOutput out;
  policy.step(in, {0.1, 0.4}, out);
  EXPECT_EQ(out.joint_target_rad, in.joint_target_rad);
  EXPECT_EQ(out.com_height_m, in.nominal_com_height_m);
  EXPECT_TRUE(out.action.isZero(0.0));
}

TEST(ResidualPolicy, AllZeroNetworkLeavesEveryTargetAsIs) {
  ResidualPolicy policy(Mlp::zeros(kObservationSize, {64, 64}, kActionSize));
  for (unsigned seed = 0; seed < 20; ++seed) {
    const PolicyInput in = random_input(seed);
    PolicyOutput out;
    policy.step(in, {0.1, 0.4}, out);
    EXPECT_EQ(out.joint_target_rad, in.joint_target_rad);
    EXPECT_EQ(out.com_height_m, in.nominal_com_height_m);
  }
}

TEST(ResidualPolicy, ShippedZeroPolicyFileLeavesTargetsAsIs) {
  ResidualPolicy policy =
      ResidualPolicy::from_file(strider::testing::source_dir() / "params/policy/zero.policy");
  ASSERT_TRUE(policy.has_network());
  EXPECT_EQ(policy.network()->hidden_sizes(), (std::vector<std::size_t>{64, 64}));
  const PolicyInput in = random_input(4);
  PolicyOutput out;
  policy.step(in, {0.1, 0.4}, out);
  EXPECT_EQ(out.joint_target_rad, in.joint_target_rad);
  EXPECT_EQ(out.com_height_m, in.nominal_com_height_m);
}

// A network whose output is its last bias (all weights zero): a known action.
Mlp constant_action_network(const Action& bias, double com_min_m, double com_max_m) {
  Mlp z = Mlp::zeros(kObservationSize, {64, 64}, kActionSize);
  std::vector<DenseLayer> layers = z.layers();
  layers.back().bias = bias;
  MlpScaling s = z.scaling();
  s.output_min[static_cast<Eigen::Index>(index(ActionSlot::ComHeightOffset))] = com_min_m;
  s.output_max[static_cast<Eigen::Index>(index(ActionSlot::ComHeightOffset))] = com_max_m;
  return Mlp(layers, Activation::Tanh, s);
}

TEST(ResidualPolicy, ResidualsGoToTheArmJointsOnly) {
  Action bias;
  bias << 0.1, 0.2, 0.3, 0.4, -0.1, -0.2, -0.3, -0.4, 0.01;
  ResidualPolicy policy(constant_action_network(bias, -0.02, 0.02));
  const PolicyInput in = random_input(3);
  PolicyOutput out;
  policy.step(in, {0.1, 0.4}, out);
  const std::array<std::pair<JointId, double>, 8> expected{{
      {JointId::LShoulderPitch, 0.1}, {JointId::LShoulderRoll, 0.2}, {JointId::LElbowYaw, 0.3},
      {JointId::LElbowRoll, 0.4}, {JointId::RShoulderPitch, -0.1}, {JointId::RShoulderRoll, -0.2},
      {JointId::RElbowYaw, -0.3}, {JointId::RElbowRoll, -0.4}}};
  JointArray<double> want = in.joint_target_rad;
  for (const auto& [j, r] : expected) want[index(j)] += r;
  EXPECT_EQ(out.joint_target_rad, want);
  EXPECT_DOUBLE_EQ(out.com_height_m, 0.26);
}

TEST(ResidualPolicy, ComHeightOffsetIsBoundedTwice) {
  Action bias = Action::Zero();
  bias[static_cast<Eigen::Index>(index(ActionSlot::ComHeightOffset))] = 0.5;
  ResidualPolicy policy(constant_action_network(bias, -0.02, 0.03));
  PolicyInput in = random_input(5);
  PolicyOutput out;
  policy.step(in, {0.1, 0.4}, out);
  EXPECT_DOUBLE_EQ(out.com_height_m, 0.25 + 0.03);  // the file's bound on the offset
  policy.step(in, {0.1, 0.27}, out);
  EXPECT_DOUBLE_EQ(out.com_height_m, 0.27);         // the caller's bound on the height
}

TEST(ResidualPolicy, StepDoesNotAllocate) {
  std::mt19937 rng(9);
  std::normal_distribution<double> n(0.0, 0.2);
  Mlp z = Mlp::zeros(kObservationSize, {64, 64}, kActionSize);
  std::vector<DenseLayer> layers = z.layers();
  for (DenseLayer& l : layers)
    for (Eigen::Index i = 0; i < l.weight.size(); ++i) l.weight.data()[i] = n(rng);
  ResidualPolicy policy(Mlp(layers, Activation::Tanh, z.scaling()));
  const PolicyInput in = random_input(6);
  PolicyOutput out;
  policy.step(in, {0.1, 0.4}, out);
  strider::testing::AllocationCounter counter;
  for (int i = 0; i < 100; ++i) policy.step(in, {0.1, 0.4}, out);
  EXPECT_EQ(counter.count(), 0u);
  EXPECT_FALSE(out.action.isZero(0.0));  // the network really ran
}

}  // namespace
}  // namespace strider::policy
