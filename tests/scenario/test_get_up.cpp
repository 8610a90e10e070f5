// The motion stage on the embedded world with the shipped parameters: the robot knocked over is
// found down, gets up and walks again; the stage's cycle allocates nothing; the get-up scenario's
// figures.
#include <gtest/gtest.h>

#include "allocation_counter.hpp"
#include "scenario_support.hpp"
#include "strider/motion/motion_stage.hpp"
#include "strider/scenario/get_up.hpp"
#include "strider/walk/walk_engine.hpp"

namespace strider::scenario {
namespace {

using motion::FallDirection;
using motion::LyingOn;

using testing::Shipped;
using testing::shipped;

GetUpOutcome trial(FallDirection d, bool push, bool walking, std::uint64_t seed) {
  const Shipped& s = shipped();
  const walk::WalkEngine engine(testing::nao(), s.walk);
  EmbeddedWorld world(testing::nao(), seed, true, PerceptionPath::Wire);
  GetUpTrial t;
  t.direction = d;
  t.push = push;
  t.impulse_n_s = 5.0;
  t.walking = walking;
  return run_get_up_trial(world, engine, s.motions, motion::MotionParams{}, s.walk.machine.servo, t);
}

TEST(GetUp, TheDeliberateFallsLieTheRobotOnTheAskedSide) {
  EXPECT_EQ(trial(FallDirection::Front, false, false, 1).lying, LyingOn::Front);
  EXPECT_EQ(trial(FallDirection::Back, false, false, 1).lying, LyingOn::Back);
  EXPECT_EQ(trial(FallDirection::Left, false, false, 1).lying, LyingOn::Left);
  EXPECT_EQ(trial(FallDirection::Right, false, false, 1).lying, LyingOn::Right);
}

TEST(GetUp, UpFromTheFrontAndTheBackWithinFourSecondsAndStandingTwoSecondsLater) {
  for (const FallDirection d : {FallDirection::Front, FallDirection::Back})
    for (const bool push : {false, true}) {
      const GetUpOutcome o = trial(d, push, false, 3);
      SCOPED_TRACE(::testing::Message() << "direction " << static_cast<int>(d) << " push " << push);
      ASSERT_TRUE(o.fell);
      EXPECT_TRUE(o.stayed_up);
      EXPECT_LT(o.time_to_stand_s, 4.0);
      EXPECT_EQ(o.frozen_cycles, 0);
    }
}

TEST(GetUp, UpFromEitherSideAndStandingTwoSecondsLater) {
  for (const FallDirection d : {FallDirection::Left, FallDirection::Right}) {
    const GetUpOutcome o = trial(d, false, false, 3);
    SCOPED_TRACE(::testing::Message() << "direction " << static_cast<int>(d));
    ASSERT_TRUE(o.fell);
    EXPECT_TRUE(o.stayed_up);
    EXPECT_LT(o.time_to_stand_s, 8.0);  // the roll, a get-up and, mostly, a second one
    EXPECT_LE(o.get_ups, 3u);
  }
}

TEST(MotionStage, FallGetUpAndTheWalksRestartAllocateNothing) {
  const Shipped& s = shipped();
  walk::WalkEngine engine(testing::nao(), s.walk);
  const walk::WalkEngine initial = engine;
  motion::MotionStage stage(testing::nao(), s.motions, motion::MotionParams{}, s.walk.machine.servo);
  EmbeddedWorld world(testing::nao(), 1, true, PerceptionPath::Wire);
  world.place(0.0, 0.0, 0.0);
  world.set_play_mode(protocol::PlayMode::PlayOn);
  std::size_t allocations = 0;
  for (int c = 0; c < 50 * 12; ++c) {
    if (c == 100) stage.request_fall(FallDirection::Front);
    const strider::testing::AllocationCounter counter;
    const protocol::EffectorCommand& cmd = stage.step(world.perception(), engine, [&] { engine = initial; });
    allocations += counter.count();
    world.step(cmd);
  }
  EXPECT_EQ(stage.telemetry().falls, 1u);
  EXPECT_GE(stage.telemetry().stood_up, 1u);
  EXPECT_EQ(stage.telemetry().kind, motion::MotionKind::Walk);
  EXPECT_EQ(allocations, 0u);
}

TEST(GetUpScenario, ReportsEachSideAndCountsOnlyTrialsThatLayOnIt) {
  RunOptions o = testing::short_options(1.0);
  o.walk = shipped().walk;
  o.motions = shipped().motions;
  o.episodes = 1;
  const ScenarioResult r = run_scenario("get-up", testing::embedded(), o);
  for (const char* side : {"front", "back", "left", "right"}) {
    const double trials = r.value(std::string(side) + "_trials");
    EXPECT_LE(trials, 1.0) << side;
    EXPECT_LE(r.value(std::string(side) + "_stood_up"), trials) << side;
  }
  EXPECT_EQ(r.value("front_trials"), 1.0);
  EXPECT_EQ(r.value("front_stood_up"), 1.0);
  EXPECT_LT(r.value("front_time_max"), 4.0);
  ASSERT_EQ(r.tables.size(), 1u);
  EXPECT_EQ(r.tables[0].rows.size(), 4u);
  o.motions.reset();
  EXPECT_THROW(run_scenario("get-up", testing::embedded(), o), std::invalid_argument);
}

}  // namespace
}  // namespace strider::scenario
