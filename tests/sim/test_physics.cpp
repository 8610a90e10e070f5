// The simulator's physics and rules against independent references: free fall (closed form of
// the server's discrete integration with its drag), standing (weight, gravity, rest), the hinge
// motor rules, the action latency, placement conventions, auto-disable, the self-collision rule,
// determinism and independent worlds on threads.
#include <gtest/gtest.h>

#include <cmath>
#include <thread>
#include <vector>

#include "replay_runner.hpp"
#include "strider/sim/vision.hpp"

namespace strider::sim::testing {
namespace {

using robot::BodyId;

WorldOptions quiet() {
  WorldOptions o;
  o.beam_noise = false;
  o.vision_noise = false;
  return o;
}

protocol::EffectorCommand all_zero(int robot_type = 0) {
  protocol::EffectorCommand c;
  for (std::size_t j = 0; j < joint_count_for_type(robot_type); ++j) c.set_speed(joint_at(j), 0.0);
  return c;
}

// A posture servo on every joint (speed = k (target - angle)), the agent's reading (two decimals).
protocol::EffectorCommand servo(const protocol::Perception& p, const JointArray<double>& target_rad, double k) {
  protocol::EffectorCommand c;
  for (std::size_t j = 0; j < kJointCountNoToes; ++j) {
    const double angle = deg_to_rad(std::round(rad_to_deg(p.joint_angle_rad[j]) * 100.0) / 100.0);
    c.set_speed(joint_at(j), k * (target_rad[j] - angle));
  }
  return c;
}

double heading_of(const BodyState& torso) {
  const Eigen::Vector3d forward = torso.world_R_body.col(0);
  return std::atan2(forward.y(), forward.x());
}

double angle_diff_deg(double a, double b) {
  double d = rad_to_deg(a - b);
  while (d > 180.0) d -= 360.0;
  while (d < -180.0) d += 360.0;
  return std::abs(d);
}

// A world with one robot of the type standing at rest at (x, 0) facing +x, PlayOn.
World standing_world(int type = 0, WorldOptions options = quiet()) {
  World w(options);
  const RobotIndex r = w.add_robot(nao(type));
  w.init_robot(r, protocol::TeamSide::Left, "Test", 1);
  w.reset_zero_pose(r, Eigen::Vector3d(-5.0, 0.0, 0.40), 0.0);
  w.set_play_mode(protocol::PlayMode::PlayOn);
  for (int i = 0; i < 40; ++i) {
    w.set_command(r, all_zero(type));
    w.step();
  }
  return w;
}

TEST(Physics, FreeFallFollowsGravityAndDragUntilContact) {
  World w(quiet());
  const RobotIndex r = w.add_robot(nao(0));
  const double sole_depth = 0.385;
  const double z0 = 0.5 + sole_depth;  // soles 0.5 m above the ground
  w.reset_zero_pose(r, Eigen::Vector3d(3.0, 3.0, z0), 0.0);  // clear of the ball
  // Closed form of ODE's semi-implicit Euler with the server's gravity (float -9.81) and drag
  // (-0.01 v on each of the 23 bodies, explicit): v' = a v - h g, z' = z + h v'.
  const double g = -static_cast<double>(static_cast<float>(-9.81));
  const auto& model = w.model(r);
  double drag = 0.0;
  for (const auto& b : model.bodies) drag += b.linear_drag;
  const double h = kCycle_s;
  const double a = 1.0 - h * drag / model.total_mass_kg;
  double z = z0;
  int steps = 0;
  for (int n = 1; n < 100; ++n) {
    w.step();
    const auto& t = w.truth(r);
    if (t.contact_count > 0) break;
    const double v = -h * g * (1.0 - std::pow(a, n)) / (1.0 - a);
    z += h * v;
    EXPECT_NEAR(t.body[index(BodyId::Torso)].world_p_m.z(), z, 1e-3) << "step " << n;
    ++steps;
  }
  EXPECT_GT(steps, 15);  // 0.5 m take about 0.32 s
}

TEST(Physics, StandingStillWeighsTheRobotAndReadsGravity) {
  for (int type : {0, 4}) {
    World w = standing_world(type);
    const auto& p = w.perception(0);
    double fz = 0.0;
    for (const auto& f : p.foot)
      if (f.contact) fz += f.force_n.z();
    const double weight = w.model(0).total_mass_kg * kGravity_m_s2;
    EXPECT_NEAR(fz, weight, 0.01 * weight) << "type " << type;
    EXPECT_NEAR(p.accel_m_s2.x(), 0.0, 0.01);
    EXPECT_NEAR(p.accel_m_s2.y(), 0.0, 0.01);
    EXPECT_NEAR(p.accel_m_s2.z(), 9.81, 0.01);
    EXPECT_NEAR(p.gyro_rad_s.norm(), 0.0, deg_to_rad(0.005));
    EXPECT_TRUE(w.frozen(0)) << "a robot at rest is auto-disabled, as on the server";
  }
}

TEST(Physics, JointMovesAtTheCommandedSpeedUntilItsLimit) {
  World w = standing_world();
  const RobotIndex r = 0;
  const JointId j = JointId::HeadYaw;
  const double upper = w.model(r).hinge(j).upper_rad;
  const double speed = 1.0;
  std::vector<double> angle;
  for (int c = 0; c < 150; ++c) {
    auto cmd = all_zero();
    cmd.set_speed(j, speed);
    w.set_command(r, cmd);
    w.step();
    angle.push_back(w.perception(r).joint_angle(j));
  }
  // One cycle of latency: the first command moves the joint in the second step.
  EXPECT_NEAR(angle[0], 0.0, 1e-4);
  for (int c = 4; c < 60; ++c) EXPECT_NEAR(angle[c] - angle[c - 1], speed * kCycle_s, 2e-3) << c;
  // It stops at the stop (the server's joints overshoot by a few degrees at most).
  EXPECT_NEAR(angle.back(), upper, deg_to_rad(4.0));
  EXPECT_GE(angle.back(), upper - deg_to_rad(0.5));
}

TEST(Physics, SpeedAboveTheMaximumIsClamped) {
  World w = standing_world();
  const JointId j = JointId::LShoulderPitch;
  const double max_speed = w.model(0).hinge(j).max_speed_rad_s;
  std::vector<double> angle;
  for (int c = 0; c < 8; ++c) {
    auto cmd = all_zero();
    cmd.set_speed(j, 12.0);
    w.set_command(0, cmd);
    w.step();
    angle.push_back(w.perception(0).joint_angle(j));
  }
  for (int c = 4; c < 8; ++c) EXPECT_NEAR(angle[c] - angle[c - 1], max_speed * kCycle_s, 3e-3);
}

TEST(Physics, TypeTwoAnklesHaveTheirOwnMaximum) {
  // In the air (no ground reaction), ankle pitch and roll of robot type 2 commanded at 10 rad/s
  // move at their own maxima (8.80667 and 3.47234 rad/s), the knee at everybody's 6.1395.
  World w(quiet());
  const RobotIndex r = w.add_robot(nao(2));
  w.reset_zero_pose(r, Eigen::Vector3d(0.0, 0.0, 5.0), 0.0);
  const std::array<JointId, 3> joints{JointId::LAnklePitch, JointId::LAnkleRoll, JointId::RKnee};
  const std::array<double, 3> sign{1.0, -1.0, -1.0};  // into the range
  std::vector<JointArray<double>> angle;
  for (int c = 0; c < 6; ++c) {
    auto cmd = all_zero(2);
    for (std::size_t k = 0; k < joints.size(); ++k) cmd.set_speed(joints[k], 10.0 * sign[k]);
    w.set_command(r, cmd);
    w.step();
    angle.push_back(w.perception(r).joint_angle_rad);
  }
  for (std::size_t k = 0; k < joints.size(); ++k) {
    const double max_speed = w.model(r).hinge(joints[k]).max_speed_rad_s;
    const double moved = std::abs(angle[5][index(joints[k])] - angle[4][index(joints[k])]);
    EXPECT_NEAR(moved, max_speed * kCycle_s, 0.1 * max_speed * kCycle_s) << kJointNames[index(joints[k])].perceptor;
  }
  EXPECT_NEAR(w.model(r).hinge(JointId::LAnkleRoll).max_speed_rad_s, 3.47234, 1e-5);
}

TEST(Physics, CommandAtTheLimitIsDropped) {
  // Drive head yaw into its upper stop at 1 rad/s: it rattles on the bouncy stop (a little
  // inside, a little past). A reversing command realized while the joint is at or past the stop
  // is dropped (the +1 rad/s stays on the motor); realized from inside the range it is taken.
  for (bool at_stop : {true, false}) {
    World w = standing_world();
    const JointId j = JointId::HeadYaw;
    const double upper = w.model(0).hinge(j).upper_rad;
    auto cmd = all_zero();
    cmd.set_speed(j, 1.0);
    int c = 0;
    for (;; ++c) {
      ASSERT_LT(c, 400);
      w.set_command(0, cmd);
      w.step();
      const double a = w.perception(0).joint_angle(j);
      if (c > 120 && (at_stop ? a >= upper : a < upper - deg_to_rad(0.3))) break;
    }
    protocol::EffectorCommand reverse;
    reverse.set_speed(j, -1.0);
    w.set_pending_command(0, reverse);  // realized now, on this state
    for (int k = 0; k < 20; ++k) {
      w.set_command(0, protocol::EffectorCommand{});  // no further hinge commands
      w.step();
    }
    const double a = w.perception(0).joint_angle(j);
    if (at_stop)
      EXPECT_GT(a, upper - deg_to_rad(2.0)) << "dropped: the joint stays at its stop";
    else
      EXPECT_LT(a, upper - deg_to_rad(15.0)) << "taken: the joint runs back at 1 rad/s";
  }
}

TEST(Physics, ActionShowsInThePerceptionTwoCyclesLater) {
  World w = standing_world();
  const JointId j = JointId::HeadPitch;
  auto cmd = all_zero();
  cmd.set_speed(j, 1.0);
  w.set_command(0, cmd);  // answers the perception stamped t
  const double t = w.game_time_s();
  w.step();               // t + 0.02: not yet
  EXPECT_NEAR(w.game_time_s(), t + 0.02, 1e-9);
  EXPECT_NEAR(w.perception(0).joint_angle(j), 0.0, 1e-5);
  w.set_command(0, cmd);
  w.step();               // t + 0.04: moved
  EXPECT_GT(w.perception(0).joint_angle(j), 0.5 * kCycle_s);
}

TEST(Placement, ZeroPoseHeadingZeroFacesPlusX) {
  World w(quiet());
  const RobotIndex r = w.add_robot(nao(0));
  for (double yaw : {0.0, 0.7, -2.0}) {
    w.reset_zero_pose(r, Eigen::Vector3d(1.0, -2.0, 0.6), yaw);
    const auto& t = w.truth(r);
    EXPECT_LT((t.body[0].world_p_m - Eigen::Vector3d(1.0, -2.0, 0.6)).norm(), 1e-9);
    EXPECT_LT(angle_diff_deg(heading_of(t.body[0]), yaw), 1e-6);
    for (std::size_t j = 0; j < kJointCountNoToes; ++j) EXPECT_NEAR(t.joint_angle_rad[j], 0.0, 1e-9);
  }
}

TEST(Placement, TrainerMoveAngleZeroFacesPlusYAndMinusNinetyPlusX) {
  World w = standing_world();
  w.step();
  w.move_agent(0, Eigen::Vector3d(3.0, 4.0, 0.5), 0.0);
  auto t = w.truth(0);
  EXPECT_LT((t.body[0].world_p_m - Eigen::Vector3d(3.0, 4.0, 0.5)).norm(), 1e-3);
  EXPECT_LT(angle_diff_deg(heading_of(t.body[0]), deg_to_rad(90.0)), 0.1);  // faces +y
  EXPECT_GT(t.body[0].world_R_simspark(2, 2), std::cos(deg_to_rad(0.1)));  // upright
  for (const auto& b : t.body) EXPECT_LT(b.world_v_m_s.norm(), 1e-12);
  w.move_agent(0, Eigen::Vector3d(-5.0, 0.0, 0.4), -90.0);
  t = w.truth(0);
  EXPECT_LT((t.body[0].world_p_m - Eigen::Vector3d(-5.0, 0.0, 0.4)).norm(), 1e-3);
  EXPECT_LT(angle_diff_deg(heading_of(t.body[0]), 0.0), 0.1);  // faces +x
}

TEST(Placement, TrainerPosKeepsOrientationAndJoints) {
  World w = standing_world();
  const auto before = w.truth(0);
  w.move_agent_pos(0, Eigen::Vector3d(2.0, 2.0, 1.0));
  const auto after = w.truth(0);
  EXPECT_LT((after.body[0].world_p_m - Eigen::Vector3d(2.0, 2.0, 1.0)).norm(), 1e-3);
  EXPECT_LT(rotation_angle_deg(after.body[0].world_R_simspark, before.body[0].world_R_simspark), 0.1);
  for (std::size_t j = 0; j < kJointCountNoToes; ++j)
    EXPECT_NEAR(after.joint_angle_rad[j], before.joint_angle_rad[j], 1e-9);
  // A frozen robot moved by the trainer hovers until a joint gets a non-zero speed.
  ASSERT_TRUE(w.frozen(0));
  for (int i = 0; i < 5; ++i) w.step();
  EXPECT_NEAR(w.truth(0).body[0].world_p_m.z(), 1.0, 1e-9);
  auto cmd = all_zero();
  cmd.set_speed(JointId::HeadYaw, 0.001);
  w.set_command(0, cmd);
  for (int i = 0; i < 5; ++i) w.step();
  EXPECT_LT(w.truth(0).body[0].world_p_m.z(), 0.99);
}

TEST(Placement, InitPutsTheTeamsRobotsOnTheirStartSlots) {
  World w(quiet());
  const RobotIndex a = w.add_robot(nao(0));
  const RobotIndex b = w.add_robot(nao(0));
  const RobotIndex c = w.add_robot(nao(0));
  EXPECT_LT((w.truth(a).body[0].world_p_m - Eigen::Vector3d(0.0, -1.0, 1.5)).norm(), 1e-9);
  EXPECT_EQ(w.init_robot(a, protocol::TeamSide::Left, "A", 0), 1);
  EXPECT_EQ(w.init_robot(b, protocol::TeamSide::Left, "A", 0), 2);
  EXPECT_EQ(w.init_robot(c, protocol::TeamSide::Right, "B", 7), 7);
  EXPECT_LT((w.truth(a).body[0].world_p_m - Eigen::Vector3d(-14.2, 9.2, 0.4)).norm(), 1e-6);
  EXPECT_LT((w.truth(b).body[0].world_p_m - Eigen::Vector3d(-14.2, 8.0, 0.4)).norm(), 1e-6);
  EXPECT_LT(angle_diff_deg(heading_of(w.truth(a).body[0]), 0.0), 0.1);
  EXPECT_LT(angle_diff_deg(heading_of(w.truth(c).body[0]), std::numbers::pi), 0.1);
  w.step();
  EXPECT_EQ(w.perception(a).game.unum, 1);
  EXPECT_EQ(w.perception(a).game.team_side, protocol::TeamSide::Left);
  w.step();
  EXPECT_FALSE(w.perception(a).game.unum.has_value()) << "(unum N) (team ...) comes once";
}

TEST(Placement, BeamInBeforeKickOffWithAndWithoutNoise) {
  for (bool noise : {false, true}) {
    WorldOptions o = quiet();
    o.beam_noise = noise;
    World w(o);
    const RobotIndex r = w.add_robot(nao(0));
    w.init_robot(r, protocol::TeamSide::Left, "A", 1);
    protocol::EffectorCommand cmd;
    cmd.beam = protocol::BeamRequest{-3.0, 2.0, deg_to_rad(45.0)};
    w.set_command(r, cmd);
    w.step();
    w.set_command(r, protocol::EffectorCommand{});
    w.step();  // realized before this step
    const auto& t = w.truth(r).body[0];
    const Eigen::Vector2d xy(t.world_p_m.x(), t.world_p_m.y());
    const double tol_m = noise ? std::sqrt(2.0) * 0.05 + 1e-3 : 1e-3;
    EXPECT_LT((xy - Eigen::Vector2d(-3.0, 2.0)).norm(), tol_m);
    EXPECT_NEAR(t.world_p_m.z(), 0.4 - 9.81 * kCycle_s * kCycle_s, 1e-4);  // one Euler step of the drop
    EXPECT_LT(angle_diff_deg(heading_of(t), deg_to_rad(45.0)), noise ? 10.1 : 0.1);
    if (noise) {
      EXPECT_GT((xy - Eigen::Vector2d(-3.0, 2.0)).norm(), 1e-6);
    }
  }
  // Outside BeforeKickOff a beam does nothing; x is clamped to the own half.
  World w(quiet());
  const RobotIndex r = w.add_robot(nao(0));
  w.init_robot(r, protocol::TeamSide::Left, "A", 1);
  protocol::EffectorCommand cmd;
  cmd.beam = protocol::BeamRequest{5.0, 0.0, 0.0};
  w.set_command(r, cmd);
  w.step();
  w.step();
  EXPECT_NEAR(w.truth(r).body[0].world_p_m.x(), 0.0, 1e-3);
  w.set_play_mode(protocol::PlayMode::PlayOn);
  cmd.beam = protocol::BeamRequest{-7.0, 0.0, 0.0};
  w.set_command(r, cmd);
  w.step();
  w.step();
  EXPECT_NEAR(w.truth(r).body[0].world_p_m.x(), 0.0, 1e-2);
}

TEST(Rules, SelfCollisionFreezesTheLegsOnlyWhileTheGameRuns) {
  for (auto mode : {protocol::PlayMode::BeforeKickOff, protocol::PlayMode::PlayOn}) {
    World w = standing_world();
    w.set_play_mode(mode);
    // Hip rolls towards each other until the thighs overlap.
    JointArray<double> target{};
    target[index(JointId::LHipRoll)] = deg_to_rad(-25.0);
    target[index(JointId::RHipRoll)] = deg_to_rad(25.0);
    for (int c = 0; c < 40; ++c) {
      w.set_command(0, servo(w.perception(0), target, 10.0));
      w.step();
    }
    const double frozen_s = w.joint_freeze_s(0, JointId::LHipRoll);
    if (mode == protocol::PlayMode::PlayOn) {
      EXPECT_GT(frozen_s, 0.0);
      EXPECT_LE(frozen_s, 1.0);
      EXPECT_EQ(w.joint_freeze_s(0, JointId::LShoulderPitch), 0.0);
    } else {
      EXPECT_EQ(frozen_s, 0.0);
    }
  }
}

std::vector<double> trajectory(std::uint64_t seed, int cycles) {
  WorldOptions o;
  o.seed = seed;
  World w(o);
  const RobotIndex r = w.add_robot(nao(0));
  w.init_robot(r, protocol::TeamSide::Left, "A", 1);
  w.reset_zero_pose(r, Eigen::Vector3d(-5.0, 0.0, 0.40), 0.0);
  w.set_play_mode(protocol::PlayMode::PlayOn);
  std::vector<double> out;
  for (int c = 0; c < cycles; ++c) {
    JointArray<double> target{};
    const double s = std::sin(2.0 * std::numbers::pi * c * kCycle_s);
    target[index(JointId::LHipRoll)] = target[index(JointId::RHipRoll)] = deg_to_rad(6.0 * s);
    target[index(JointId::LShoulderPitch)] = deg_to_rad(40.0 * s);
    w.set_command(r, servo(w.perception(r), target, 10.0));
    w.step();
    for (const auto& b : w.truth(r).body) out.insert(out.end(), b.world_p_m.data(), b.world_p_m.data() + 3);
    const auto& v = w.perception(r).vision;
    if (v.present && v.landmark_seen[0]) out.push_back(v.landmark[0].horizontal_rad);
    if (v.present && v.line_count > 0) out.push_back(v.lines[0].begin.distance_m);
  }
  return out;
}

TEST(Determinism, SameSeedAndCommandsGiveTheSameTrajectoryBitForBit) {
  const auto a = trajectory(7, 150);
  const auto b = trajectory(7, 150);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) ASSERT_EQ(a[i], b[i]) << i;
  const auto c = trajectory(8, 150);
  EXPECT_NE(a, c) << "another seed draws other vision noise";
}

TEST(Determinism, IndependentWorldsOnThreads) {
  const auto reference = trajectory(3, 100);
  std::vector<std::vector<double>> results(2);
  std::vector<std::thread> threads;
  for (std::size_t i = 0; i < results.size(); ++i) threads.emplace_back([&results, i] { results[i] = trajectory(3, 100); });
  for (auto& t : threads) t.join();
  for (const auto& r : results) EXPECT_EQ(r, reference);
}

}  // namespace
}  // namespace strider::sim::testing

namespace strider::sim::testing {
namespace {

TEST(Ball, DropsBouncesAndComesToRestOnTheGround) {
  World w(quiet());
  w.set_ball(Eigen::Vector3d(1.0, 1.0, 0.5));
  double min_z = 1.0;
  bool rose_again = false;
  double last_z = 0.5;
  for (int c = 0; c < 150; ++c) {
    w.step();
    const double z = w.ball().z();
    min_z = std::min(min_z, z);
    if (min_z < 0.06 && z > last_z + 1e-4) rose_again = true;  // a bounce
    last_z = z;
  }
  EXPECT_TRUE(rose_again);
  EXPECT_NEAR(w.ball().z(), kBallRadius_m, 2e-3);
  EXPECT_LT(w.ball_velocity().norm(), 0.05);
}

TEST(Ball, RollsAndSlowsDown) {
  World w(quiet());
  w.set_ball(Eigen::Vector3d(0.0, 0.0, kBallRadius_m));
  w.set_ball_velocity(Eigen::Vector3d(2.0, 0.0, 0.0));
  for (int c = 0; c < 100; ++c) w.step();
  const double x2 = w.ball().x();
  const double v2 = w.ball_velocity().x();
  EXPECT_GT(x2, 0.5);
  EXPECT_GT(v2, 0.0);
  EXPECT_LT(v2, 2.0);
  EXPECT_NEAR(w.ball().y(), 0.0, 1e-6);
}

TEST(Robots, RemoveShiftsTheLaterRobotsDownAndFreesTheNumber) {
  World w(quiet());
  for (int i = 0; i < 3; ++i) {
    const RobotIndex r = w.add_robot(nao(0));
    w.init_robot(r, protocol::TeamSide::Left, "A", 0);
  }
  const Eigen::Vector3d third = w.truth(2).body[0].world_p_m;
  w.remove_robot(1);
  ASSERT_EQ(w.robot_count(), 2u);
  EXPECT_EQ(w.unum(1), 3);
  EXPECT_LT((w.truth(1).body[0].world_p_m - third).norm(), 1e-12);
  for (int c = 0; c < 10; ++c) w.step();
  const RobotIndex r = w.add_robot(nao(0));
  EXPECT_EQ(w.init_robot(r, protocol::TeamSide::Left, "A", 0), 2);
}

}  // namespace
}  // namespace strider::sim::testing

namespace strider::sim::testing {
namespace {

TEST(Hear, ASayIsHeardBySpeakerAsSelfAndByOthersWithADirection) {
  World w(quiet());
  const RobotIndex a = w.add_robot(nao(0));
  const RobotIndex b = w.add_robot(nao(0));
  w.init_robot(a, protocol::TeamSide::Left, "A", 1);
  w.init_robot(b, protocol::TeamSide::Left, "A", 2);
  w.reset_zero_pose(a, Eigen::Vector3d(-5.0, 0.0, 0.4), 0.0);
  w.reset_zero_pose(b, Eigen::Vector3d(-3.0, 0.0, 0.4), 0.0);  // 2 m ahead of a: a is behind b
  protocol::EffectorCommand say;
  say.say = protocol::SayText::make("HELLO");
  w.set_command(a, say);
  w.step();
  EXPECT_EQ(w.perception(a).heard_count, 0u);  // realized with the next step, like every action
  w.step();
  ASSERT_EQ(w.perception(a).heard_count, 1u);
  EXPECT_EQ(w.perception(a).heard[0].message.view(), "HELLO");
  EXPECT_FALSE(w.perception(a).heard[0].direction_rad.has_value());  // "self"
  ASSERT_EQ(w.perception(b).heard_count, 1u);
  ASSERT_TRUE(w.perception(b).heard[0].direction_rad.has_value());
  EXPECT_NEAR(std::abs(*w.perception(b).heard[0].direction_rad), std::numbers::pi, deg_to_rad(2.0));
  EXPECT_EQ(w.perception(b).heard[0].team.view(), "A");
  const std::string heard(w.perception_text(a));
  EXPECT_NE(heard.find("(hear A 0.00 self HELLO)"), std::string::npos) << heard;
  w.step();
  EXPECT_EQ(w.perception(b).heard_count, 0u);
  const std::string text(w.perception_text(a));
  EXPECT_EQ(text.find("(hear"), std::string::npos);
}

}  // namespace
}  // namespace strider::sim::testing
