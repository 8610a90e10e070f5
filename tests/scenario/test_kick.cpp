// The kick with the shipped motions on the embedded world: the ball travels forward and straight,
// the robot stays up and the walk takes over again; a kick request waits for the walk to stand
// and lapses when it is not renewed; the kick scenario's figures.
#include <gtest/gtest.h>

#include <cmath>

#include "allocation_counter.hpp"
#include "scenario_support.hpp"
#include "strider/motion/motion_stage.hpp"
#include "strider/scenario/kick.hpp"
#include "strider/walk/walk_engine.hpp"

namespace strider::scenario {
namespace {

using testing::Shipped;
using testing::shipped;

KickOutcome kick(Side foot, double ahead_m, double inside_m, double yaw_rad, std::uint64_t seed) {
  const Shipped& s = shipped();
  const walk::WalkEngine engine(testing::nao(), s.walk);
  EmbeddedWorld world(testing::nao(), seed, true, PerceptionPath::Wire);
  KickTrial t;
  t.foot = foot;
  t.ball_ahead_m = ahead_m;
  t.ball_inside_m = inside_m;
  t.yaw_rad = yaw_rad;
  t.x_m = -3.0;
  return run_kick_trial(world, engine, s.motions, motion::MotionParams{}, s.walk.machine.servo, t);
}

TEST(Kick, EitherFootSendsTheBallOverAMetreAheadWithinFifteenDegreesAndStaysUp) {
  for (const Side foot : {Side::Left, Side::Right})
    for (const double ahead : {0.13, 0.15, 0.17}) {
      const KickOutcome o = kick(foot, ahead, 0.0, 0.4, 5);
      SCOPED_TRACE(::testing::Message() << "foot " << static_cast<int>(foot) << " ball " << ahead << " m ahead");
      EXPECT_TRUE(o.kicked);
      EXPECT_FALSE(o.fell);
      EXPECT_TRUE(o.stood);
      EXPECT_GT(o.forward_m, 1.0);
      EXPECT_LT(std::abs(o.direction_rad), 15.0 * std::numbers::pi / 180.0);
      EXPECT_LT(o.duration_s, 3.0);
    }
}

TEST(Kick, TheRightFootsKickMirrorsTheLeftFoots) {
  const KickOutcome l = kick(Side::Left, 0.15, 0.01, 0.0, 7);
  const KickOutcome r = kick(Side::Right, 0.15, 0.01, 0.0, 7);
  EXPECT_NEAR(l.distance_m, r.distance_m, 0.15);
  EXPECT_NEAR(l.direction_rad, -r.direction_rad, 0.05);
}

// Walking: a request waits until the walk has stood kick_settle_s (the caller stops it), and one
// not renewed lapses after kick_request_s.
TEST(MotionStage, AKickWaitsForTheWalkToStandAndAnUnrenewedRequestLapses) {
  const Shipped& s = shipped();
  walk::WalkEngine engine(testing::nao(), s.walk);
  const walk::WalkEngine initial = engine;
  motion::MotionParams params;
  motion::MotionStage stage(testing::nao(), s.motions, params, s.walk.machine.servo);
  EmbeddedWorld world(testing::nao(), 1, true, PerceptionPath::Wire);
  world.place(0.0, 0.0, 0.0);
  world.set_play_mode(protocol::PlayMode::PlayOn);
  planning::WalkCommand forward = planning::forward_command(s.walk.walk.planners);
  forward.step_length_m *= 0.3;  // the soccer player places the ball at VX 0.35 at most
  const auto cycle = [&](bool walk) {
    engine.set_command(forward, walk);
    world.step(stage.step(world.perception(), engine, [&] { engine = initial; }));
  };
  for (int c = 0; c < 150; ++c) cycle(true);  // start-up and walking
  ASSERT_NE(engine.telemetry().phase.state, walk::WalkState::Idle);
  // Asked once while walking on: the stage does not stop the walk, the request lapses.
  stage.request_kick(Side::Left);
  for (int c = 0; c < 50; ++c) cycle(true);
  EXPECT_FALSE(stage.kick_pending());
  EXPECT_EQ(stage.telemetry().kicks, 0u);
  // Asked every cycle: the walk stops, stands, and the kick plays; then the walk is back.
  std::size_t allocations = 0;
  int kicking_cycles = 0;
  for (int c = 0; c < 300; ++c) {
    if (stage.telemetry().kicks == 0) stage.request_kick(Side::Left);
    const strider::testing::AllocationCounter counter;
    cycle(false);
    allocations += counter.count();
    kicking_cycles += stage.telemetry().kind == motion::MotionKind::Kick ? 1 : 0;
  }
  EXPECT_EQ(stage.telemetry().kicks, 1u);
  EXPECT_GT(kicking_cycles, 50);
  EXPECT_EQ(stage.telemetry().falls, 0u);
  EXPECT_EQ(stage.telemetry().kind, motion::MotionKind::Walk);
  EXPECT_EQ(allocations, 0u);
}

TEST(KickScenario, ReportsEachKickAndRefusesToRunWithoutMotions) {
  RunOptions o = testing::short_options(1.0);
  o.walk = shipped().walk;
  o.motions = shipped().motions;
  o.episodes = 4;
  const ScenarioResult r = run_scenario("kick", testing::embedded(), o);
  EXPECT_EQ(r.value("kicks"), 4.0);
  EXPECT_EQ(r.value("falls"), 0.0);
  EXPECT_GT(r.value("forward_mean"), 1.0);
  ASSERT_EQ(r.tables.size(), 1u);
  EXPECT_EQ(r.tables[0].rows.size(), 4u);
  o.motions.reset();
  EXPECT_THROW(run_scenario("kick", testing::embedded(), o), std::invalid_argument);
}

}  // namespace
}  // namespace strider::scenario
