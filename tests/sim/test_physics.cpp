// The simulator's physics and rules against independent references: free fall (closed form of
// the server's discrete integration with its drag), standing (weight, gravity, rest), the hinge
// motor rules, the action latency, placement conventions, auto-disable, the self-collision rule
// (the server's box test on hand-computed cases; the freeze, its immunity and the play modes on the
// simulator; the server's arms recording), determinism and independent worlds on threads.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <span>
#include <string>
#include <thread>
#include <variant>
#include <vector>

#include "replay_runner.hpp"
#include "strider/common/frames.hpp"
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

// ---- the self-collision rule ------------------------------------------------------------------

SelfCollisionBox cube(const Eigen::Vector3f& world_p_m, const Eigen::Matrix3f& world_R_box, float half_m = 0.05f) {
  return {world_p_m, world_R_box, Eigen::Vector3f::Constant(half_m)};
}

Eigen::Matrix3f rot(float angle_deg, const Eigen::Vector3f& axis) {
  return Eigen::AngleAxisf(static_cast<float>(deg_to_rad(angle_deg)), axis.normalized()).toRotationMatrix();
}

const Eigen::Vector3f kZero3f = Eigen::Vector3f::Zero();

TEST(SelfCollisionBoxes, AlignedBoxesNeverCollide) {
  // Every cross axis of two aligned boxes is 0 or a face axis; a zero axis gives 0 + 0.04 > 0:
  // "separated", however deep the overlap. Without the tolerance it is an ordinary SAT test.
  const Eigen::Matrix3f I = Eigen::Matrix3f::Identity();
  for (const Eigen::Vector3f& d : {kZero3f, Eigen::Vector3f(0.01f, 0.0f, 0.0f), Eigen::Vector3f(0.02f, -0.03f, 0.01f)}) {
    EXPECT_FALSE(self_collision_boxes_collide(cube(kZero3f, I), cube(d, I))) << d.transpose();
    EXPECT_TRUE(self_collision_boxes_collide(cube(kZero3f, I), cube(d, I), 0.0f)) << d.transpose();
  }
  EXPECT_FALSE(self_collision_boxes_collide(cube(kZero3f, I), cube({0.11f, 0.0f, 0.0f}, I), 0.0f));  // 1 cm apart
}

TEST(SelfCollisionBoxes, ARotationAboutASharedAxisNeverCollides) {
  // Rz(45 deg): A_z x B_z = 0 separates, as for the NAO's pitch joints, which all turn about x.
  for (int axis : {0, 2}) {
    const SelfCollisionBox b = cube(kZero3f, rot(45.0f, Eigen::Vector3f::Unit(axis)));
    EXPECT_FALSE(self_collision_boxes_collide(cube(kZero3f, Eigen::Matrix3f::Identity()), b));
    EXPECT_TRUE(self_collision_boxes_collide(cube(kZero3f, Eigen::Matrix3f::Identity()), b, 0.0f));
  }
}

TEST(SelfCollisionBoxes, AnEdgeAxisNeedsTheToleranceOverItsLengthOfOverlap) {
  // Coincident cubes (half h = 0.05), B = Rz(30) Rx(beta). L = A_z x B_z has length sin(beta) and
  // lies along B_x = (cos 30, sin 30, 0), so its reach is sin(beta) h (cos 30 + sin 30 + 1) =
  // 0.1183 sin(beta), against 0 + 0.04: separated for sin(beta) < 0.338, beta < 19.77 deg, however
  // deep the boxes interpenetrate. No other axis separates at these angles (the next shortest,
  // A_x x B_x of length 1/2, still reaches 0.056 at 15 deg).
  const SelfCollisionBox a = cube(kZero3f, Eigen::Matrix3f::Identity());
  const auto tilted = [](float beta_deg) {
    return cube(kZero3f, rot(30.0f, Eigen::Vector3f::UnitZ()) * rot(beta_deg, Eigen::Vector3f::UnitX()));
  };
  EXPECT_FALSE(self_collision_boxes_collide(a, tilted(15.0f)));
  EXPECT_FALSE(self_collision_boxes_collide(a, tilted(19.5f)));
  EXPECT_TRUE(self_collision_boxes_collide(a, tilted(20.0f)));
  EXPECT_TRUE(self_collision_boxes_collide(a, tilted(25.0f)));
  EXPECT_TRUE(self_collision_boxes_collide(a, tilted(15.0f), 0.0f));
}

TEST(SelfCollisionBoxes, ARotatedBoxPenetratingMoreThanTheToleranceCollides) {
  // B = Rz(45) Rx(45) (no axis parallel to one of A's), slid along x by s. The binding axis is the
  // edge A_z x B_y = (-1/2, -1/2, 0): |d.L| = s / 2, reach h (1/2 + 1/2) + h |B_x.L| = 0.05 +
  // 0.05 / sqrt 2 = 0.0854, so separated once s / 2 + 0.04 > 0.0854: s > 0.0907 (a penetration
  // of 0.04 / |L| = 0.057 along its unit direction). The face axis A_x would allow s < 0.0954.
  // Without the tolerance, A_x binds: overlap until s = 0.05 + 0.05 (0.707 + 0.5 + 0.5) = 0.1354.
  const SelfCollisionBox a = cube(kZero3f, Eigen::Matrix3f::Identity());
  const Eigen::Matrix3f r = rot(45.0f, Eigen::Vector3f::UnitZ()) * rot(45.0f, Eigen::Vector3f::UnitX());
  const auto slid = [&](float s) { return cube({s, 0.0f, 0.0f}, r); };
  EXPECT_TRUE(self_collision_boxes_collide(a, slid(0.0f)));
  EXPECT_TRUE(self_collision_boxes_collide(a, slid(0.085f)));
  EXPECT_FALSE(self_collision_boxes_collide(a, slid(0.095f)));
  EXPECT_TRUE(self_collision_boxes_collide(a, slid(0.13f), 0.0f));
  EXPECT_FALSE(self_collision_boxes_collide(a, slid(0.14f), 0.0f));
  // The test is symmetric in its two boxes (the server calls it with the earlier box first).
  for (float s : {0.0f, 0.085f, 0.095f})
    EXPECT_EQ(self_collision_boxes_collide(slid(s), a), self_collision_boxes_collide(a, slid(s))) << s;
}

// A box collider of the robot as the rule tests it, from the ground truth.
SelfCollisionBox rule_box(const World& w, RobotIndex r, const robot::Collider& c) {
  const BodyState& b = w.truth(r).body[index(c.body)];
  const Eigen::Vector3d size = to_simspark_body(std::get<robot::BoxShape>(c.shape).size_m).cwiseAbs();
  return {b.world_p_m.cast<float>(), b.world_R_simspark.cast<float>(), size.cast<float>() * 0.5f};
}

// The box pairs the rule tests (scene order, minus the exclusions) that overlap with this tolerance.
std::vector<SelfCollisionPair> overlapping_pairs(const World& w, RobotIndex r, float tolerance_m) {
  const robot::RobotModel& m = w.model(r);
  std::vector<const robot::Collider*> boxes;
  for (BodyId id : {BodyId::Torso, BodyId::RUpperArm, BodyId::RLowerArm, BodyId::LUpperArm, BodyId::LLowerArm,
                    BodyId::RThigh, BodyId::RShank, BodyId::RFoot, BodyId::RToe, BodyId::LThigh, BodyId::LShank,
                    BodyId::LFoot, BodyId::LToe})
    for (const robot::Collider& c : m.colliders)
      if (c.body == id && std::holds_alternative<robot::BoxShape>(c.shape)) boxes.push_back(&c);
  std::vector<SelfCollisionPair> out;
  for (std::size_t a = 0; a < boxes.size(); ++a)
    for (std::size_t b = a + 1; b < boxes.size(); ++b) {
      const auto& nc = boxes[b]->not_collide_with;
      if (std::find(nc.begin(), nc.end(), boxes[a]->name) != nc.end()) continue;
      if (self_collision_boxes_collide(rule_box(w, r, *boxes[a]), rule_box(w, r, *boxes[b]), tolerance_m))
        out.push_back({boxes[a]->body, boxes[b]->body});
    }
  return out;
}

std::string names(std::span<const SelfCollisionPair> pairs) {
  std::string s;
  for (const auto& p : pairs) {
    s.append(robot::name_of(p.first));
    s.push_back('-');
    s.append(robot::name_of(p.second));
    s.push_back(' ');
  }
  return s;
}

// One robot (type 0, left team, number 1) falling from 200 m in its zero pose: no ground, so the
// legs move as freely as the arms (the rule looks only at the boxes' relative poses).
World airborne_world(protocol::PlayMode mode) {
  World w(quiet());
  const RobotIndex r = w.add_robot(nao(0));
  w.init_robot(r, protocol::TeamSide::Left, "Test", 1);
  w.reset_zero_pose(r, Eigen::Vector3d(0.0, 0.0, 200.0), 0.0);
  w.set_play_mode(mode);
  return w;
}

// The right leg rolled out and yaw-pitched, the right forearm turned: with the right shoulder
// pitched down to -100 deg the lower arm lies in the thigh, tilted against every thigh axis
// (the rule fires for shoulder pitch -93 to -110 deg); pitched up at 0 it is clear of the body.
JointArray<double> arm_in_thigh_pose(double shoulder_pitch_deg) {
  JointArray<double> t{};
  t[index(JointId::RHipYawPitch)] = deg_to_rad(-45.0);
  t[index(JointId::RHipRoll)] = deg_to_rad(-20.0);
  t[index(JointId::RElbowYaw)] = deg_to_rad(30.0);
  t[index(JointId::RElbowRoll)] = deg_to_rad(30.0);
  t[index(JointId::RShoulderPitch)] = deg_to_rad(shoulder_pitch_deg);
  return t;
}

bool frozen_by_lower_arm_and_thigh(JointId j) {
  const auto arm = arm_joints(Side::Right);
  const auto leg = leg_joints(Side::Right);
  return std::find(arm.begin(), arm.end(), j) != arm.end() || std::find(leg.begin(), leg.end(), j) != leg.end();
}

double angle_deg(const World& w, JointId j) { return rad_to_deg(w.truth(0).joint_angle_rad[index(j)]); }

TEST(Rules, SelfCollisionOfArmAndThighFreezesTheirJointsOnceThenGivesTwoSecondsOfImmunity) {
  World w = airborne_world(protocol::PlayMode::PlayOn);
  auto drive = [&](const JointArray<double>& target) {
    w.set_command(0, servo(w.perception(0), target, 10.0));
    w.step();
  };
  // The legs and the forearm take their pose with the arm forward: nothing overlaps.
  for (int c = 0; c < 50; ++c) {
    drive(arm_in_thigh_pose(0.0));
    ASSERT_TRUE(w.self_collisions(0).empty()) << "cycle " << c << ": " << names(w.self_collisions(0));
  }
  // The arm swings down into the thigh.
  int c = 0;
  while (w.self_collisions(0).empty() && c++ < 100) drive(arm_in_thigh_pose(-100.0));
  ASSERT_FALSE(w.self_collisions(0).empty()) << "the lower arm never reached the thigh";
  const double t_freeze = w.game_time_s();
  ASSERT_EQ(w.self_collisions(0).size(), 1u) << names(w.self_collisions(0));
  EXPECT_EQ(w.self_collisions(0)[0].first, BodyId::RLowerArm);
  EXPECT_EQ(w.self_collisions(0)[0].second, BodyId::RThigh);
  EXPECT_EQ(names(overlapping_pairs(w, 0, kSelfCollisionTolerance_m)), names(w.self_collisions(0)));
  // rae1-4 (the lower arm's list) and rle1-6 (the thigh's): 1 s each; nothing else.
  for (std::size_t j = 0; j < kJointCountNoToes; ++j) {
    const JointId id = joint_at(j);
    const bool listed = frozen_by_lower_arm_and_thigh(id);
    EXPECT_DOUBLE_EQ(w.joint_freeze_s(0, id), listed ? 1.0 : 0.0) << kJointNames[j].label;
    EXPECT_DOUBLE_EQ(w.joint_freeze_immunity_s(0, id), listed ? 3.0 : 0.0) << kJointNames[j].label;
  }
  // Commanded away at once, the frozen joints hold (their commands are realized as speed 0)
  // for as long as the freeze lasts, the overlap going on; then the arm leaves the thigh.
  const double shoulder_at_freeze_deg = angle_deg(w, JointId::RShoulderPitch);
  const double hip_at_freeze_deg = angle_deg(w, JointId::RHipRoll);
  double thawed_at = -1.0;
  while (w.game_time_s() < t_freeze + 1.5) {
    drive(JointArray<double>{});
    const bool frozen = w.joint_freeze_s(0, JointId::RShoulderPitch) > 0.0;
    if (!frozen && thawed_at < 0.0) thawed_at = w.game_time_s();
    if (frozen) {
      EXPECT_EQ(w.self_collisions(0).size(), 1u) << "t " << w.game_time_s();
      EXPECT_NEAR(angle_deg(w, JointId::RShoulderPitch), shoulder_at_freeze_deg, 0.05) << "t " << w.game_time_s();
      EXPECT_NEAR(angle_deg(w, JointId::RHipRoll), hip_at_freeze_deg, 0.05) << "t " << w.game_time_s();
      EXPECT_GT(w.joint_freeze_s(0, JointId::RAnkleRoll), 0.0);
    }
    EXPECT_EQ(w.joint_freeze_s(0, JointId::LShoulderPitch), 0.0);
  }
  // Float game time, as on the server: a boundary may move by one cycle.
  EXPECT_NEAR(thawed_at - t_freeze, 1.0, kCycle_s + 1e-9);
  EXPECT_GT(angle_deg(w, JointId::RShoulderPitch), shoulder_at_freeze_deg + 30.0);
  EXPECT_TRUE(w.self_collisions(0).empty());
  // Back into the thigh while immune: the overlap is seen again but freezes nothing, until 3 s
  // after the freeze; then the joints freeze again, from the rule's next check.
  bool collided_while_immune = false;
  double refrozen_at = -1.0;
  while (refrozen_at < 0.0 && w.game_time_s() < t_freeze + 4.0) {
    drive(arm_in_thigh_pose(-100.0));
    if (w.joint_freeze_s(0, JointId::RShoulderPitch) > 0.0) {
      refrozen_at = w.game_time_s();
    } else if (!w.self_collisions(0).empty()) {
      collided_while_immune = true;
      EXPECT_GT(w.joint_freeze_immunity_s(0, JointId::RShoulderPitch), 0.0) << "t " << w.game_time_s();
      EXPECT_EQ(w.joint_freeze_s(0, JointId::RHipRoll), 0.0);
    }
  }
  EXPECT_TRUE(collided_while_immune);
  EXPECT_NEAR(refrozen_at - t_freeze, 3.0 + kCycle_s, kCycle_s + 1e-9);
  EXPECT_DOUBLE_EQ(w.joint_freeze_s(0, JointId::RHipRoll), 1.0);
  std::printf("rlowerarm-rthigh: frozen at t %.2f (shoulder pitch %.1f deg), thawed after %.2f s, frozen again after %.2f s\n",
              t_freeze, shoulder_at_freeze_deg, thawed_at - t_freeze, refrozen_at - t_freeze);
}

TEST(Rules, SelfCollisionIsCheckedUnlessTheGameIsPausedAndAPauseForgetsIt) {
  // The pose with the arm forward, then the arm down into the thigh, until the rule sees it.
  const auto drive_in = [](World& w) {
    for (int c = 0; c < 150 && (c < 50 || w.self_collisions(0).empty()); ++c) {
      w.set_command(0, servo(w.perception(0), arm_in_thigh_pose(c < 50 ? 0.0 : -100.0), 10.0));
      w.step();
    }
  };
  // Paused (BeforeKickOff, after a goal): the lower arm lies in the thigh, unseen.
  for (auto mode : {protocol::PlayMode::BeforeKickOff, protocol::PlayMode::GoalLeft, protocol::PlayMode::GoalRight}) {
    World w = airborne_world(mode);
    drive_in(w);
    EXPECT_EQ(names(overlapping_pairs(w, 0, kSelfCollisionTolerance_m)), "rlowerarm-rthigh ");
    EXPECT_TRUE(w.self_collisions(0).empty());
    EXPECT_EQ(w.joint_freeze_s(0, JointId::RShoulderPitch), 0.0);
  }
  // A robot on no team is not checked either.
  {
    World w(quiet());
    w.add_robot(nao(0));
    w.reset_zero_pose(0, Eigen::Vector3d(0.0, 0.0, 200.0), 0.0);
    w.set_play_mode(protocol::PlayMode::PlayOn);
    drive_in(w);
    EXPECT_FALSE(overlapping_pairs(w, 0, kSelfCollisionTolerance_m).empty());
    EXPECT_TRUE(w.self_collisions(0).empty());
  }
  // GameOver is not a pause: the rule freezes, and with the game clock stopped the freeze stays.
  {
    World w = airborne_world(protocol::PlayMode::GameOver);
    drive_in(w);
    EXPECT_FALSE(w.self_collisions(0).empty());
    for (int c = 0; c < 100; ++c) w.step();
    EXPECT_DOUBLE_EQ(w.joint_freeze_s(0, JointId::RShoulderPitch), 1.0);
  }
  // A pause ends the freeze and forgets the timers: back in play the overlap freezes at once.
  {
    World w = airborne_world(protocol::PlayMode::PlayOn);
    drive_in(w);
    ASSERT_GT(w.joint_freeze_s(0, JointId::RShoulderPitch), 0.0);
    w.set_play_mode(protocol::PlayMode::GoalLeft);
    w.step();
    for (std::size_t j = 0; j < kJointCountNoToes; ++j) {
      EXPECT_EQ(w.joint_freeze_s(0, joint_at(j)), 0.0) << kJointNames[j].label;
      EXPECT_EQ(w.joint_freeze_immunity_s(0, joint_at(j)), 0.0) << kJointNames[j].label;
    }
    w.set_play_mode(protocol::PlayMode::KickOffRight);
    w.step();
    EXPECT_DOUBLE_EQ(w.joint_freeze_s(0, JointId::RShoulderPitch), 1.0);
  }
}

TEST(Rules, SelfCollisionIgnoresBoxesTurnedAboutParallelAxes) {
  // Both hip rolls towards each other: the thighs meet deeply, but they turn about the same
  // (forward) axis, so a cross axis vanishes and the server's test never flags them.
  World w = standing_world();
  JointArray<double> target{};
  target[index(JointId::LHipRoll)] = deg_to_rad(-25.0);
  target[index(JointId::RHipRoll)] = deg_to_rad(25.0);
  bool thighs_overlap = false;
  for (int c = 0; c < 60; ++c) {
    w.set_command(0, servo(w.perception(0), target, 10.0));
    w.step();
    for (const auto& p : overlapping_pairs(w, 0, 0.0f))
      thighs_overlap = thighs_overlap || (p.first == BodyId::RThigh && p.second == BodyId::LThigh);
    EXPECT_TRUE(w.self_collisions(0).empty()) << "cycle " << c << ": " << names(w.self_collisions(0));
  }
  EXPECT_TRUE(thighs_overlap);
  EXPECT_EQ(w.joint_freeze_s(0, JointId::LHipRoll), 0.0);
}

TEST(Rules, SelfCollisionNeverFreezesTheServersPitchOnlyArmSwing) {
  // arms_type0_k10 (the server logged no ANALYSECOLLISIONS): the shoulder pitch swings the
  // arms past the legs and torso with every roll and yaw at 0, so every box keeps its x axis
  // parallel to the others' and the rule cannot fire, even where the boxes overlap.
  const Recording rec = load_recording("arms_type0_k10", 0);
  std::size_t cycles = 0, overlapping = 0;
  std::string overlap_names;
  replay(rec, {}, [&](const World& w, RobotIndex r) {
    ++cycles;
    EXPECT_TRUE(w.self_collisions(r).empty()) << names(w.self_collisions(r));
    for (std::size_t j = 0; j < kJointCountNoToes; ++j) EXPECT_EQ(w.joint_freeze_s(r, joint_at(j)), 0.0);
    const auto pairs = overlapping_pairs(w, r, 0.0f);
    if (!pairs.empty()) {
      ++overlapping;
      if (overlap_names.empty()) overlap_names = names(pairs);
    }
  });
  std::printf("arms_type0_k10: %zu cycles, boxes overlapping (tolerance 0) in %zu, e.g. %s\n", cycles, overlapping,
              overlap_names.c_str());
  EXPECT_GT(cycles, 500u);
  EXPECT_GT(overlapping, 0u);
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
