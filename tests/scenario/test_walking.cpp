// The walking scenarios of the walking-engine issue, in the embedded simulator: walk in place
// 10 s, forward 3 m, sideways 1 m, turn 90 deg in place. Each asserts no fall and the commanded
// displacement within the tolerances stated beside it. Built as test_scenario_walking; in ctest
// only with -DSTRIDER_WALKING_TESTS=ON (label "walking") until the walk achieves them.
#include <cmath>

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
};

Outcome walk_for(double seconds, planning::WalkCommand c) {
  EmbeddedWorld world(strider::scenario::testing::nao(), 1, false);
  const RunOptions o = strider::scenario::testing::short_options(1.0);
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
  std::printf("fell %d at %.2f s; dx %.3f m, dy %.3f m, dyaw %.1f deg over %.2f s\n", out.fell, out.fall_time_s,
              out.dx_m, out.dy_m, rad_to_deg(out.dyaw_rad), out.duration_s);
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
