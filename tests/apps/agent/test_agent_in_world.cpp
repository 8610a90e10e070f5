// The agent's whole cycle (agent::AgentTick: the behaviour, the motion stage, the walk, the world
// model, the head) in the embedded world on the wire perception with the server's noise: moved
// away unknown to it, it finds itself again from the landmarks and walks back to its formation
// position, facing the ball, as `strider-agent --formation` does on a server; playing
// (`strider-agent --play`), the lone striker dribbles the ball into the opponent goal from the
// kick-off and from in front of the ball, and takes a free kick with one kick.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <optional>
#include <tuple>

#include "strider/agent/agent_tick.hpp"
#include "strider/scenario/embedded_world.hpp"
#include "strider/walk/walk_engine.hpp"
#include "strider/world/field.hpp"
#include "strider_test_paths.hpp"

namespace strider {
namespace {

std::filesystem::path source(const char* p) { return strider::testing::source_dir() / p; }

struct Outcome {
  double moved_m = 0.0;         // from the formation position, after the move
  double distance_m = 0.0;      // ... at the end
  double facing_error_rad = 0.0;  // off the direction of the ball
  double torso_z_m = 0.0;
  bool localised = false;
};

// The robot beams to (fx, fy) facing +x, stands 2 s, is moved to (x, y) facing yaw without being
// told, and then runs run_s seconds of the formation behaviour.
Outcome back_to_formation(double fx, double fy, double x, double y, double yaw, double run_s) {
  const robot::RobotModel model = robot::load_robot_model(source("config/robots/nao.yaml"), 0);
  const walk::WalkEngineConfig config = walk::load_walk_engine_config(source("params"));
  scenario::EmbeddedWorld world(model, 7, true, scenario::PerceptionPath::Wire);
  world.place(fx, fy, 0.0);
  world.set_play_mode(protocol::PlayMode::PlayOn);
  agent::AgentTick tick(model, config, policy::ResidualPolicy(), std::nullopt, nullptr, source("params"));
  tick.set_team("Strider", 1);
  tick.note_beam(fx, fy, 0.0, false);
  tick.set_formation(true);
  const auto cycles = [&](double seconds) {
    for (int c = 0; c < static_cast<int>(std::lround(seconds / kCycle_s)); ++c)
      world.step(tick.step(world.perception(), protocol::PlayMode::PlayOn));
  };
  cycles(2.0);
  // (move ... ang): ang 0 faces +y, -90 faces +x.
  world.world().move_agent(0, Eigen::Vector3d(x, y, world.truth().world_p_torso_m.z()),
                           yaw * 180.0 / std::numbers::pi - 90.0);
  cycles(0.1);
  Outcome o;
  o.moved_m = std::hypot(world.truth().world_p_torso_m.x() - fx, world.truth().world_p_torso_m.y() - fy);
  cycles(run_s);
  const scenario::GroundTruth& g = world.truth();
  o.distance_m = std::hypot(g.world_p_torso_m.x() - fx, g.world_p_torso_m.y() - fy);
  const Eigen::Vector2d to_ball = g.world_p_ball_m.head<2>() - g.world_p_torso_m.head<2>();
  o.facing_error_rad = std::abs(std::remainder(std::atan2(to_ball.y(), to_ball.x()) - g.yaw_rad(), 2.0 * std::numbers::pi));
  o.torso_z_m = g.world_p_torso_m.z();
  o.localised = tick.world().localised;
  return o;
}

TEST(AgentTickInTheEmbeddedWorld, MovedAwayItWalksBackToItsFormationPositionFacingTheBall) {
  for (const auto& [x, y, yaw] : {std::tuple{-4.0, -1.5, 2.5}, std::tuple{-10.5, 4.0, -1.0}}) {
    const Outcome o = back_to_formation(-8.0, 1.0, x, y, yaw, 40.0);
    EXPECT_GT(o.moved_m, 3.0);
    EXPECT_TRUE(o.localised);
    EXPECT_LT(o.distance_m, 0.3) << "moved to " << x << ", " << y;
    EXPECT_LT(o.facing_error_rad, 0.3) << "moved to " << x << ", " << y;
    EXPECT_GT(o.torso_z_m, 0.25) << "moved to " << x << ", " << y;  // standing
  }
}

struct Dribbled {
  std::optional<double> goal_s;  // when the ball crossed the goal line between the posts
  double ball_x_m = 0.0;          // where the ball ended (or crossed)
  double lowest_torso_m = 1.0;
};

// Player 9 of the left team alone with the ball, playing from (x, y, yaw) in PlayOn.
Dribbled play(double x, double y, double yaw, double bx, double by, double limit_s) {
  const robot::RobotModel model = robot::load_robot_model(source("config/robots/nao.yaml"), 0);
  const walk::WalkEngineConfig config = walk::load_walk_engine_config(source("params"));
  scenario::EmbeddedWorld world(model, 11, true, scenario::PerceptionPath::Wire, 9);
  world.place(x, y, yaw);
  world.world().set_ball(Eigen::Vector3d(bx, by, 0.042));
  world.set_play_mode(protocol::PlayMode::PlayOn);
  agent::AgentTick tick(model, config, policy::ResidualPolicy(), std::nullopt, nullptr, source("params"));
  tick.set_team("Strider", 9);
  tick.note_beam(x, y, yaw, false);
  tick.set_home(-2.5, -3.0, 0.0);
  tick.set_play(true);
  Dribbled d;
  for (int c = 0; c < static_cast<int>(std::lround(limit_s / kCycle_s)); ++c) {
    world.step(tick.step(world.perception(), protocol::PlayMode::PlayOn));
    const scenario::GroundTruth& g = world.truth();
    d.lowest_torso_m = std::min(d.lowest_torso_m, g.world_p_torso_m.z());
    d.ball_x_m = g.world_p_ball_m.x();
    if (g.world_p_ball_m.x() > world::kFieldLength_m / 2 && std::abs(g.world_p_ball_m.y()) < world::kGoalWidth_m / 2) {
      d.goal_s = c * kCycle_s;
      break;
    }
  }
  return d;
}

TEST(AgentTickInTheEmbeddedWorld, PlayingAloneTheStrikerDribblesTheBallIntoTheGoalFromAnywhere) {
  // Behind the ball, beside it, in front of it (facing the own goal, the ball between), near the
  // side line; the goal is 9 to 15 m away.
  double sum_s = 0.0;
  int goals = 0;
  for (const auto& [x, y, yaw, bx, by] : {std::tuple{0.0, 0.0, 0.0, 0.45, 0.0}, std::tuple{2.0, 3.0, -1.0, 3.0, 1.0},
                                          std::tuple{4.0, -2.0, 0.5, 3.0, -3.0}, std::tuple{6.0, 0.0, 3.0, 4.0, 0.5},
                                          std::tuple{1.0, 5.0, 0.0, 2.0, 4.0}, std::tuple{3.0, -1.0, 1.5, 3.5, -1.5}}) {
    const Dribbled d = play(x, y, yaw, bx, by, 90.0);
    std::printf("from (%.1f, %.1f), the ball at (%.1f, %.1f): %s %.1f s\n", x, y, bx, by, d.goal_s ? "a goal in" : "no goal in",
                d.goal_s.value_or(90.0));
    EXPECT_TRUE(d.goal_s) << "from " << x << ", " << y << ": the ball ended at x " << d.ball_x_m;
    EXPECT_GT(d.lowest_torso_m, 0.25) << "from " << x << ", " << y;  // it did not fall
    if (d.goal_s) {
      sum_s += *d.goal_s;
      ++goals;
    }
  }
  std::printf("%d goals of 6, %.1f s on average\n", goals, goals > 0 ? sum_s / goals : 0.0);
  if (goals > 0) {
    EXPECT_LT(sum_s / goals, 55.0);
  }
}

// A free kick of the left team, number 9 near the ball: it places the ball before a foot and
// kicks it, once; the referee's PlayOn follows the touch, as the server's does; then the taker
// keeps off the ball (nobody else touches it here) for the 15 s watched.
TEST(AgentTickInTheEmbeddedWorld, AFreeKickIsTakenWithOneKick) {
  for (const auto& [x, y, yaw] : {std::tuple{2.2, 0.3, 0.0}, std::tuple{3.5, 1.5, -2.0}}) {
    const robot::RobotModel model = robot::load_robot_model(source("config/robots/nao.yaml"), 0);
    const walk::WalkEngineConfig config = walk::load_walk_engine_config(source("params"));
    scenario::EmbeddedWorld world(model, 5, true, scenario::PerceptionPath::Wire, 9);
    world.place(x, y, yaw);
    const Eigen::Vector3d ball0(3.0, 0.5, 0.042);
    world.world().set_ball(ball0);
    protocol::PlayMode mode = protocol::PlayMode::FreeKickLeft;
    world.set_play_mode(mode);
    agent::AgentTick tick(model, config, policy::ResidualPolicy(), std::nullopt, nullptr, source("params"));
    tick.set_team("Strider", 9);
    tick.note_beam(x, y, yaw, false);
    tick.set_home(-2.5, -3.0, 0.0);
    tick.set_play(true);
    double lowest_torso_m = 1.0, nearest_after_m = 10.0, touched_s = -1.0;
    for (int c = 0; c < static_cast<int>(std::lround(30.0 / kCycle_s)); ++c) {
      world.step(tick.step(world.perception(), mode));
      const scenario::GroundTruth& g = world.truth();
      lowest_torso_m = std::min(lowest_torso_m, g.world_p_torso_m.z());
      if (touched_s < 0.0 && (g.world_p_ball_m - ball0).head<2>().norm() > 0.05) {
        touched_s = c * kCycle_s;
        mode = protocol::PlayMode::PlayOn;
        world.set_play_mode(mode);
      }
      // The taker's bar lasts until somebody else touches the ball, at most taker_bar_max_s.
      if (touched_s >= 0.0 && c * kCycle_s > touched_s + 1.0 && c * kCycle_s < touched_s + 15.0)
        nearest_after_m = std::min(nearest_after_m, (g.world_p_ball_m - g.world_p_torso_m).head<2>().norm());
    }
    SCOPED_TRACE(::testing::Message() << "from " << x << ", " << y);
    EXPECT_GE(touched_s, 0.0);
    EXPECT_LT(touched_s, 20.0);
    EXPECT_EQ(tick.motion().telemetry().kicks, 1u);
    EXPECT_GT((world.truth().world_p_ball_m - ball0).head<2>().norm(), 1.5);
    EXPECT_GT(lowest_torso_m, 0.25);  // it did not fall
    EXPECT_GT(nearest_after_m, 0.3);  // no second touch
    std::printf("free kick from (%.1f, %.1f): touched at %.1f s, the ball %.2f m on\n", x, y, touched_s,
                (world.truth().world_p_ball_m - ball0).head<2>().norm());
  }
}

}  // namespace
}  // namespace strider
