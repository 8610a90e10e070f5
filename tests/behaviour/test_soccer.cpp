// The soccer player: who plays the ball, where the others go in each play mode, that the right
// team's decisions are the left team's turned round, and that following the striker's requests in
// a kinematic model of the walk and the ball (the ball pushed by the feet, rolling with the
// server's friction) scores from starts behind, beside and in front of the ball.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <optional>

#include "kinematic_walk.hpp"
#include "strider/behaviour/soccer.hpp"
#include "strider/world/field.hpp"

namespace strider::behaviour {
namespace {

using protocol::PlayMode;
using protocol::TeamSide;

using testing::advance;
using testing::at;

world::WorldState with_ball(world::WorldState s, double bx, double by) {
  s.ball_known = true;
  s.ball_p_m = {bx, by};
  return s;
}

SoccerInput input(const world::WorldState& s, PlayMode mode, int unum, TeamSide side = TeamSide::Left) {
  SoccerInput in;
  in.world = &s;
  in.mode = mode;
  in.side = side;
  in.unum = unum;
  in.game_time_s = 10.01;  // nobody's say slot ... (cycle 500: slot 250 % 11 = 8, number 9's)
  return in;
}

protocol::HeardMessage heard(std::string_view team, std::string_view text) {
  protocol::HeardMessage m;
  m.team.assign(team);
  m.direction_rad = 0.5;
  m.message.assign(text);
  return m;
}

TEST(SoccerPlayer, StandsWhileTheGameIsStopped) {
  for (const PlayMode m : {PlayMode::BeforeKickOff, PlayMode::GoalLeft, PlayMode::GoalRight, PlayMode::GameOver}) {
    SoccerPlayer p;
    const world::WorldState s = with_ball(at(-1, 0, 0), 0, 0);
    const SoccerDecision d = p.step(input(s, m, 11), 0.0);
    EXPECT_EQ(d.skill, Skill::Stand);
    EXPECT_EQ(d.message.verb, walk::SteeringVerb::Stop);
  }
}

TEST(SoccerPlayer, TheLowestClaimOfTheTeamPlaysTheBallTiesGoingToTheLowerNumber) {
  const world::WorldState s = with_ball(at(-3, 0, 0), 0, 0);  // about 4.5 s from the ball
  {
    SoccerPlayer p;  // alone: it plays
    EXPECT_EQ(p.step(input(s, PlayMode::PlayOn, 9), 0.0).role, Role::Striker);
  }
  {
    SoccerPlayer p;  // a teammate is nearer: position
    p.hear(heard("Strider", "S7c20"), "Strider", 0.0);
    const SoccerDecision d = p.step(input(s, PlayMode::PlayOn, 9), 0.1);
    EXPECT_EQ(d.role, Role::Supporter);
    EXPECT_EQ(d.skill, Skill::Position);
    // ... until its claim is older than claim_timeout_s.
    EXPECT_EQ(p.step(input(s, PlayMode::PlayOn, 9), 1.5).role, Role::Striker);
  }
  {
    SoccerPlayer p;  // the other team's talk, and our own words, do not count
    p.hear(heard("Other", "S7c20"), "Strider", 0.0);
    protocol::HeardMessage self = heard("Strider", "S7c20");
    self.direction_rad.reset();
    p.hear(self, "Strider", 0.0);
    EXPECT_EQ(p.step(input(s, PlayMode::PlayOn, 9), 0.1).role, Role::Striker);
  }
  {
    SoccerPlayer a, b;  // the same cost: the lower number plays
    const double cost = a.step(input(s, PlayMode::PlayOn, 9), 0.0).cost_s;
    char text[24];
    std::snprintf(text, sizeof text, "S7c%d", static_cast<int>(std::lround(cost * 10)));
    SoccerPlayer c;
    c.hear(heard("Strider", text), "Strider", 0.0);
    EXPECT_EQ(c.step(input(s, PlayMode::PlayOn, 9), 0.0).role, Role::Supporter);
    std::snprintf(text, sizeof text, "S10c%d", static_cast<int>(std::lround(cost * 10)));
    b.hear(heard("Strider", text), "Strider", 0.0);
    EXPECT_EQ(b.step(input(s, PlayMode::PlayOn, 9), 0.0).role, Role::Striker);
  }
}

TEST(SoccerPlayer, ItSaysItsClaimInItsSlotOnly) {
  SoccerPlayer p;
  const world::WorldState s = with_ball(at(-3, 0, 0), 0.5, -0.2);
  SoccerInput in = input(s, PlayMode::PlayOn, 9);
  const SoccerDecision quiet = p.step(input(s, PlayMode::PlayOn, 3), 0.0);
  EXPECT_FALSE(quiet.say);
  const SoccerDecision d = p.step(in, 0.0);  // 10.01 s is number 9's slot
  ASSERT_TRUE(d.say);
  const auto c = decode_claim(d.say->view());
  ASSERT_TRUE(c && c->ball_m);
  EXPECT_EQ(c->unum, 9);
  EXPECT_NEAR(c->cost_s, d.cost_s, 0.05 + 1e-9);
  EXPECT_NEAR(c->ball_m->x(), 0.5, 1e-9);
}

TEST(SoccerPlayer, AFallenOrLostPlayerClaimsNothing) {
  SoccerPlayer p;
  world::WorldState s = with_ball(at(-3, 0, 0), 0, 0);
  SoccerInput in = input(s, PlayMode::PlayOn, 9);
  in.down = true;
  EXPECT_EQ(p.step(in, 0.0).cost_s, kMaxClaimCost_s);
  s.localised = false;
  in.down = false;
  EXPECT_EQ(p.step(in, 0.0).cost_s, kMaxClaimCost_s);
}

TEST(SoccerPlayer, TheGoalieStandsBetweenTheBallAndTheGoalCentre) {
  SoccerPlayer p;
  p.hear(heard("Strider", "S9c5"), "Strider", 0.0);  // a field player has the ball
  for (const double by : {-6.0, 0.0, 4.0}) {
    const world::WorldState s = with_ball(at(-14, 0, 0), -5, by);
    const SoccerDecision d = p.step(input(s, PlayMode::PlayOn, 1), 0.0);
    EXPECT_EQ(d.role, Role::Goalie);
    EXPECT_EQ(d.skill, Skill::Guard);
    EXPECT_GT(d.target.x_m, -15.0 + 0.2);
    EXPECT_LT(d.target.x_m, -15.0 + 0.8);
    EXPECT_LT(std::abs(d.target.y_m), world::kGoalWidth_m / 2);
    if (by != 0.0) {
      EXPECT_GT(d.target.y_m * by, 0.0);  // the side of the ball
    }
  }
}

TEST(SoccerPlayer, TheGoalieDivesForAShotItCannotBlockStanding) {
  const auto shot = [](double vx, double vy, TeamSide side = TeamSide::Left) {
    SoccerPlayer p;
    p.hear(heard("Strider", "S9c5"), "Strider", 0.0);
    const double s = side == TeamSide::Left ? 1.0 : -1.0;  // the right team's field is turned round
    world::WorldState w = with_ball(at(-14.4 * s, 0, side == TeamSide::Left ? 0.0 : std::numbers::pi), -12 * s, 0);
    w.ball_v_m_s = Eigen::Vector2d(vx, vy) * s;
    return p.step(input(w, PlayMode::PlayOn, 1, side), 0.0);
  };
  // 0.8 s to the goalie's line, passing 0.72 m to its left: it dives left.
  SoccerDecision d = shot(-3.0, 0.9);
  EXPECT_EQ(d.skill, Skill::Dive);
  ASSERT_TRUE(d.dive);
  EXPECT_EQ(*d.dive, walk::FallSide::Left);
  d = shot(-3.0, -0.9);
  ASSERT_TRUE(d.dive);
  EXPECT_EQ(*d.dive, walk::FallSide::Right);
  d = shot(-3.0, 0.9, TeamSide::Right);  // the same shot at the right team's goal
  ASSERT_TRUE(d.dive);
  EXPECT_EQ(*d.dive, walk::FallSide::Left);
  EXPECT_FALSE(shot(-3.0, 0.1).dive);   // at it: it blocks, standing
  EXPECT_FALSE(shot(-3.0, 3.0).dive);   // wide of the goal
  EXPECT_FALSE(shot(-0.5, 0.2).dive);   // slow: it walks there
  EXPECT_FALSE(shot(1.0, 0.5).dive);    // going away
}

TEST(SoccerPlayer, SupportersKeepOutOfTheOwnPenaltyAreaAndAwayFromTheBall) {
  for (const auto& [bx, by] : {std::pair{-14.0, 0.0}, std::pair{-12.0, 2.0}, std::pair{5.0, -3.0}}) {
    for (const PlayMode m : {PlayMode::PlayOn, PlayMode::FreeKickRight, PlayMode::KickInRight}) {
      SoccerPlayer p;
      p.set_home({-10.0, 0.0, 0.0});
      p.hear(heard("Strider", "S9c1"), "Strider", 0.0);
      const world::WorldState s = with_ball(at(-8, 1, 0), bx, by);
      const SoccerDecision d = p.step(input(s, m, 3), 0.0);
      EXPECT_EQ(d.skill, Skill::Position);
      const bool in_area = d.target.x_m < -15.0 + world::kPenaltyLength_m && std::abs(d.target.y_m) < 3.0;
      EXPECT_FALSE(in_area) << d.target.x_m << " " << d.target.y_m;
      const double keep = m == PlayMode::PlayOn ? 1.5 : 2.0;
      EXPECT_GE(std::hypot(d.target.x_m - bx, d.target.y_m - by), keep - 1e-9);
    }
  }
}

TEST(SoccerPlayer, AtTheOpponentsKickOffEverybodyWaitsOutsideTheCentreCircle) {
  SoccerPlayer p;
  p.set_home({-0.45, 0.0, 0.0});  // the kick-off taker's beam pose
  const world::WorldState s = with_ball(at(-0.45, 0, 0), 0, 0);
  const SoccerDecision d = p.step(input(s, PlayMode::KickOffRight, 11), 0.0);
  EXPECT_NE(d.skill, Skill::Dribble);
  EXPECT_GT(std::hypot(d.target.x_m, d.target.y_m), world::kCentreCircleRadius_m);
  EXPECT_LE(d.target.x_m, 0.0);
  // Its own kick-off: it plays the ball.
  SoccerPlayer q;
  EXPECT_EQ(q.step(input(s, PlayMode::KickOffLeft, 11), 0.0).role, Role::Striker);
}

TEST(SoccerPlayer, TheTakerOfAnOwnSetPlayKicksTheBallThenLeavesItUntilAnotherPlayerTouchesIt) {
  SoccerPlayer p;
  const world::WorldState s = with_ball(at(-0.3, 0, 0), 0, 0);  // behind the ball, facing the goal
  const SoccerDecision tap = p.step(input(s, PlayMode::KickOffLeft, 11), 0.0);
  EXPECT_EQ(tap.role, Role::Striker);
  EXPECT_EQ(tap.skill, Skill::Kick);  // set plays are kicked: one touch
  EXPECT_GT(tap.message.vx_fraction, 0.0);
  EXPECT_LE(tap.message.vx_fraction, SoccerParams{}.kick_max_speed + 1e-12);  // placing the ball: slow steps
  // Its touch turned the mode to PlayOn: it claims nothing and stands back until another player
  // has touched the ball.
  const world::WorldState after = with_ball(at(-0.3, 0, 0), 0.5, 0);
  for (const double t : {0.02, 2.0, 4.9, 12.0}) {
    const SoccerDecision d = p.step(input(after, PlayMode::PlayOn, 11), t);
    EXPECT_NE(d.role, Role::Striker) << t;
    EXPECT_EQ(d.skill, Skill::Wait) << t;
    EXPECT_EQ(d.cost_s, kMaxClaimCost_s) << t;
    EXPECT_LT(d.target.x_m, 0.5) << t;
  }
  // A player next to the ball that lies still has not touched it; one that moves it has.
  world::WorldState beside = after;
  beside.players[world::player_slot(false, 7)].known = true;
  beside.players[world::player_slot(false, 7)].p_m = Eigen::Vector2d(0.7, 0.05);
  EXPECT_NE(p.step(input(beside, PlayMode::PlayOn, 11), 12.1).role, Role::Striker);
  world::WorldState touched = with_ball(beside, 0.8, 0);
  touched.players[world::player_slot(false, 7)].p_m = Eigen::Vector2d(0.9, 0.05);
  EXPECT_EQ(p.step(input(touched, PlayMode::PlayOn, 11), 12.2).role, Role::Striker);
  // Nobody touches it: the bar ends after taker_bar_max_s.
  SoccerPlayer r;
  r.step(input(s, PlayMode::KickOffLeft, 11), 0.0);
  EXPECT_NE(r.step(input(after, PlayMode::PlayOn, 11), 0.02).role, Role::Striker);
  EXPECT_NE(r.step(input(after, PlayMode::PlayOn, 11), SoccerParams{}.taker_bar_max_s - 0.1).role, Role::Striker);
  EXPECT_EQ(r.step(input(after, PlayMode::PlayOn, 11), SoccerParams{}.taker_bar_max_s + 0.1).role, Role::Striker);
  // A player that was not the taker is not barred.
  SoccerPlayer q;
  q.hear(heard("Strider", "S11c1"), "Strider", 0.0);
  const world::WorldState near = with_ball(at(-1.2, 1.0, 0), 0, 0);
  EXPECT_NE(q.step(input(near, PlayMode::KickOffLeft, 10), 0.0).role, Role::Striker);
  EXPECT_EQ(q.step(input(with_ball(near, 0.5, 0), PlayMode::PlayOn, 10), 1.5).role, Role::Striker);
}

TEST(SoccerPlayer, AtAnOwnSetPlayTheSupporterNearestToWhereTheKickLandsWaitsThere) {
  // The ball at a free kick at (2, 1); number 9 claims it (the striker); 10 is nearer to where
  // the kick lands (receive_m towards the goal) than 11, which 10 sees.
  const Eigen::Vector2d ball(2.0, 1.0);
  const Eigen::Vector2d land = ball + (Eigen::Vector2d(15.3, 0.0) - ball).normalized() * SoccerParams{}.receive_m;
  world::WorldState s10 = with_ball(at(3.0, 2.5, 0.0), ball.x(), ball.y());
  s10.players[world::player_slot(true, 11)].known = true;
  s10.players[world::player_slot(true, 11)].p_m = Eigen::Vector2d(-3.0, -2.0);
  SoccerPlayer p10;
  p10.hear(heard("Strider", "S9c1"), "Strider", 0.0);
  const SoccerDecision d = p10.step(input(s10, PlayMode::FreeKickLeft, 10), 0.0);
  EXPECT_EQ(d.role, Role::Supporter);
  EXPECT_EQ(d.skill, Skill::Receive);
  EXPECT_NEAR(std::hypot(d.target.x_m - land.x(), d.target.y_m - land.y()), 0.5, 1e-9);
  // Number 11, further away and seeing 10 nearer, keeps its formation spot.
  world::WorldState s11 = with_ball(at(-3.0, -2.0, 0.0), ball.x(), ball.y());
  s11.players[world::player_slot(true, 10)].known = true;
  s11.players[world::player_slot(true, 10)].p_m = Eigen::Vector2d(3.0, 2.5);
  SoccerPlayer p11;
  p11.hear(heard("Strider", "S9c1"), "Strider", 0.0);
  EXPECT_EQ(p11.step(input(s11, PlayMode::FreeKickLeft, 11), 0.0).skill, Skill::Position);
}

TEST(SoccerPlayer, AtTheOpponentsSetPlayTheStrikerWaitsGoalSideOfTheBall) {
  SoccerPlayer p;
  const world::WorldState s = with_ball(at(2, 1, 0), 4, 2);
  const SoccerDecision d = p.step(input(s, PlayMode::CornerKickRight, 9), 0.0);
  EXPECT_EQ(d.role, Role::Striker);
  EXPECT_EQ(d.skill, Skill::Wait);
  EXPECT_NEAR(std::hypot(d.target.x_m - 4, d.target.y_m - 2), 2.3, 1e-9);
  EXPECT_LT(d.target.x_m, 4.0);
}

TEST(SoccerPlayer, TheRightTeamsRequestsAreTheLeftTeamsTurnedRound) {
  for (const auto& [x, y, th, bx, by] : {std::tuple{-3.0, 1.0, 0.3, 0.0, 0.0}, std::tuple{5.0, -2.0, 2.0, 4.0, -1.0},
                                         std::tuple{9.0, 3.0, -1.0, 10.0, 3.1}}) {
    SoccerPlayer left, right;
    const world::WorldState l = with_ball(at(x, y, th), bx, by);
    const world::WorldState r = with_ball(at(-x, -y, th + std::numbers::pi), -bx, -by);
    const SoccerDecision a = left.step(input(l, PlayMode::PlayOn, 9), 0.0);
    const SoccerDecision b = right.step(input(r, PlayMode::PlayOn, 9, TeamSide::Right), 0.0);
    EXPECT_EQ(a.skill, b.skill);
    EXPECT_NEAR(a.message.vx_fraction, b.message.vx_fraction, 1e-9);
    EXPECT_NEAR(a.message.vy_fraction, b.message.vy_fraction, 1e-9);
    EXPECT_NEAR(a.message.turn_rate_rad_s, b.message.turn_rate_rad_s, 1e-9);
    EXPECT_NEAR(a.target.x_m, -b.target.x_m, 1e-9);
    EXPECT_NEAR(a.target.y_m, -b.target.y_m, 1e-9);
  }
}

TEST(SoccerPlayer, TheStrikerPlacesTheBallBeforeAFootAndThenAsksForTheKick) {
  const SoccerParams k;
  // A free kick (set plays are kicked). The ball kick_ahead_m ahead and kick_foot_y_m left of the
  // torso, facing the goal: the left foot kicks.
  {
    SoccerPlayer p;
    const world::WorldState s = with_ball(at(10.0 - k.kick_ahead_m, -k.kick_foot_y_m, 0.0), 10.0, 0.0);
    p.step(input(s, PlayMode::FreeKickLeft, 9), 0.0);  // behind and aligned: from the approach to placing
    const SoccerDecision d = p.step(input(s, PlayMode::FreeKickLeft, 9), 0.02);
    EXPECT_EQ(d.skill, Skill::Kick);
    ASSERT_TRUE(d.kick.has_value());
    EXPECT_EQ(*d.kick, Side::Left);
    EXPECT_EQ(d.message.verb, walk::SteeringVerb::Stop);
  }
  // Mirrored: the right foot.
  {
    SoccerPlayer p;
    const world::WorldState s = with_ball(at(10.0 - k.kick_ahead_m, k.kick_foot_y_m, 0.0), 10.0, 0.0);
    p.step(input(s, PlayMode::FreeKickLeft, 9), 0.0);
    const SoccerDecision d = p.step(input(s, PlayMode::FreeKickLeft, 9), 0.02);
    ASSERT_TRUE(d.kick.has_value());
    EXPECT_EQ(*d.kick, Side::Right);
  }
  // 0.1 m too far back and 0.02 m off: it steps forward and sideways onto the place, no kick yet.
  {
    SoccerPlayer p;
    const world::WorldState s = with_ball(at(10.0 - k.kick_ahead_m - 0.1, -k.kick_foot_y_m - 0.02, 0.0), 10.0, 0.0);
    p.step(input(s, PlayMode::FreeKickLeft, 9), 0.0);
    const SoccerDecision d = p.step(input(s, PlayMode::FreeKickLeft, 9), 0.02);
    EXPECT_EQ(d.skill, Skill::Kick);
    EXPECT_FALSE(d.kick.has_value());
    EXPECT_GT(d.message.vx_fraction, 0.0);
    EXPECT_GT(d.message.vy_fraction, 0.0);
    EXPECT_LE(d.message.vx_fraction, k.kick_max_speed);
  }
  // 0.02 m short: in line it steps on; 0.03 m beside the place it holds back (the walk's lag
  // would carry the toe to the ball before the sidestep is done).
  for (const double off : {0.0, 0.03}) {
    SoccerPlayer p;
    const world::WorldState s = with_ball(at(10.0 - k.kick_ahead_m - 0.02, -k.kick_foot_y_m - off, 0.0), 10.0, 0.0);
    p.step(input(s, PlayMode::FreeKickLeft, 9), 0.0);
    const SoccerDecision d = p.step(input(s, PlayMode::FreeKickLeft, 9), 0.02);
    EXPECT_FALSE(d.kick.has_value()) << off;
    if (off == 0.0) {
      EXPECT_GT(d.message.vx_fraction, 0.0);
    } else {
      EXPECT_LT(d.message.vx_fraction, 0.0);
      EXPECT_GT(d.message.vy_fraction, 0.0);
    }
  }
}

TEST(SoccerPlayer, ItShootsPastAGoalieOrAPressingOpponentAndDribblesWhenNobodyIsThere) {
  const SoccerParams k;
  const auto decide = [&](double bx, std::optional<Eigen::Vector2d> opponent) {
    SoccerPlayer p;
    world::WorldState s = with_ball(at(bx - k.kick_ahead_m, -k.kick_foot_y_m, 0.0), bx, 0.0);
    if (opponent) {
      s.players[world::player_slot(false, 4)].known = true;
      s.players[world::player_slot(false, 4)].p_m = *opponent;
    }
    p.step(input(s, PlayMode::PlayOn, 9), 0.0);
    return p.step(input(s, PlayMode::PlayOn, 9), 0.02).skill;
  };
  EXPECT_EQ(decide(11.0, std::nullopt), Skill::Dribble);                     // nobody there: dribble in
  EXPECT_EQ(decide(11.0, Eigen::Vector2d(14.4, 0.5)), Skill::Kick);           // a goalie: shoot
  EXPECT_EQ(decide(11.0, Eigen::Vector2d(11.5, 1.2)), Skill::Kick);           // pressed: shoot
  EXPECT_EQ(decide(0.0, Eigen::Vector2d(0.5, 1.0)), Skill::Dribble);          // out of range
  EXPECT_NE(decide(11.0, Eigen::Vector2d(12.5, 0.0)), Skill::Kick);           // the way blocked: around
}

// The walk as a unicycle with a sideways part (0.6 m/s at VX 1, 0.25 m/s at VY 1); the ball pushed
// to 1.2 times the robot's forward speed when it lies before the feet (0 to 0.16 m ahead of the
// torso, within 0.09 m of its middle), else rolling out with the server's friction (1.6 /s). A kick
// asked for with the ball before that foot (0.1-0.2 m ahead, within 0.04 m of the foot's middle)
// sends it off along the heading at 4 m/s (2.5 m) after the robot has stood 1.5 s.
struct Outcome {
  bool scored = false;
  double time_s = 0.0;
  double ball_back_m = 0.0;  // how far the ball went towards the own goal
};

Outcome play_alone(double x, double y, double th, double bx, double by, double limit_s) {
  SoccerPlayer p;
  world::WorldState s = with_ball(at(x, y, th), bx, by);
  Eigen::Vector2d ball(bx, by), v = Eigen::Vector2d::Zero();
  Outcome o;
  int standing = 0;  // cycles of the kick still to come
  for (int c = 0; c < static_cast<int>(limit_s / 0.02); ++c) {
    s.ball_p_m = ball;
    if (standing > 0) {
      if (--standing == 0) v = 4.0 * Eigen::Vector2d(std::cos(s.pose.theta_rad), std::sin(s.pose.theta_rad));
      continue;
    }
    const SoccerDecision d = p.step(input(s, PlayMode::PlayOn, 9), c * 0.02);
    if (d.kick) {
      const Eigen::Vector2d r = ball - Eigen::Vector2d(s.pose.x_m, s.pose.y_m);
      const double ahead = std::cos(s.pose.theta_rad) * r.x() + std::sin(s.pose.theta_rad) * r.y();
      const double side = -std::sin(s.pose.theta_rad) * r.x() + std::cos(s.pose.theta_rad) * r.y();
      const double foot_y = *d.kick == Side::Left ? 0.055 : -0.055;
      if (ahead > 0.1 && ahead < 0.2 && std::abs(side - foot_y) < 0.04) standing = 75;
    }
    const double vx = advance(s, d.message, 0.6, 0.25);
    const Eigen::Vector2d r = ball - Eigen::Vector2d(s.pose.x_m, s.pose.y_m);
    const double ahead = std::cos(s.pose.theta_rad) * r.x() + std::sin(s.pose.theta_rad) * r.y();
    const double side = -std::sin(s.pose.theta_rad) * r.x() + std::cos(s.pose.theta_rad) * r.y();
    if (ahead > 0.0 && ahead < 0.16 && std::abs(side) < 0.09 && vx > 0.0)
      v = 1.2 * vx * Eigen::Vector2d(std::cos(s.pose.theta_rad), std::sin(s.pose.theta_rad));
    ball += 0.02 * v;
    v *= std::exp(-1.6 * 0.02);
    o.ball_back_m = std::max(o.ball_back_m, bx - ball.x());
    if (ball.x() > world::kFieldLength_m / 2 && std::abs(ball.y()) < world::kGoalWidth_m / 2) {
      o.scored = true;
      o.time_s = c * 0.02;
      return o;
    }
  }
  return o;
}

TEST(SoccerPlayer, TheStrikerScoresInAKinematicWalkFromBehindBesideAndInFrontOfTheBall) {
  struct Start { double x, y, th, bx, by; };
  for (const Start& st : {Start{-0.45, 0.0, 0.0, 0.0, 0.0}, Start{5.0, 3.0, -1.5, 6.0, 1.0},
                          Start{9.0, 0.2, std::numbers::pi, 7.0, 0.0}, Start{8.0, -4.0, 1.0, 8.0, -3.0},
                          Start{12.0, 5.0, 0.0, 13.0, 4.0}}) {
    const Outcome o = play_alone(st.x, st.y, st.th, st.bx, st.by, 120.0);
    EXPECT_TRUE(o.scored) << "from " << st.x << ", " << st.y << " with the ball at " << st.bx << ", " << st.by;
    EXPECT_LT(o.ball_back_m, 0.3) << "from " << st.x << ", " << st.y;
  }
}

}  // namespace
}  // namespace strider::behaviour
