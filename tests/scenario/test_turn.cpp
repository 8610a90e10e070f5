// The turn scenario on the default walk (params/walk.yaml: the GA walk, closed loop), in the
// embedded simulator on the wire perception: every rate up to 60 deg/s at full, half and no
// forward speed, and 90 deg/s at half speed, is achieved within 0.9-1.1 of the command without a
// fall; open loop (the heading tracker off) the same walk turns at half the rate or less at
// speed. The scenario's trials: 2 s straight, 10 s of the turn, its last 8 s measured (shorter
// ones end before the integral has taken up the walk's loss at the larger rates).
#include <cmath>
#include <vector>
#include <array>
#include <string>

#include <gtest/gtest.h>

#include "scenario_support.hpp"
#include "strider/common/units.hpp"
#include "strider/planning/walk_params.hpp"
#include "strider/walk/command.hpp"
#include "strider/scenario/metrics.hpp"

using namespace strider;
using namespace strider::scenario;

namespace {

RunOptions default_walk() {
  RunOptions o;
  o.time_scale = 1.0;
  o.progress = false;
  o.walk = walk::load_walk_engine_config(strider::testing::source_dir() / "params");
  return o;
}

WorldFactory wire() {
  return [](std::uint64_t seed) -> std::unique_ptr<ScenarioWorld> {
    return std::make_unique<EmbeddedWorld>(strider::scenario::testing::nao(), seed, false, PerceptionPath::Wire);
  };
}

// A commands scenario's result (command-tracking, command-changes) with no fall: at least
// min_segments measured, the segments table and an empty falls table.
void expect_no_fall(const ScenarioResult& r, double min_segments) {
  EXPECT_EQ(r.value("falls"), 0.0);
  EXPECT_GE(r.value("segments"), min_segments);
  ASSERT_EQ(r.tables.size(), 2u);
  EXPECT_EQ(r.tables.front().name, "segments");
  EXPECT_EQ(r.tables.back().name, "falls");
  EXPECT_TRUE(r.tables.back().rows.empty());
}

struct Trial {
  double forward = 0, cmd_deg_s = 0, got_deg_s = 0, ratio = 0, fell = 0;
};

std::vector<Trial> trials(const ScenarioResult& r) {
  const Table& t = r.tables.front();
  EXPECT_EQ(t.name, "turn");
  std::vector<Trial> out;
  for (const auto& row : t.rows) out.push_back({row[0], row[1], row[2], row[3], row[6]});
  return out;
}

TEST(Turn, TheDefaultWalkTurnsAtTheCommandedRate) {
  const ScenarioResult r = run_scenario("turn", wire(), default_walk());
  const std::vector<Trial> all = trials(r);
  ASSERT_EQ(all.size(), 30u);
  EXPECT_EQ(r.value("falls"), 0.0);
  for (const Trial& t : all) {
    const bool reachable = std::abs(t.cmd_deg_s) <= 60.0 || t.forward == 0.5;
    if (!reachable) continue;
    EXPECT_GE(t.ratio, 0.9) << "forward " << t.forward << ", " << t.cmd_deg_s << " deg/s: got " << t.got_deg_s;
    EXPECT_LE(t.ratio, 1.1) << "forward " << t.forward << ", " << t.cmd_deg_s << " deg/s: got " << t.got_deg_s;
  }
}

TEST(Turn, OpenLoopTheSameWalkLosesMostOfTheTurn) {
  RunOptions o = default_walk();
  o.walk.machine.heading.enabled = false;
  o.episodes = 4;  // full speed, +-15 and +-30 deg/s
  const std::vector<Trial> open = trials(run_scenario("turn", wire(), o));
  ASSERT_EQ(open.size(), 4u);
  for (const Trial& t : open) {
    EXPECT_EQ(t.fell, 0.0);
    if (std::abs(t.cmd_deg_s) < 30.0) continue;  // at 15 deg/s it keeps 0.8 of the turn
    EXPECT_LT(t.ratio, 0.75) << t.cmd_deg_s << " deg/s: got " << t.got_deg_s;
  }
}

}  // namespace

namespace {

// Random steering commands (forward and back, sideways, turns up to 90 deg/s, stops), 5
// episodes of 60 s on the wire perception: no fall, and the turn rate followed to a few deg/s on
// average over the segments.
TEST(CommandTracking, TheDefaultWalkFollowsRandomCommandsWithoutAFall) {
  RunOptions o = default_walk();
  o.episodes = 5;
  const ScenarioResult r = run_scenario("command-tracking", wire(), o);
  expect_no_fall(r, 60.0);
  EXPECT_LT(rad_to_deg(r.value("turn_error")), 5.0);
  EXPECT_LT(r.value("lateral_error"), 0.05);
}

// The hardest changes (full speed one way to full speed the other, a stop from full speed, a
// 90 deg/s turn to sideways walking), 10 episodes of 60 s on the wire perception: no fall. The
// walk before stops slowed down, (VX, VY) kept to the unit circle and reversals lagged longer fell
// in 4 of 20.
TEST(CommandChanges, TheDefaultWalkTakesTheRangesCornersWithoutAFall) {
  RunOptions o = default_walk();
  o.episodes = 10;
  const ScenarioResult r = run_scenario("command-changes", wire(), o);
  expect_no_fall(r, 80.0);
  EXPECT_LE(r.value("emergencies"), 1.0);
}

}  // namespace

namespace {

// Robot type 2 walks its own file (params/walk_type2.yaml, a shorter step): random commands
// without a fall.
TEST(CommandTracking, TypeTwoFollowsRandomCommandsOnItsOwnWalkWithoutAFall) {
  RunOptions o = default_walk();
  const std::filesystem::path dir = strider::testing::source_dir() / "params";
  o.walk = walk::load_walk_engine_config(dir, walk::walk_file_for_type(dir, 2));
  o.episodes = 3;
  const robot::RobotModel type2 = robot::load_robot_model(strider::testing::source_dir() / "config/robots/nao.yaml", 2);
  const WorldFactory world = [&type2](std::uint64_t seed) -> std::unique_ptr<ScenarioWorld> {
    return std::make_unique<EmbeddedWorld>(type2, seed, false, PerceptionPath::Wire);
  };
  const ScenarioResult r = run_scenario("command-tracking", world, o);
  EXPECT_EQ(r.value("falls"), 0.0);
  EXPECT_LT(rad_to_deg(r.value("turn_error")), 5.0);
}

}  // namespace

namespace {

// The extremes of the steering held for 20 s each (wire perception): full speed back, back and
// sideways, sideways while turning at full rate, forward while turning at full rate. No fall.
TEST(CommandTracking, TheDefaultWalkHoldsTheExtremesOfItsRange) {
  const RunOptions o = default_walk();
  const planning::FootstepParams& limits = o.walk.walk.planners.footsteps;
  const double period = planning::step_period_s(o.walk.walk.planners);
  for (const auto& [vx, vy, turn] : std::vector<std::array<double, 3>>{{-1, 0, 0}, {-1, 1, 0}, {0, -1, 2.2}, {1, 0, -2.2}}) {
    walk::SteeringMessage m;
    m.verb = walk::SteeringVerb::Walk;
    m.vx_fraction = vx;
    m.vy_fraction = vy;
    m.turn_rate_rad_s = turn;
    EmbeddedWorld world(strider::scenario::testing::nao(), 3, false, PerceptionPath::Wire);
    const RunLog log =
        run_command_sequence(world, o.walk, {{20.0, walk::command_from_steering(m, limits, period), true}}, 0.0, 0.0, 0.0);
    EXPECT_EQ(first_fall(log.rows()), log.rows().size()) << "walk " << vx << " " << vy << " " << turn;
  }
}

}  // namespace
