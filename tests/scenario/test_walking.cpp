// The walking scenarios of the walking-engine issue, in the embedded simulator: walk in place
// 10 s, forward 3 m, sideways 1 m, turn 90 deg in place. Each asserts no fall and the commanded
// displacement within the tolerances stated beside it; and the diagonal walk, turning, on each
// of the three dynamics models (ctest label "walking").
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "scenario_support.hpp"
#include "strider/common/units.hpp"
#include "strider/scenario/metrics.hpp"

using namespace strider;
using namespace strider::scenario;

namespace {

struct Outcome {
  bool fell = false;
  double fall_time_s = -1.0;
  double dx_m = 0, dy_m = 0, dyaw_rad = 0, duration_s = 0;
  double path_m = 0;        // length of the torso's ground path
  int emergency_cycles = 0;
};

Outcome walk_for(double seconds, planning::WalkCommand c,
                 planning::DynamicsModelKind model = planning::DynamicsModelKind::TwoMass, double com_amplitude_m = 0.0) {
  EmbeddedWorld world(strider::scenario::testing::nao(), 1, false);
  RunOptions o = strider::scenario::testing::short_options(1.0);
  o.walk.walk.planners.model = model;
  o.walk.walk.planners.com_amplitude_m = com_amplitude_m;
  const RunLog log = run_command_sequence(world, o.walk, {{seconds, c, true}, {1.0, {}, true}}, 0.0, 0.0, 0.0);
  Outcome out;
  const auto& rows = log.rows();
  const std::size_t f = first_fall(rows);
  out.fell = f < rows.size();
  if (out.fell) out.fall_time_s = rows[f].time_s;
  out.dx_m = rows.back().torso_x_m - rows.front().torso_x_m;
  out.dy_m = rows.back().torso_y_m - rows.front().torso_y_m;
  double yaw = 0;
  for (std::size_t i = 1; i < rows.size(); ++i) yaw += angle_difference(rows[i].torso_yaw_rad, rows[i - 1].torso_yaw_rad);
  out.dyaw_rad = yaw;
  out.duration_s = rows.back().time_s;
  for (std::size_t i = 1; i < rows.size(); ++i)
    out.path_m += std::hypot(rows[i].torso_x_m - rows[i - 1].torso_x_m, rows[i].torso_y_m - rows[i - 1].torso_y_m);
  for (const CycleRow& r : rows) out.emergency_cycles += r.walk_state == static_cast<int>(walk::WalkState::Emergency);
  std::printf("fell %d at %.2f s; dx %.3f m, dy %.3f m, dyaw %.1f deg, path %.2f m over %.2f s, %d emergency cycles\n",
              out.fell, out.fall_time_s, out.dx_m, out.dy_m, rad_to_deg(out.dyaw_rad), out.path_m, out.duration_s,
              out.emergency_cycles);
  return out;
}

}  // namespace

TEST(Walking, InPlaceTenSeconds) {
  const Outcome o = walk_for(10.0, {});
  EXPECT_FALSE(o.fell) << "fell at " << o.fall_time_s << " s";
  EXPECT_LT(std::hypot(o.dx_m, o.dy_m), 0.20);       // drift on the spot
  EXPECT_LT(std::abs(o.dyaw_rad), deg_to_rad(15.0));
}

TEST(Walking, ForwardThreeMetres) {
  // X = 0.05 m per 0.2 s step: 0.25 m/s, 12 s for 3 m.
  const Outcome o = walk_for(12.0, {0.05, 0.0, 0.0});
  EXPECT_FALSE(o.fell) << "fell at " << o.fall_time_s << " s";
  EXPECT_NEAR(o.dx_m, 3.0, 0.6);                     // 20 %
  EXPECT_LT(std::abs(o.dy_m), 0.4);
}

TEST(Walking, SidewaysOneMetre) {
  // Y = 0.04 m per two 0.2 s steps: 0.1 m/s, 10 s for 1 m (to the left).
  const Outcome o = walk_for(10.0, {0.0, 0.04, 0.0});
  EXPECT_FALSE(o.fell) << "fell at " << o.fall_time_s << " s";
  EXPECT_NEAR(o.dy_m, 1.0, 0.25);
  EXPECT_LT(std::abs(o.dx_m), 0.3);
}

TEST(Walking, TurnNinetyDegreesInPlace) {
  // alpha = 10 deg per two 0.2 s steps: 25 deg/s, 3.6 s for 90 deg.
  const Outcome o = walk_for(3.6, {0.0, 0.0, deg_to_rad(10.0)});
  EXPECT_FALSE(o.fell) << "fell at " << o.fall_time_s << " s";
  EXPECT_NEAR(rad_to_deg(o.dyaw_rad), 90.0, 20.0);
  EXPECT_LT(std::hypot(o.dx_m, o.dy_m), 0.25);
}

// The omni run's hardest segment, X = 0.05 m, Y = 0.04 m and alpha = 10 deg, on each dynamics
// model (the two with vertical COM motion at A_z = 4 mm): the robot walks a circle (25 deg/s commanded, less through the command lag) without a
// fall or an emergency stop.
class WalkingModels : public ::testing::TestWithParam<planning::DynamicsModelKind> {};

TEST_P(WalkingModels, DiagonalWhileTurningTenSeconds) {
  // The vertical COM motion of eq. (3) (the shipped walk has A_z = 0, which makes
  // lipm_vertical_com the plain LIPM): 4 mm, within |A_z| (2 pi / T)^2 < g.
  const double a_z = GetParam() == planning::DynamicsModelKind::Lipm ? 0.0 : 0.004;
  const Outcome o = walk_for(10.0, {0.05, 0.04, deg_to_rad(10.0)}, GetParam(), a_z);
  EXPECT_FALSE(o.fell) << "fell at " << o.fall_time_s << " s";
  EXPECT_EQ(o.emergency_cycles, 0);
  EXPECT_NEAR(rad_to_deg(o.dyaw_rad), 250.0, 60.0);  // 25 deg/s for 10 s
  EXPECT_GT(o.path_m, 1.5);                          // 0.25 m/s forward + 0.1 m/s sideways
}

INSTANTIATE_TEST_SUITE_P(AllModels, WalkingModels,
                         ::testing::Values(planning::DynamicsModelKind::Lipm, planning::DynamicsModelKind::LipmVerticalCom,
                                           planning::DynamicsModelKind::TwoMass),
                         [](const ::testing::TestParamInfo<planning::DynamicsModelKind>& model) {
                           switch (model.param) {
                             case planning::DynamicsModelKind::Lipm: return std::string("Lipm");
                             case planning::DynamicsModelKind::LipmVerticalCom: return std::string("LipmVerticalCom");
                             default: return std::string("TwoMass");
                           }
                         });

// The log's true feet: they start beside the torso, one each side, advance with it, and each
// rests on the ground while it supports (the walk's support foot of the row).
TEST(Walking, TheLogsTrueFeetWalkWithTheTorso) {
  EmbeddedWorld world(strider::scenario::testing::nao(), 1, false);
  const RunOptions o = strider::scenario::testing::short_options(1.0);
  const RunLog log = run_command_sequence(world, o.walk, {{6.0, {0.05, 0.0, 0.0}, true}}, 0.0, 0.0, 0.0);
  const auto& rows = log.rows();
  ASSERT_GT(rows.size(), 250u);
  ASSERT_EQ(first_fall(rows), rows.size());
  const CycleRow& a = rows.front();
  const CycleRow& b = rows.back();
  EXPECT_GT(a.left_foot_y_m - a.torso_y_m, 0.02);  // the left foot on the left (facing +x)
  EXPECT_LT(a.right_foot_y_m - a.torso_y_m, -0.02);
  const double feet_advance = 0.5 * (b.left_foot_x_m + b.right_foot_x_m - a.left_foot_x_m - a.right_foot_x_m);
  EXPECT_GT(b.torso_x_m - a.torso_x_m, 0.8);
  EXPECT_NEAR(feet_advance, b.torso_x_m - a.torso_x_m, 0.1);
  // A support foot moves less than a swing foot, cycle for cycle, over the walk.
  double support = 0.0, swing = 0.0;
  for (std::size_t i = 1; i < rows.size(); ++i) {
    const double left = std::abs(rows[i].left_foot_x_m - rows[i - 1].left_foot_x_m);
    const double right = std::abs(rows[i].right_foot_x_m - rows[i - 1].right_foot_x_m);
    support += rows[i].support_left ? left : right;
    swing += rows[i].support_left ? right : left;
  }
  EXPECT_LT(support, 0.5 * swing);
}
