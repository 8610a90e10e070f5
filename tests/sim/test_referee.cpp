// The Referee against the server's admission rules (rcssserver3d's GameStateAspect and
// naosoccersim.rb), case by case.
#include <gtest/gtest.h>

#include <cmath>

#include "strider/sim/referee.hpp"
#include "strider/sim/world.hpp"
#include "strider/robot/robot_model.hpp"
#include "strider_test_paths.hpp"

using strider::protocol::TeamSide;
using strider::sim::Admission;
using strider::sim::Referee;

TEST(Referee, SidesGoToTheFirstTwoTeamNamesForGood) {
  Referee r;
  EXPECT_EQ(r.admit("A", 0, 0).side, TeamSide::Left);
  EXPECT_EQ(r.admit("B", 0, 0).side, TeamSide::Right);
  EXPECT_EQ(r.admit("A", 0, 0).side, TeamSide::Left);
  const Admission third = r.admit("C", 0, 0);
  EXPECT_FALSE(third.admitted);
  EXPECT_FALSE(third.side);
  EXPECT_NE(third.refusal.find("invalid team name"), std::string::npos);
}

TEST(Referee, NumbersAndStartSlots) {
  Referee r;
  const Admission a = r.admit("A", 0, 0);  // the lowest free number
  EXPECT_EQ(a.unum, 1);
  EXPECT_DOUBLE_EQ(a.world_p_torso_m.x(), -14.2);
  EXPECT_DOUBLE_EQ(a.world_p_torso_m.y(), 9.2);
  EXPECT_DOUBLE_EQ(a.world_p_torso_m.z(), 0.4);
  EXPECT_DOUBLE_EQ(a.init_angle_deg, -90.0);
  const Admission b = r.admit("A", 5, 0);
  EXPECT_EQ(b.unum, 5);
  EXPECT_NEAR(b.world_p_torso_m.y(), 9.2 - 1.2, 1e-12);  // the next slot, 3 agent radii lower
  EXPECT_FALSE(r.admit("A", 5, 0).admitted);          // taken
  EXPECT_EQ(r.admit("A", 0, 0).unum, 2);
  const Admission right = r.admit("B", 0, 0);
  EXPECT_DOUBLE_EQ(right.world_p_torso_m.x(), 14.2);
  EXPECT_DOUBLE_EQ(right.init_angle_deg, 90.0);
  r.release(TeamSide::Left, 5, 0);
  EXPECT_EQ(r.admit("A", 5, 0).unum, 5);  // free again
}

// Eleven type-0 robots: 7 admitted, the 8th refused; its number stays taken and it goes to
// (0, 0, 10), as the server leaves it.
TEST(Referee, SevenRobotsOfATypeAtMost) {
  Referee r;
  for (int u = 1; u <= 7; ++u) ASSERT_TRUE(r.admit("A", u, 0).admitted) << u;
  const Admission eighth = r.admit("A", 8, 0);
  EXPECT_FALSE(eighth.admitted);
  EXPECT_EQ(eighth.unum, 0);
  EXPECT_NE(eighth.refusal.find("cannot insert robot of type 0"), std::string::npos) << eighth.refusal;
  EXPECT_EQ(eighth.world_p_torso_m, Eigen::Vector3d(0.0, 0.0, 10.0));
  EXPECT_FALSE(r.admit("A", 8, 2).admitted);  // 8 is taken now, whatever the type
  EXPECT_TRUE(r.admit("A", 9, 2).admitted);
  EXPECT_EQ(r.robots_of_type(TeamSide::Left, 0), 7);
}

// 7 + 2 of two types is the most (9); a team of 11 needs 3 types: the shipped composition
// (7 x 0, 2 x 2, 2 x 4) is admitted whole, in any order of joining.
TEST(Referee, TwoTypesAtMostNineAndThreeTypesInAFullTeam) {
  {
    Referee r;
    for (int u = 1; u <= 5; ++u) ASSERT_TRUE(r.admit("A", u, 0).admitted);
    for (int u = 6; u <= 9; ++u) ASSERT_TRUE(r.admit("A", u, 1).admitted);
    EXPECT_FALSE(r.admit("A", 10, 1).admitted);  // 5 + 5 > 9
    EXPECT_FALSE(r.admit("A", 11, 0).admitted);  // 6 + 4 > 9
  }
  {
    Referee r;  // 9 robots of two types: the last two must bring new types
    for (int u = 1; u <= 7; ++u) ASSERT_TRUE(r.admit("A", u, 0).admitted);
    ASSERT_TRUE(r.admit("A", 8, 2).admitted);
    ASSERT_TRUE(r.admit("A", 9, 2).admitted);
    EXPECT_FALSE(r.admit("A", 10, 2).admitted);  // 7 + 3 > 9
    Referee s;
    for (int u = 1; u <= 4; ++u) ASSERT_TRUE(s.admit("A", u, 0).admitted);
    for (int u = 5; u <= 9; ++u) ASSERT_TRUE(s.admit("A", u, 1).admitted);
    EXPECT_TRUE(s.admit("A", 10, 3).admitted);  // a third type
    EXPECT_FALSE(s.admit("A", 11, 0).admitted);  // 5 + 5 > 9
  }
  {
    // The three-types rule alone (with the other two lifted): 9 of one type, 2 places left for
    // the 2 missing types, so only a new type may join.
    Referee r(strider::sim::TeamRules{.max_robots_of_a_type = 11, .min_robot_types = 3, .max_sum_of_two_types = 11});
    for (int u = 1; u <= 9; ++u) ASSERT_TRUE(r.admit("A", u, 0).admitted);
    const Admission same = r.admit("A", 10, 0);
    EXPECT_FALSE(same.admitted);
    EXPECT_NE(same.refusal.find("at least 3 types"), std::string::npos) << same.refusal;
    EXPECT_TRUE(r.admit("A", 11, 1).admitted);
  }
  const int shipped[11] = {0, 2, 2, 4, 4, 0, 0, 0, 0, 0, 0};
  for (const int order : {0, 1}) {
    Referee r;
    for (int k = 0; k < 11; ++k) {
      const int i = order == 0 ? k : 10 - k;
      EXPECT_TRUE(r.admit("A", i + 1, shipped[i]).admitted) << "unum " << i + 1;
    }
  }
}

// The World applies the referee: a refused robot has no side, no number, and is up in the air.
TEST(Referee, TheWorldDropsARefusedRobotFromAboveTheCentre) {
  const auto model = strider::robot::load_robot_model(strider::testing::source_dir() / "config/robots/nao.yaml", 0);
  strider::sim::World world;
  for (int u = 1; u <= 7; ++u) {
    const auto r = world.add_robot(model);
    ASSERT_EQ(world.init_robot(r, "A", u).unum, u);
  }
  const auto r = world.add_robot(model);
  const Admission refused = world.init_robot(r, "A", 8);
  EXPECT_FALSE(refused.admitted);
  EXPECT_FALSE(world.team_side(r));
  EXPECT_EQ(world.unum(r), 0);
  world.step();
  EXPECT_GT(world.truth(r).body[0].world_p_m.z(), 9.0);
  EXPECT_NEAR(world.truth(r).body[0].world_p_m.x(), 0.0, 1e-6);
}

TEST(Referee, BeamsOnlyWhenAllowedClampedAndMirrored) {
  using strider::protocol::PlayMode;
  EXPECT_TRUE(Referee::beam_allowed(PlayMode::BeforeKickOff));
  EXPECT_TRUE(Referee::beam_allowed(PlayMode::GoalLeft));
  EXPECT_FALSE(Referee::beam_allowed(PlayMode::PlayOn));
  const auto left = Referee::beam_target(TeamSide::Left, -20.0, 3.0, 30.0);
  ASSERT_TRUE(left);
  EXPECT_EQ(left->world_p_torso_m, Eigen::Vector3d(-15.0, 3.0, 0.4));
  EXPECT_DOUBLE_EQ(left->move_angle_deg, -60.0);
  const auto right = Referee::beam_target(TeamSide::Right, -5.0, 12.0, 0.0);
  ASSERT_TRUE(right);
  EXPECT_EQ(right->world_p_torso_m, Eigen::Vector3d(5.0, -10.0, 0.4));
  EXPECT_DOUBLE_EQ(right->move_angle_deg, 90.0);
  EXPECT_FALSE(Referee::beam_target(TeamSide::Left, std::nan(""), 0.0, 0.0));
}

// The rule's timing, cycle by cycle on the server's float clock: frozen once for 1 s, no
// re-freeze for 2 s more, a pause thaws and forgets, robots without a team take no part.
TEST(Referee, SelfCollisionFreezesOnceThenTwoSecondsOfImmunity) {
  using strider::protocol::PlayMode;
  Referee r;
  r.update_pause(PlayMode::PlayOn);
  strider::JointArray<bool> hit{}, none{}, disabled{};
  const std::size_t k = strider::index(strider::JointId::RShoulderPitch);
  hit[k] = true;
  float t = 0.0f;
  int frozen_cycles = 0, freezes = 0;
  bool was = false;
  for (int cycle = 0; cycle < 300; ++cycle, t += 0.02f) {
    r.self_collision_cycle(TeamSide::Left, 1, hit, t, disabled);  // colliding all the time
    frozen_cycles += disabled[k];
    freezes += disabled[k] && !was;
    was = disabled[k];
    EXPECT_FALSE(disabled[strider::index(strider::JointId::LKnee)]);
  }
  // 6 s of a lasting overlap: frozen at 0 s and again after 3 s (the 3 s have to have passed:
  // the float clock decides the cycle), each time for 1 s.
  EXPECT_EQ(freezes, 2);
  EXPECT_NEAR(frozen_cycles, 100, 2);
  r.update_pause(PlayMode::GoalLeft);
  r.self_collision_cycle(TeamSide::Left, 1, hit, t, disabled);
  EXPECT_FALSE(disabled[k]);
  EXPECT_FALSE(r.last_frozen_s(TeamSide::Left, 1, strider::JointId::RShoulderPitch));
  r.update_pause(PlayMode::OffsideLeft);  // keeps the pause
  r.self_collision_cycle(TeamSide::Left, 1, hit, t, disabled);
  EXPECT_FALSE(disabled[k]);
  r.update_pause(PlayMode::KickOffLeft);
  r.self_collision_cycle(TeamSide::Left, 1, none, t, disabled);
  EXPECT_FALSE(disabled[k]);
  r.self_collision_cycle(TeamSide::Left, 1, hit, t, disabled);
  EXPECT_TRUE(disabled[k]);
  strider::JointArray<bool> other{};
  r.self_collision_cycle(std::nullopt, 0, hit, t, other);  // no team: not checked
  EXPECT_FALSE(other[k]);
}
