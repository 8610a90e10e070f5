// Each metric on a synthetic log whose answer is known in closed form.
#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

#include "strider/common/units.hpp"
#include "strider/scenario/metrics.hpp"
#include "strider/walk/state_machine.hpp"

using namespace strider;
using namespace strider::scenario;

namespace {

// A torso moving at (v_fwd, v_lat) in its own frame while turning at w, from yaw0, for n cycles.
std::vector<CycleRow> walk_log(double v_fwd, double v_lat, double w, double yaw0, int n) {
  std::vector<CycleRow> rows;
  double x = 1.0, y = -2.0, yaw = yaw0;
  for (int i = 0; i < n; ++i) {
    CycleRow r;
    r.time_s = i * kCycle_s;
    r.torso_x_m = x;
    r.torso_y_m = y;
    r.torso_z_m = 0.33;
    r.torso_yaw_rad = std::remainder(yaw, 2 * std::numbers::pi);
    rows.push_back(r);
    x += (v_fwd * std::cos(yaw) - v_lat * std::sin(yaw)) * kCycle_s;
    y += (v_fwd * std::sin(yaw) + v_lat * std::cos(yaw)) * kCycle_s;
    yaw += w * kCycle_s;
  }
  return rows;
}

}  // namespace

TEST(Metrics, AchievedVelocityOfAStraightDiagonalWalk) {
  const auto rows = walk_log(0.2, -0.05, 0.0, 0.7, 501);
  const Velocity v = achieved_velocity(rows, 0.0, 100.0);
  EXPECT_NEAR(v.forward_m_s, 0.2, 1e-12);
  EXPECT_NEAR(v.lateral_m_s, -0.05, 1e-12);
  EXPECT_NEAR(v.yaw_rate_rad_s, 0.0, 1e-12);
  EXPECT_NEAR(v.duration_s, 10.0, 1e-9);
}

TEST(Metrics, AchievedVelocityWhileTurningAcrossPi) {
  // Turning at 25 deg/s from 170 deg: the heading wraps at +-180 deg.
  const double w = deg_to_rad(25.0);
  const auto rows = walk_log(0.25, 0.1, w, deg_to_rad(170.0), 1001);
  const Velocity v = achieved_velocity(rows, 2.0, 12.0);  // a window of 10 s
  // Each cycle's displacement was made along the heading at its start: exact per-cycle.
  EXPECT_NEAR(v.forward_m_s, 0.25, 1e-9);
  EXPECT_NEAR(v.lateral_m_s, 0.1, 1e-9);
  EXPECT_NEAR(v.yaw_rate_rad_s, w, 1e-9);
  EXPECT_NEAR(v.duration_s, 10.0 - kCycle_s, 1e-9);
}

TEST(Metrics, NoRowsInTheWindowGiveZeroDuration) {
  const auto rows = walk_log(0.2, 0, 0, 0, 10);
  EXPECT_EQ(achieved_velocity(rows, 5.0, 6.0).duration_s, 0.0);
}

TEST(Metrics, CommandedVelocityFollowsTheFootstepPlannersStepActions) {
  // X per step, Y and alpha per two steps; the paper's omni run: 0.2 s steps.
  const Velocity v = commanded_velocity(0.05, 0.04, deg_to_rad(10.0), 0.2);
  EXPECT_NEAR(v.forward_m_s, 0.25, 1e-15);
  EXPECT_NEAR(v.lateral_m_s, 0.1, 1e-15);
  EXPECT_NEAR(v.yaw_rate_rad_s, deg_to_rad(25.0), 1e-15);
}

TEST(Metrics, GaFitnessIsEquationTen) {
  EXPECT_DOUBLE_EQ(ga_fitness(5.0, 0.5, false), -4.5);
  EXPECT_DOUBLE_EQ(ga_fitness(-5.0, -0.5, false), -4.5);
  EXPECT_DOUBLE_EQ(ga_fitness(2.0, 0.0, true), 98.0);
}

TEST(Metrics, PpoReturnIsEquationElevenSummed) {
  // 0.2 m/s straight ahead for 100 cycles: each cycle r = 0.004 + 0.01; 99 transitions.
  auto rows = walk_log(0.2, 0.0, 0.0, 0.3, 100);
  EXPECT_NEAR(ppo_return(rows), 99 * (0.2 * kCycle_s + kAliveReward), 1e-12);
  // Backwards: only k is earned.
  rows = walk_log(-0.2, 0.0, 0.0, 0.3, 100);
  EXPECT_NEAR(ppo_return(rows), 99 * kAliveReward, 1e-12);
  // Sideways: v . o = 0.
  rows = walk_log(0.0, 0.3, 0.0, 0.3, 100);
  EXPECT_NEAR(ppo_return(rows), 99 * kAliveReward, 1e-12);
  // A fall at row 50 ends the sum: rows 1..49 counted.
  rows = walk_log(0.2, 0.0, 0.0, 0.3, 100);
  for (std::size_t i = 50; i < rows.size(); ++i) rows[i].fallen = true;
  EXPECT_NEAR(ppo_return(rows), 49 * (0.2 * kCycle_s + kAliveReward), 1e-12);
}

TEST(Metrics, JointDisplacementSumsAbsoluteChanges) {
  std::vector<CycleRow> rows(5);
  const double q[5] = {0.0, 0.1, -0.1, -0.1, 0.2};  // |changes| 0.1 + 0.2 + 0 + 0.3 = 0.6
  for (int i = 0; i < 5; ++i) {
    rows[i].joint_angle_rad[index(JointId::LKnee)] = q[i];
    rows[i].joint_angle_rad[index(JointId::RKnee)] = 2 * q[i];
  }
  const std::vector<JointId> one{JointId::LKnee}, two{JointId::LKnee, JointId::RKnee};
  EXPECT_NEAR(joint_angular_displacement_rad(rows, one), 0.6, 1e-12);
  EXPECT_NEAR(joint_angular_displacement_rad(rows, two), 1.8, 1e-12);
}

TEST(Metrics, DistanceAndLateralDeviation) {
  std::vector<CycleRow> rows(3);
  rows[0].torso_x_m = 0; rows[0].torso_y_m = 0;
  rows[1].torso_x_m = 2; rows[1].torso_y_m = 0.3;
  rows[2].torso_x_m = 3; rows[2].torso_y_m = 4;
  EXPECT_NEAR(ground_distance_m(rows), 5.0, 1e-12);
  EXPECT_NEAR(max_lateral_deviation_m(rows, 0.0), 4.0, 1e-12);
  // Along the diagonal x = y: the point (2, 0.3) is |0.3 - 2| / sqrt 2 off it, (3, 4) 1 / sqrt 2.
  EXPECT_NEAR(max_lateral_deviation_m(rows, std::numbers::pi / 4), 1.7 / std::sqrt(2.0), 1e-12);
}

TEST(Metrics, SectionDisplacementSplitsThePathPerMetre) {
  // 26 rows along a 3-4-5 diagonal, row i >= 1 at d_i = 0.1 i - 0.05 m from row 0 (no row on a
  // section boundary), the left knee moving back and forth by 0.01 i rad from row i-1 to row i.
  // Sections of 1 m: rows 1..10 lie in [0, 1), 11..20 in [1, 2), 21..25 in [2, 3).
  std::vector<CycleRow> rows(26);
  double q = 0.0;
  for (int i = 1; i < 26; ++i) {
    const double d = 0.1 * i - 0.05;
    q += (i % 2 == 0 ? 1.0 : -1.0) * 0.01 * i;
    rows[i].torso_x_m = 0.6 * d;
    rows[i].torso_y_m = -0.8 * d;
    rows[i].joint_angle_rad[index(JointId::LKnee)] = q;
    rows[i].joint_angle_rad[index(JointId::RKnee)] = 2.0 * q;
  }
  for (auto& r : rows) {
    r.torso_x_m += 3.0;
    r.torso_y_m -= 1.0;
  }
  const auto sum = [](int from, int to) {
    double s = 0.0;
    for (int i = from; i <= to; ++i) s += 0.01 * i;
    return s;
  };
  const std::vector<JointId> knee{JointId::LKnee}, knees{JointId::LKnee, JointId::RKnee};
  const std::vector<double> three = section_angular_displacement_rad(rows, knee, 1.0, 3);
  ASSERT_EQ(three.size(), 3u);
  EXPECT_NEAR(three[0], sum(1, 10), 1e-12);
  EXPECT_NEAR(three[1], sum(11, 20), 1e-12);
  EXPECT_NEAR(three[2], sum(21, 25), 1e-12);
  // Two sections: the last one also takes what lies beyond it. Two joints: their sum.
  const std::vector<double> two = section_angular_displacement_rad(rows, knees, 1.0, 2);
  ASSERT_EQ(two.size(), 2u);
  EXPECT_NEAR(two[0], 3.0 * sum(1, 10), 1e-12);
  EXPECT_NEAR(two[1], 3.0 * sum(11, 25), 1e-12);
  EXPECT_NEAR(two[0] + two[1], joint_angular_displacement_rad(rows, knees), 1e-12);
  EXPECT_THROW(section_angular_displacement_rad(rows, knee, 0.0, 2), std::invalid_argument);
  EXPECT_THROW(section_angular_displacement_rad(rows, knee, 1.0, 0), std::invalid_argument);
}

TEST(Metrics, PathLengthSumsTheSteps) {
  std::vector<CycleRow> rows(3);
  rows[1].torso_x_m = 3; rows[1].torso_y_m = 4;   // 5 m
  rows[2].torso_x_m = 3; rows[2].torso_y_m = -2;  // 6 m back
  EXPECT_NEAR(path_length_m(rows), 11.0, 1e-12);
  EXPECT_NEAR(ground_distance_m(rows), std::hypot(3.0, 2.0), 1e-12);
}

TEST(Metrics, MeanAndSampleSd) {
  const std::vector<double> v{2, 4, 4, 4, 5, 5, 7, 9};
  const MeanSd m = mean_sd(v);
  EXPECT_DOUBLE_EQ(m.mean, 5.0);
  EXPECT_NEAR(m.sd, std::sqrt(32.0 / 7.0), 1e-12);
  EXPECT_EQ(m.n, 8u);
  EXPECT_EQ(mean_sd(std::vector<double>{3.0}).sd, 0.0);
}

TEST(Metrics, FallDetection) {
  EXPECT_FALSE(is_fallen(0.33, 0.2));
  EXPECT_TRUE(is_fallen(0.2, 0.0));
  EXPECT_TRUE(is_fallen(0.33, 1.2));
  std::vector<CycleRow> rows(4);
  EXPECT_EQ(first_fall(rows), 4u);
  rows[2].fallen = rows[3].fallen = true;
  EXPECT_EQ(first_fall(rows), 2u);
}

TEST(Metrics, EmergencyEntriesCountsEachEntryOnce) {
  const int e = static_cast<int>(walk::WalkState::Emergency);
  const int s = static_cast<int>(walk::WalkState::SingleSupport);
  std::vector<CycleRow> rows(7);
  const int states[] = {e, e, s, s, e, s, e};  // entries at rows 0, 4 and 6
  for (std::size_t i = 0; i < rows.size(); ++i) rows[i].walk_state = states[i];
  EXPECT_EQ(emergency_entries(rows), 3);
  EXPECT_EQ(emergency_entries(std::span<const CycleRow>(rows).subspan(1, 3)), 1);
  EXPECT_EQ(emergency_entries(std::span<const CycleRow>(rows).subspan(2, 2)), 0);
}

TEST(Metrics, AngleDifferenceWraps) {
  EXPECT_NEAR(angle_difference(deg_to_rad(170), deg_to_rad(-170)), deg_to_rad(-20), 1e-12);
  EXPECT_NEAR(angle_difference(deg_to_rad(-170), deg_to_rad(170)), deg_to_rad(20), 1e-12);
  EXPECT_NEAR(angle_difference(0.5, 0.2), 0.3, 1e-12);
}

TEST(Metrics, RmsDifferenceOfKnownSequences) {
  // a - b = +-3 alternating, then a constant 4: RMS sqrt((9 + 9 + 16 + 16) / 4) = 5 / sqrt(2).
  const std::vector<double> a{4.0, -2.0, 5.0, 5.0}, b{1.0, 1.0, 1.0, 1.0};
  EXPECT_NEAR(rms_difference(a, b), 5.0 / std::sqrt(2.0), 1e-12);
  EXPECT_EQ(rms_difference(a, a), 0.0);
  // Only the common length counts; no samples -> 0.
  const std::vector<double> c{4.0, -2.0};
  EXPECT_NEAR(rms_difference(c, b), 3.0, 1e-12);
  EXPECT_EQ(rms_difference({}, b), 0.0);
  // A sampled sine of amplitude A over whole periods: RMS A / sqrt(2).
  std::vector<double> s, z;
  for (int i = 0; i < 400; ++i) {
    s.push_back(0.3 * std::sin(2 * std::numbers::pi * i / 40.0));
    z.push_back(0.0);
  }
  EXPECT_NEAR(rms_difference(s, z), 0.3 / std::sqrt(2.0), 1e-12);
}

TEST(Metrics, LargestSurvivedImpulseStopsAtTheFirstFall) {
  // Given out of order: survived 0.5, 1.0, 1.5; fell at 2.0; survived 2.5 (does not count).
  const std::vector<PushTrial> t{{2.5, true}, {1.0, true}, {2.0, false}, {0.5, true}, {1.5, true}};
  EXPECT_EQ(largest_survived_impulse(t), 1.5);
  EXPECT_EQ(largest_survived_impulse(std::vector<PushTrial>{{0.25, false}, {0.5, true}}), 0.0);
  EXPECT_EQ(largest_survived_impulse(std::vector<PushTrial>{{0.25, true}, {0.5, true}}), 0.5);
  EXPECT_EQ(largest_survived_impulse({}), 0.0);
}

TEST(Metrics, EndRatesOfAHandCountedBatch) {
  // Ends at 5, 8, 12 and 30 s (the last on a window's edge: it counts in (20, 30]); one episode
  // stopped at 25 s without ending.
  const std::vector<EpisodeEnd> e{{5.0, true}, {12.0, true}, {25.0, false}, {30.0, true}, {8.0, true}};
  const std::vector<EndRate> bins = end_rate_bins(e, 10.0);
  ASSERT_EQ(bins.size(), 3u);
  EXPECT_EQ(bins[0].going, 5u);
  EXPECT_EQ(bins[0].ended, 2u);
  EXPECT_DOUBLE_EQ(bins[0].exposure_s, 5.0 + 10.0 + 10.0 + 10.0 + 8.0);
  EXPECT_DOUBLE_EQ(bins[0].rate_per_s, 2.0 / 43.0);
  EXPECT_EQ(bins[1].going, 3u);
  EXPECT_EQ(bins[1].ended, 1u);
  EXPECT_DOUBLE_EQ(bins[1].rate_per_s, 1.0 / (2.0 + 10.0 + 10.0));
  EXPECT_EQ(bins[2].going, 2u);
  EXPECT_EQ(bins[2].ended, 1u);
  EXPECT_DOUBLE_EQ(bins[2].rate_per_s, 1.0 / (5.0 + 10.0));
  EXPECT_DOUBLE_EQ(bins[2].end_s, 30.0);
  const EndRate none = end_rate(e, 40.0, 50.0);
  EXPECT_EQ(none.going, 0u);
  EXPECT_EQ(none.rate_per_s, 0.0);
  EXPECT_THROW(end_rate_bins(e, 0.0), std::invalid_argument);
}

TEST(Metrics, EndRateOfExponentialLifetimesIsTheirRate) {
  // Lifetimes drawn from an exponential of rate 0.05 /s and stopped at 60 s: every window's rate
  // is the constant hazard (the maximum-likelihood estimate of an exponential's rate).
  constexpr double kRate = 0.05;
  std::mt19937_64 rng(7);
  std::exponential_distribution<double> life(kRate);
  std::vector<EpisodeEnd> e;
  for (int i = 0; i < 200'000; ++i) {
    const double t = life(rng);
    e.push_back(t < 60.0 ? EpisodeEnd{t, true} : EpisodeEnd{60.0, false});
  }
  const std::vector<EndRate> bins = end_rate_bins(e, 10.0);
  ASSERT_EQ(bins.size(), 6u);
  for (const EndRate& b : bins) EXPECT_NEAR(b.rate_per_s, kRate, 0.05 * kRate) << "window from " << b.start_s << " s";
}
