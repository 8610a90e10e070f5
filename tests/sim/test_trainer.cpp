// Trainer command parsing against the server's TrainerCommandParser semantics (FACTS.md,
// "Monitor / trainer port 3200").

#include <gtest/gtest.h>

#include <cmath>
#include <variant>

#include "strider/common/units.hpp"
#include "strider/sim/trainer.hpp"

namespace {

using strider::deg_to_rad;
using strider::protocol::PlayMode;
using strider::protocol::TeamSide;
using namespace strider::sim;

struct Parsed {
  std::vector<TrainerCommand> commands;
  TrainerCounters counters;
};

Parsed parse(std::string_view text) {
  strider::sexp::Document doc;
  Parsed p;
  parse_trainer_message(text, doc, p.commands, p.counters);
  return p;
}

template <typename T>
T only(const Parsed& p) {
  EXPECT_EQ(p.commands.size(), 1u);
  const T* c = std::get_if<T>(&p.commands.at(0));
  if (c == nullptr) throw std::runtime_error("wrong command type");
  return *c;
}

TEST(TrainerParser, AgentPosKeepsOrientation) {
  const auto p = parse("(agent (unum 1) (team Left) (pos -3.5 2 0.4))");
  const auto& c = only<AgentCommand>(p);
  EXPECT_EQ(c.agent, (TrainerAgent{1, TeamSide::Left}));
  ASSERT_TRUE(c.pos_world_p_torso_m);
  EXPECT_EQ(*c.pos_world_p_torso_m, Eigen::Vector3d(-3.5, 2, 0.4));
  EXPECT_FALSE(c.move_world_p_torso_m);
  EXPECT_EQ(p.counters.commands, 1u);
}

TEST(TrainerParser, MoveAngleConventionZeroFacesPlusYMinus90FacesPlusX) {
  // Trainer angle -> heading (0 faces +x, counter-clockwise, as beam's rot).
  const std::pair<double, double> cases[] = {{0, 90}, {-90, 0}, {90, 180}, {180, 270}, {45, 135}};
  for (const auto& [ang, heading_deg] : cases) {
    const auto p = parse("(agent (team Right) (unum 3) (move 1 2 0.35 " + std::to_string(ang) + "))");
    const auto& c = only<AgentCommand>(p);
    EXPECT_EQ(c.agent, (TrainerAgent{3, TeamSide::Right}));
    ASSERT_TRUE(c.move_world_p_torso_m);
    EXPECT_EQ(*c.move_world_p_torso_m, Eigen::Vector3d(1, 2, 0.35));
    // The facing direction the heading gives must be the one the trainer angle names.
    const Eigen::Vector2d facing(std::cos(c.move_heading_rad), std::sin(c.move_heading_rad));
    const Eigen::Vector2d expected(std::cos(deg_to_rad(heading_deg)), std::sin(deg_to_rad(heading_deg)));
    EXPECT_LT((facing - expected).norm(), 1e-12) << "ang " << ang;
  }
  const auto& plus_x = only<AgentCommand>(parse("(agent (unum 1) (team Left) (move 0 0 0.4 -90))"));
  EXPECT_NEAR(std::cos(plus_x.move_heading_rad), 1.0, 1e-12);
  const auto& plus_y = only<AgentCommand>(parse("(agent (unum 1) (team Left) (move 0 0 0.4 0))"));
  EXPECT_NEAR(std::sin(plus_y.move_heading_rad), 1.0, 1e-12);
}

TEST(TrainerParser, AgentWithPosAndMoveAppliesBoth) {
  const auto& c = only<AgentCommand>(parse("(agent (unum 2) (team Left) (pos 1 1 1) (move 2 2 0.4 10))"));
  EXPECT_TRUE(c.pos_world_p_torso_m);
  EXPECT_TRUE(c.move_world_p_torso_m);
}

TEST(TrainerParser, AgentNeedsUnumAndTeam) {
  for (const char* text : {"(agent (team Left) (pos 1 1 1))", "(agent (unum 1) (pos 1 1 1))",
                           "(agent (unum 1) (team None) (pos 1 1 1))", "(agent (unum x) (team Left) (pos 1 1 1))",
                           "(agent (unum 1) (team Left) (pos 1 1))", "(agent (unum 1) (team Left) (pos 1 a 1))"}) {
    const auto p = parse(text);
    EXPECT_TRUE(p.commands.empty()) << text;
    EXPECT_EQ(p.counters.rejected_commands, 1u) << text;
    EXPECT_EQ(p.counters.unknown_commands, 0u) << text;
  }
  // A bad move after a good pos: the server has already applied the pos.
  const auto p = parse("(agent (unum 1) (team Left) (pos 1 1 1) (move 1 2 3))");
  EXPECT_EQ(p.counters.rejected_commands, 1u);
  const auto& c = only<AgentCommand>(p);
  EXPECT_TRUE(c.pos_world_p_torso_m);
  EXPECT_FALSE(c.move_world_p_torso_m);
}

TEST(TrainerParser, Ball) {
  const auto& both = only<BallCommand>(parse("(ball (pos 1 2 0.042) (vel 0.5 0 0))"));
  EXPECT_EQ(both.world_p_ball_m, Eigen::Vector3d(1, 2, 0.042));
  EXPECT_EQ(both.world_v_ball_m_s, Eigen::Vector3d(0.5, 0, 0));
  const auto& vel = only<BallCommand>(parse("(ball (vel 0 1 0))"));
  EXPECT_FALSE(vel.world_p_ball_m);
  EXPECT_TRUE(vel.world_v_ball_m_s);
  EXPECT_EQ(parse("(ball (pos 1 2))").counters.rejected_commands, 1u);
}

TEST(TrainerParser, GameCommands) {
  EXPECT_EQ(only<PlayModeCommand>(parse("(playMode PlayOn)")).mode, PlayMode::PlayOn);
  EXPECT_EQ(only<PlayModeCommand>(parse("(playMode corner_kick_left)")).mode, PlayMode::CornerKickLeft);
  EXPECT_EQ(only<PlayModeCommand>(parse("(playMode KickOff_Right)")).mode, PlayMode::KickOffRight);
  EXPECT_EQ(parse("(playMode Nonsense)").counters.rejected_commands, 1u);
  EXPECT_EQ(only<KickOffCommand>(parse("(kickOff Right)")).side, TeamSide::Right);
  EXPECT_EQ(only<KickOffCommand>(parse("(kickOff Left)")).side, TeamSide::Left);
  EXPECT_EQ(parse("(kickOff Middle)").counters.rejected_commands, 1u);
  EXPECT_EQ(only<GameTimeCommand>(parse("(time 0)")).game_time_s, 0.0);
  EXPECT_EQ(only<GameTimeCommand>(parse("(time 123.5)")).game_time_s, 123.5);
  EXPECT_EQ(parse("(time -1)").counters.rejected_commands, 1u);
  const auto& score = only<ScoreCommand>(parse("(score (left 2) (right 1))"));
  EXPECT_EQ(score.left, 2);
  EXPECT_EQ(score.right, 1);
  EXPECT_EQ(parse("(score (left 2))").counters.rejected_commands, 1u);
  EXPECT_EQ(parse("(score (left -1) (right 0))").counters.rejected_commands, 1u);
  only<DropBallCommand>(parse("(dropBall)"));
  only<RequestFullStateCommand>(parse("(reqfullstate)"));
  only<KillSimCommand>(parse("(killsim)"));
  EXPECT_EQ(only<KillCommand>(parse("(kill (unum 4) (team Right))")).agent, (TrainerAgent{4, TeamSide::Right}));
  EXPECT_EQ(parse("(kill)").counters.rejected_commands, 1u);
}

TEST(TrainerParser, SeveralCommandsInOneMessageInOrder) {
  const auto p = parse("(playMode PlayOn)(agent (unum 1) (team Left) (pos 0 0 0.4))(reqfullstate)");
  ASSERT_EQ(p.commands.size(), 3u);
  EXPECT_TRUE(std::holds_alternative<PlayModeCommand>(p.commands[0]));
  EXPECT_TRUE(std::holds_alternative<AgentCommand>(p.commands[1]));
  EXPECT_TRUE(std::holds_alternative<RequestFullStateCommand>(p.commands[2]));
  EXPECT_EQ(p.counters.commands, 3u);
}

TEST(TrainerParser, UnknownAndGarbageAreIgnoredAndCounted) {
  // Unknown names are skipped (the server logs "Couldn't parse command" for each), the rest runs.
  auto p = parse("(jump 1)(playMode PlayOn)(select (unum 1))  bare");
  EXPECT_EQ(p.commands.size(), 1u);
  EXPECT_EQ(p.counters.unknown_commands, 3u);
  // Not an S-expression: dropped whole.
  for (const char* text : {"(playMode PlayOn", "(playMode PlayOn))", "((((", ")"}) {
    p = parse(text);
    EXPECT_TRUE(p.commands.empty()) << text;
    EXPECT_EQ(p.counters.malformed_messages, 1u) << text;
  }
  p = parse("");
  EXPECT_TRUE(p.commands.empty());
  EXPECT_EQ(p.counters.malformed_messages, 0u);
}

}  // namespace
