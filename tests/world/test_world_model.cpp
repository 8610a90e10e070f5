// The world model: the closed-form pose fit against constructed observations, and the filter in
// the embedded world (vision with the server's noise, the walk's odometry) against the
// simulator's truth: walking and turning from a known start, from no start, after a teleport;
// the ball and the other players.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "allocation_counter.hpp"
#include "strider/control/joint_servo.hpp"
#include "strider/planning/walk_params.hpp"
#include "strider/scenario/embedded_world.hpp"
#include "strider/walk/walk_engine.hpp"
#include "strider/world/field.hpp"
#include "strider/world/world_model.hpp"
#include "strider_test_paths.hpp"

namespace strider::world {
namespace {

const robot::RobotModel& nao() {
  static const robot::RobotModel m = robot::load_robot_model(strider::testing::source_dir() / "config/robots/nao.yaml", 0);
  return m;
}

TEST(FitPose, RecoversThePoseFromTheLandmarksSeenFromIt) {
  const Pose2 truth{-4.2, 1.7, 0.6};
  const Eigen::Rotation2Dd to_robot(-truth.theta_rad);
  std::vector<Eigen::Vector2d> seen, field;
  for (const FieldLandmark& l : field_landmarks()) {
    field.push_back(l.world_p_m.head<2>());
    seen.push_back(to_robot * (l.world_p_m.head<2>() - Eigen::Vector2d(truth.x_m, truth.y_m)));
  }
  for (const int n : {2, 3, 8}) {
    const Pose2 p = fit_pose(seen.data(), field.data(), n);
    EXPECT_NEAR(p.x_m, truth.x_m, 1e-9) << n;
    EXPECT_NEAR(p.y_m, truth.y_m, 1e-9) << n;
    EXPECT_NEAR(p.theta_rad, truth.theta_rad, 1e-12) << n;
  }
}

// The world model's input after a walk cycle on perception p, as the agent's tick builds it.
WorldModel::Input input_of(const walk::WalkEngine& engine, const protocol::Perception& p) {
  WorldModel::Input in;
  in.perception = &p;
  in.world_R_torso = engine.telemetry().estimate.world_R_torso;
  in.odometry_m = engine.telemetry().odometry_delta;
  return in;
}

struct Errors {
  std::vector<double> position_m, heading_rad;
  std::uint64_t refixes = 0;  // the model's closed-form fixes over the run
  double quantile(const std::vector<double>& v, double q) const {
    std::vector<double> s = v;
    std::sort(s.begin(), s.end());
    return s.empty() ? 1e9 : s[static_cast<std::size_t>(q * static_cast<double>(s.size() - 1))];
  }
};

// Walks 40 s (straight, turning left, straight, turning right) from (x, y, yaw); the world model
// starts from that pose when `known`, else from nothing. teleport_at_s >= 0: the robot is moved
// 2 m sideways then, unknown to the model. Errors from the first localised cycle on (from 4 s
// after a teleport). `vision`: what of the See the model is given.
enum class Sees { Everything, LinesOnly, Nothing };
Errors walk_and_track(bool known, double teleport_at_s, std::size_t* allocations = nullptr,
                      Sees vision = Sees::Everything) {
  const walk::WalkEngineConfig cfg = walk::load_walk_engine_config(strider::testing::source_dir() / "params");
  scenario::EmbeddedWorld world(nao(), 5, true, scenario::PerceptionPath::Wire);
  const double x0 = -6.0, y0 = 3.0, yaw0 = -0.4;
  world.place(x0, y0, yaw0);
  world.set_play_mode(protocol::PlayMode::PlayOn);
  walk::WalkEngine engine(nao(), cfg);
  control::JointServo servo(control::servo_limits(nao()), cfg.machine.servo);
  WorldModel wm(nao());
  if (known) wm.reset({x0, y0, yaw0}, 0.1, 0.05);
  const planning::WalkCommand forward = planning::forward_command(cfg.walk.planners);
  Errors e;
  e.position_m.reserve(2000);
  e.heading_rad.reserve(2000);
  for (int c = 0; c < 50 * 40; ++c) {
    const double t = c * 0.02;
    planning::WalkCommand cmd = forward;
    const int segment = static_cast<int>(t / 5.0) % 4;
    if (segment == 1) cmd.step_angle_rad += 0.15;
    if (segment == 3) cmd.step_angle_rad -= 0.15;
    if (teleport_at_s >= 0 && std::abs(t - teleport_at_s) < 1e-9) {
      const scenario::GroundTruth& g = world.truth();
      world.world().move_agent_pos(0, g.world_p_torso_m + Eigen::Vector3d(0.0, 2.0, 0.0));
    }
    engine.set_command(cmd, t > 1.0);
    protocol::Perception p = world.perception();
    if (vision != Sees::Everything) p.vision.landmark_seen.fill(false);
    if (vision == Sees::Nothing) p.vision.line_count = 0;
    const protocol::EffectorCommand& out = walk::tick_alone(engine, servo, p);
    const WorldModel::Input in = input_of(engine, p);
    const strider::testing::AllocationCounter counter;
    const WorldState& s = wm.update(in);
    if (allocations != nullptr) *allocations += counter.count();
    const scenario::GroundTruth& g = world.truth();
    const bool settling = teleport_at_s >= 0 && t >= teleport_at_s && t < teleport_at_s + 4.0;
    e.refixes = s.refixes;
    if (s.localised && !settling) {
      e.position_m.push_back(std::hypot(s.pose.x_m - g.world_p_torso_m.x(), s.pose.y_m - g.world_p_torso_m.y()));
      e.heading_rad.push_back(std::abs(std::remainder(s.pose.theta_rad - g.yaw_rad(), 2.0 * std::numbers::pi)));
    }
    world.step(out);
    EXPECT_GT(g.world_p_torso_m.z(), 0.25) << "the walk fell at " << t << " s";
  }
  return e;
}

TEST(WorldModel, TracksTheRobotWalkingAndTurningFromAKnownStart) {
  std::size_t allocations = 0;
  const Errors e = walk_and_track(true, -1.0, &allocations);
  ASSERT_GT(e.position_m.size(), 1900u);
  EXPECT_LT(e.quantile(e.position_m, 0.5), 0.1);
  EXPECT_LT(e.quantile(e.position_m, 0.95), 0.3);
  EXPECT_LT(e.quantile(e.heading_rad, 0.5), 5.0 * std::numbers::pi / 180.0);
  EXPECT_EQ(allocations, 0u);
  EXPECT_EQ(e.refixes, 0u);  // the filter alone
}

TEST(WorldModel, FindsItselfWithoutAStartFromTheLandmarksAlone) {
  const Errors e = walk_and_track(false, -1.0);
  ASSERT_GT(e.position_m.size(), 1800u);  // localised within the first 2 s
  EXPECT_LT(e.quantile(e.position_m, 0.5), 0.1);
  EXPECT_LT(e.quantile(e.position_m, 0.95), 0.3);
}

// The field lines alone hold the pose from a known start; without them (the odometry and the gyro
// alone) it drifts.
TEST(WorldModel, TheFieldLinesAloneHoldThePose) {
  const Errors lines = walk_and_track(true, -1.0, nullptr, Sees::LinesOnly);
  const Errors blind = walk_and_track(true, -1.0, nullptr, Sees::Nothing);
  ASSERT_GT(lines.position_m.size(), 1900u);
  EXPECT_LT(lines.quantile(lines.position_m, 0.5), 0.1);
  EXPECT_LT(lines.quantile(lines.position_m, 0.95), 0.3);
  EXPECT_LT(lines.quantile(lines.position_m, 0.95), 0.5 * blind.quantile(blind.position_m, 0.95));
}

TEST(WorldModel, RecoversFromATeleportItWasNotTold) {
  const Errors e = walk_and_track(true, 12.0);
  EXPECT_GE(e.refixes, 1u);  // the gate refused the moved robot's landmarks until a fix
  EXPECT_LT(e.quantile(e.position_m, 0.5), 0.1);
  EXPECT_LT(e.quantile(e.position_m, 0.95), 0.3);
}

// The ball, kicked after 3 s, and three other robots standing in front of the robot (one
// teammate, two opponents), seen through the wire perception with the server's noise: each is
// tracked where the simulator has it, teammates and opponents apart, and the rolling ball's
// velocity is found.
TEST(WorldModel, TracksTheBallAndTheOtherPlayersAgainstTheSimulatorsTruth) {
  const walk::WalkEngineConfig cfg = walk::load_walk_engine_config(strider::testing::source_dir() / "params");
  scenario::EmbeddedWorld world(nao(), 11, true, scenario::PerceptionPath::Wire);
  world.place(-4.0, 0.0, 0.0);
  world.add_robot(protocol::TeamSide::Left, "Strider", 2, -1.5, 1.2, 0.0);
  world.add_robot(protocol::TeamSide::Right, "Rival", 3, -0.5, -1.0, 3.1);
  world.add_robot(protocol::TeamSide::Right, "Rival", 7, 0.5, 1.5, 3.1);
  world.world().set_ball(Eigen::Vector3d(-2.5, -0.8, 0.042));
  world.set_play_mode(protocol::PlayMode::PlayOn);
  walk::WalkEngine engine(nao(), cfg);
  control::JointServo servo(control::servo_limits(nao()), cfg.machine.servo);
  WorldModel wm(nao());
  wm.set_team("Strider", 1);
  wm.reset({-4.0, 0.0, 0.0}, 0.05, 0.02);
  std::vector<double> ball_error, ball_speed_error, player_error;
  Eigen::Vector2d last_ball = world.truth().world_p_ball_m.head<2>();
  for (int c = 0; c < 50 * 6; ++c) {
    if (c == 150) world.world().set_ball_velocity(Eigen::Vector3d(1.0, 0.5, 0.0));  // kicked at 3 s
    const protocol::Perception& p = world.perception();
    const protocol::EffectorCommand& out = walk::tick_alone(engine, servo, p);
    const WorldModel::Input in = input_of(engine, p);
    const WorldState& s = wm.update(in);
    const scenario::GroundTruth& g = world.truth();
    const Eigen::Vector2d ball = g.world_p_ball_m.head<2>();
    const Eigen::Vector2d ball_v = (ball - last_ball) / 0.02;
    last_ball = ball;
    if (c >= 100) {  // 2 s: the tracks have settled
      ASSERT_TRUE(s.ball_known);
      ball_error.push_back((s.ball_p_m - ball).norm());
      if (c >= 175 && ball_v.norm() > 0.2) ball_speed_error.push_back((s.ball_v_m_s - ball_v).norm());  // rolling
      ASSERT_EQ(g.other_count, 3u);
      for (std::size_t k = 0; k < g.other_count; ++k) {
        const scenario::GroundTruth::OtherRobot& o = g.others[k];
        const TrackedPlayer& t = s.players[player_slot(o.side == protocol::TeamSide::Left, o.unum)];
        ASSERT_TRUE(t.known) << "player " << o.unum;
        player_error.push_back((t.p_m - o.world_p_torso_m.head<2>()).norm());
      }
      EXPECT_EQ(s.players_known, 3);  // nobody else: the teammate is not taken for opponent 2
    }
    world.step(out);
  }
  Errors e;
  ASSERT_GT(ball_speed_error.size(), 5u);
  EXPECT_LT(e.quantile(ball_error, 0.5), 0.05);
  EXPECT_LT(e.quantile(ball_error, 0.95), 0.15);
  EXPECT_LT(e.quantile(ball_speed_error, 0.5), 0.1);
  EXPECT_LT(e.quantile(player_error, 0.5), 0.1);
  EXPECT_LT(e.quantile(player_error, 0.95), 0.15);
}

// The camera sees the robot's own feet when the head looks down; the server names them with the
// robot's team and number. They are not another player.
TEST(WorldModel, TheRobotsOwnFeetAreNotATeammate) {
  const walk::WalkEngineConfig cfg = walk::load_walk_engine_config(strider::testing::source_dir() / "params");
  for (const int own_number : {1, 2}) {
    scenario::EmbeddedWorld world(nao(), 3, false, scenario::PerceptionPath::Wire);
    world.place(-4.0, 0.0, 0.0);
    world.set_play_mode(protocol::PlayMode::PlayOn);
    walk::WalkEngine engine(nao(), cfg);
    control::JointServo servo(control::servo_limits(nao()), cfg.machine.servo);
    WorldModel wm(nao());
    wm.set_team("Strider", own_number);  // the world numbered it 1
    wm.reset({-4.0, 0.0, 0.0}, 0.05, 0.02);
    int seen_self = 0;
    for (int c = 0; c < 150; ++c) {
      const protocol::Perception& p = world.perception();
      protocol::EffectorCommand out = walk::tick_alone(engine, servo, p);
      const double pitch = p.joint_angle_rad[index(JointId::HeadPitch)];
      out.set_speed(JointId::HeadPitch, 5.0 * (-0.65 - pitch));  // looking down at its feet
      const WorldModel::Input in = input_of(engine, p);
      const WorldState& s = wm.update(in);
      seen_self += p.vision.player_count > 0 ? 1 : 0;
      if (own_number == 1) {
        EXPECT_EQ(s.players_known, 0) << "cycle " << c;
      }
      world.step(out);
    }
    EXPECT_GT(seen_self, 10) << "the camera never saw the robot's own body";
    if (own_number == 2) {  // told a wrong number: its own feet become teammate 1
      EXPECT_TRUE(wm.state().players[player_slot(true, 1)].known);
    }
  }
}

}  // namespace
}  // namespace strider::world
