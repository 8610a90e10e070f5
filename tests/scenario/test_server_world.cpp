// The scenario stage on a SimSpark server: the monitor's ground truth read from the real
// server's recorded full state and from strider-sim's monitor writer, and a short scenario on
// strider-sim (started as a process, sync mode) against the same run on the embedded world.
#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "../sim/test_server_support.hpp"
#include "real_server.hpp"
#include "scenario_support.hpp"
#include "strider/common/units.hpp"
#include "strider/net/net_error.hpp"
#include "strider/scenario/metrics.hpp"
#include "strider/scenario/server_world.hpp"
#include "strider/sim/monitor.hpp"
#include "strider/sim/world.hpp"
#include "strider/walk/walk_engine.hpp"

using namespace strider;
using namespace strider::scenario;
using strider::scenario::testing::nao;
using strider::scenario::testing::short_options;

namespace {

std::vector<std::string> capture_lines(const std::string& name) {
  std::ifstream in(strider::testing::simspark_dir() / "captures" / name);
  std::vector<std::string> lines;
  for (std::string l; std::getline(in, l);)
    if (!l.empty()) lines.push_back(l);
  return lines;
}

}  // namespace

// The real server's full state with one robot after init (FACTS.md: unum 1 of the left team at
// its start slot (-14.2, 9.2), facing +x, standing at 0.3839 m).
TEST(MonitorTruthReader, ReadsTheRealServersFullState) {
  const auto lines = capture_lines("monitor_fullstate_and_updates_with_nao.txt");
  ASSERT_GE(lines.size(), 2u);
  MonitorTruthReader reader(nao());
  reader.set_robot(1, protocol::TeamSide::Left);
  ASSERT_TRUE(reader.read(lines[0]));
  EXPECT_TRUE(reader.last_was_full_state());
  ASSERT_TRUE(reader.has_robot());
  GroundTruth t;
  reader.fill(t);
  EXPECT_NEAR(t.world_p_torso_m.x(), -14.2, 1e-4);
  EXPECT_NEAR(t.world_p_torso_m.y(), 9.2, 1e-4);
  EXPECT_NEAR(t.world_p_torso_m.z(), 0.38387, 1e-4);
  EXPECT_NEAR(t.yaw_rad(), 0.0, 1e-3);
  EXPECT_LT(t.tilt_rad(), 1e-3);
  ASSERT_TRUE(t.has_com);
  EXPECT_EQ(t.body_count, nao().body_count());
  // The COM of the standing NAO lies a little below the torso centre, over the feet.
  EXPECT_NEAR(t.world_p_com_m.x(), -14.2, 0.03);
  EXPECT_NEAR(t.world_p_com_m.y(), 9.2, 0.03);
  EXPECT_GT(t.world_p_com_m.z(), 0.2);
  EXPECT_LT(t.world_p_com_m.z(), t.world_p_torso_m.z());
  // The ball at the centre spot, no other robot.
  ASSERT_TRUE(t.has_ball);
  EXPECT_NEAR(t.world_p_ball_m.x(), 0.0, 1e-6);
  EXPECT_NEAR(t.world_p_ball_m.y(), 0.0, 1e-6);
  EXPECT_NEAR(t.world_p_ball_m.z(), 0.0417605, 1e-6);
  EXPECT_EQ(t.other_count, 0u);
  // The updates that follow are read (same robot, same place).
  ASSERT_TRUE(reader.read(lines[1]));
  EXPECT_FALSE(reader.last_was_full_state());
  EXPECT_TRUE(reader.has_robot());
  // Another robot is not found.
  MonitorTruthReader other(nao());
  other.set_robot(2, protocol::TeamSide::Left);
  ASSERT_TRUE(other.read(lines[0]));
  EXPECT_FALSE(other.has_robot());
  GroundTruth o;
  other.fill(o);
  ASSERT_EQ(o.other_count, 1u);  // for it, number 1 is another robot
  EXPECT_EQ(o.others[0].unum, 1);
  EXPECT_EQ(o.others[0].side, protocol::TeamSide::Left);
  EXPECT_NEAR(o.others[0].world_p_torso_m.x(), -14.2, 1e-4);
  EXPECT_NEAR(o.others[0].world_p_torso_m.y(), 9.2, 1e-4);
  EXPECT_FALSE(other.read("(not a monitor message)"));
}

// strider-sim's monitor writer on a walking-like pose: every body and the COM come back as the
// world has them (to the six printed digits).
TEST(MonitorTruthReader, RoundTripsStriderSimsMonitorWriter) {
  sim::World world;
  const sim::RobotIndex r = world.add_robot(nao());
  world.init_robot(r, protocol::TeamSide::Left, "Strider", 3);
  world.reset_zero_pose(r, Eigen::Vector3d(1.5, -2.0, 0.39), 0.8);
  protocol::EffectorCommand c;
  c.set_speed(JointId::LHipPitch, 1.0);
  c.set_speed(JointId::RKnee, -1.5);
  for (int i = 0; i < 30; ++i) {
    world.set_command(r, c);
    world.step();
  }
  sim::MonitorSnapshot snap;
  snap.game.team_left.assign("Strider");
  sim::MonitorRobot m;
  m.robot_type = 0;
  m.unum = 3;
  m.side = protocol::TeamSide::Left;
  const sim::RobotTruth& truth = world.truth(r);
  for (const robot::BodyId b : sim::monitor_body_order(0)) {
    Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
    t.linear() = truth.body[robot::index(b)].world_R_simspark;
    t.translation() = truth.body[robot::index(b)].world_p_m;
    m.world_T_body[robot::index(b)] = t;
  }
  snap.robots.push_back(m);
  sim::MonitorRobot opponent = m;  // an opponent 2 m ahead, and the ball
  opponent.unum = 5;
  opponent.side = protocol::TeamSide::Right;
  for (Eigen::Isometry3d& t : opponent.world_T_body) t.pretranslate(Eigen::Vector3d(2.0, 0.0, 0.0));
  snap.robots.push_back(opponent);
  snap.world_T_ball = Eigen::Isometry3d(Eigen::Translation3d(-0.7, 3.1, 0.042));
  sim::MonitorWriter writer;
  std::string text;
  writer.write(snap, true, text);
  MonitorTruthReader reader(nao());
  reader.set_robot(3, protocol::TeamSide::Left);
  ASSERT_TRUE(reader.read(text));
  ASSERT_TRUE(reader.has_robot());
  GroundTruth g;
  reader.fill(g);
  const sim::BodyState& torso = truth.body[robot::index(robot::BodyId::Torso)];
  EXPECT_LT((g.world_p_torso_m - torso.world_p_m).norm(), 1e-5);
  EXPECT_LT((g.world_R_torso - torso.world_R_body).norm(), 1e-5);
  ASSERT_TRUE(g.has_com);
  EXPECT_LT((g.world_p_com_m - truth.world_p_com_m).norm(), 1e-5);
  for (std::size_t b = 0; b < g.body_count; ++b)
    EXPECT_LT((g.world_p_body_m[b] - truth.body[b].world_p_m).norm(), 1e-5) << robot::name_of(robot::body_at(b));
  ASSERT_TRUE(g.has_ball);
  EXPECT_LT((g.world_p_ball_m - Eigen::Vector3d(-0.7, 3.1, 0.042)).norm(), 1e-5);
  ASSERT_EQ(g.other_count, 1u);
  EXPECT_EQ(g.others[0].unum, 5);
  EXPECT_EQ(g.others[0].side, protocol::TeamSide::Right);
  EXPECT_LT((g.others[0].world_p_torso_m - torso.world_p_m - Eigen::Vector3d(2.0, 0.0, 0.0)).norm(), 1e-5);
}

namespace {

std::vector<std::string> sim_command(bool every_second_cycle) {
  std::vector<std::string> c{STRIDER_SIM_BIN, "--sync", "--agent-port", "0", "--server-port", "0", "--no-noise"};
  if (every_second_cycle) c.push_back("--monitor-every-second-cycle");
  return c;
}

struct Sim {
  server_test::Process process;
  ServerWorldOptions options;
  explicit Sim(bool monitor_every_second_cycle = false) : process(sim_command(monitor_every_second_cycle)) {
    const auto line = process.read_line(60.0);
    if (!line) throw std::runtime_error("strider-sim printed nothing");
    unsigned agent = 0, monitor = 0;
    if (std::sscanf(line->c_str(), "strider-sim: agent port %u, monitor port %u", &agent, &monitor) != 2)
      throw std::runtime_error("unexpected first line: " + *line);
    options.agent_port = static_cast<std::uint16_t>(agent);
    options.monitor_port = static_cast<std::uint16_t>(monitor);
  }
  WorldFactory factory() const {
    return [o = options](std::uint64_t) -> std::unique_ptr<ScenarioWorld> {
      return std::make_unique<ServerWorld>(nao(), o);
    };
  }
};

double max_path_difference_m(const RunLog& a, const RunLog& b) {
  double worst = 0.0;
  const std::size_t n = std::min(a.size(), b.size());
  for (std::size_t i = 0; i < n; ++i)
    worst = std::max(worst, std::hypot(a.rows()[i].torso_x_m - b.rows()[i].torso_x_m,
                                       a.rows()[i].torso_y_m - b.rows()[i].torso_y_m));
  return worst;
}

}  // namespace

// max-speed over 1 m on strider-sim and on the embedded world whose agent reads the same
// two-decimal wire perception: the same physics and the same sensor values, so the same walk.
// What differs is the placement (trainer moves while the joints go to 0, one extra cycle; 1 mm
// after the 1 s stand). Measured: torso paths within 1.9 cm over the 3 s run, speeds and times
// within 0.5%. Tolerances: 8 cm, 5%, 0.2 s.
TEST(ServerWorld, MaxSpeedOnStriderSimAgreesWithTheEmbeddedWorld) {
  Sim sim;
  RunOptions o = short_options(0.1);
  o.episodes = 1;
  o.threads = 1;
  const ScenarioResult on_server = run_scenario("max-speed", sim.factory(), o);
  const WorldFactory wire = [](std::uint64_t seed) -> std::unique_ptr<ScenarioWorld> {
    return std::make_unique<EmbeddedWorld>(nao(), seed, false, PerceptionPath::Wire);
  };
  const ScenarioResult in_process = run_scenario("max-speed", wire, o);
  ASSERT_GT(on_server.log.size(), 50u);
  for (std::size_t i = 1; i < on_server.log.size(); ++i)
    ASSERT_NEAR(on_server.log.rows()[i].time_s - on_server.log.rows()[i - 1].time_s, kCycle_s, 1e-6);
  const double path = max_path_difference_m(on_server.log, in_process.log);
  std::printf("[ figures  ] server vs embedded: torso path within %.4f m; time %.2f / %.2f s; speed %.4f / %.4f m/s; "
              "fitness %.4f / %.4f\n",
              path, on_server.value("time_mean"), in_process.value("time_mean"), on_server.value("speed_mean"),
              in_process.value("speed_mean"), on_server.value("fitness_mean"), in_process.value("fitness_mean"));
  EXPECT_EQ(on_server.value("falls"), in_process.value("falls"));
  EXPECT_EQ(on_server.value("reached"), in_process.value("reached"));
  EXPECT_LT(path, 0.08);
  EXPECT_NEAR(on_server.value("speed_mean"), in_process.value("speed_mean"), 0.05 * in_process.value("speed_mean"));
  EXPECT_NEAR(on_server.value("time_mean"), in_process.value("time_mean"), 0.2);
  // The ground truth carried the COM (all bodies from the full states).
  EXPECT_GT(on_server.log.rows().back().com_z_m, 0.15);
}

// The same on the league's server, rcssserver3d-sync: the scenario runs through ServerWorld as
// on strider-sim, and the walk agrees with the embedded world's (torso path over the 3 s run,
// speed within 2 %).
namespace {

// Fresh robots on the running real server, one per episode.
WorldFactory on(const strider::testing::RealServer& server) {
  ServerWorldOptions so;
  so.agent_port = server.agent_port();
  so.monitor_port = server.monitor_port();
  return [so](std::uint64_t) -> std::unique_ptr<ScenarioWorld> { return std::make_unique<ServerWorld>(nao(), so); };
}

}  // namespace

TEST(ServerWorld, MaxSpeedOnRcssserver3dAgreesWithTheEmbeddedWorld) {
  STRIDER_REQUIRE_REAL_SERVER();
  strider::testing::RealServer server;
  RunOptions o = short_options(0.1);
  o.episodes = 1;
  o.threads = 1;
  const WorldFactory real = on(server);
  const ScenarioResult on_server = run_scenario("max-speed", real, o);
  const WorldFactory wire = [](std::uint64_t seed) -> std::unique_ptr<ScenarioWorld> {
    return std::make_unique<EmbeddedWorld>(nao(), seed, false, PerceptionPath::Wire);
  };
  const ScenarioResult in_process = run_scenario("max-speed", wire, o);
  ASSERT_GT(on_server.log.size(), 50u);
  for (std::size_t i = 1; i < on_server.log.size(); ++i)
    ASSERT_NEAR(on_server.log.rows()[i].time_s - on_server.log.rows()[i - 1].time_s, kCycle_s, 1e-3) << i;
  const double path = max_path_difference_m(on_server.log, in_process.log);
  std::printf("[ figures  ] rcssserver3d vs embedded: torso path within %.4f m; time %.2f / %.2f s; speed %.4f / %.4f "
              "m/s\n",
              path, on_server.value("time_mean"), in_process.value("time_mean"), on_server.value("speed_mean"),
              in_process.value("speed_mean"));
  EXPECT_EQ(on_server.value("falls"), in_process.value("falls"));
  EXPECT_EQ(on_server.value("reached"), in_process.value("reached"));
  EXPECT_LT(path, 0.08);
  EXPECT_NEAR(on_server.value("speed_mean"), in_process.value("speed_mean"), 0.02 * in_process.value("speed_mean"));
  EXPECT_GT(on_server.log.rows().back().com_z_m, 0.15);
}

// The default walk turning on rcssserver3d-sync as in-process: the first four trials of the turn
// scenario (full forward speed, 15 and 30 deg/s both ways, 10 s each) reach 0.9-1.1 of the
// commanded rate without a fall.
TEST(ServerWorld, TheDefaultWalkTurnsAtTheCommandedRateOnRcssserver3d) {
  STRIDER_REQUIRE_REAL_SERVER();
  strider::testing::RealServer server;
  RunOptions o;
  o.progress = false;
  o.threads = 1;
  o.episodes = 4;
  o.walk = walk::load_walk_engine_config(strider::testing::source_dir() / "params");
  const ScenarioResult r = run_scenario("turn", on(server), o);
  for (const std::string& l : r.summary) std::printf("[ figures  ] %s\n", l.c_str());
  EXPECT_EQ(r.value("falls"), 0.0);
  EXPECT_GE(r.value("ratio_min"), 0.9);
  EXPECT_LE(r.value("ratio_max"), 1.1);
}

TEST(ServerWorld, PlacesTheRobotAndRefusesToPush) {
  Sim sim;
  ServerWorld world(nao(), sim.options);
  world.place(-3.0, 2.0, deg_to_rad(45.0));
  const GroundTruth& g = world.truth();
  EXPECT_NEAR(g.world_p_torso_m.x(), -3.0, 0.01);
  EXPECT_NEAR(g.world_p_torso_m.y(), 2.0, 0.01);
  EXPECT_NEAR(g.yaw_rad(), deg_to_rad(45.0), 0.01);
  EXPECT_LT(g.tilt_rad(), 0.01);
  for (std::size_t j = 0; j < nao().joint_count(); ++j) EXPECT_NEAR(world.perception().joint_angle_rad[j], 0.0, deg_to_rad(0.2));
  EXPECT_EQ(world.stale_truth_cycles(), 0u);
  EXPECT_THROW(world.push_torso(Eigen::Vector3d(1.0, 0.0, 0.0)), std::runtime_error);
}

// A monitor stream every 0.04 s, as rcssserver3d's: every other cycle keeps the last truth
// (counted), and walking still works. The second placement finds the robot frozen by ODE's
// auto-disable (it stood still after the first), which place() must wake.
TEST(ServerWorld, MonitorEverySecondCycle) {
  Sim sim(true);
  ServerWorld world(nao(), sim.options);
  world.place(1.0, -1.0, 0.0);
  EXPECT_NEAR(world.truth().world_p_torso_m.x(), 1.0, 0.01);
  EXPECT_NEAR(world.truth().world_p_torso_m.y(), -1.0, 0.01);
  const RunLog log = run_command_sequence(world, short_options(1.0).walk,
                                          {{1.0, planning::WalkCommand{0.05, 0.0, 0.0}, true}}, 1.0, -1.0, 0.0);
  ASSERT_GT(log.size(), 40u);
  EXPECT_FALSE(log.rows().back().fallen);
  EXPECT_GT(log.rows().back().torso_x_m, 1.0);  // walked forward
  EXPECT_GT(world.stale_truth_cycles(), 20u);    // about every second cycle
}

TEST(ServerWorld, NoServerIsAClearError) {
  ServerWorldOptions o;
  o.agent_port = 1;  // nobody listens
  o.monitor_port = 1;
  o.timeout_s = 1.0;
  EXPECT_THROW({ ServerWorld w(nao(), o); }, net::NetError);
}

// The wire path gives the agent the server's two-decimal values of the same state.
TEST(EmbeddedWorld, WirePerceptionIsTheExactOneRoundedToTheServersDecimals) {
  EmbeddedWorld exact(nao(), 1, false, PerceptionPath::Exact), wire(nao(), 1, false, PerceptionPath::Wire);
  protocol::EffectorCommand c;
  c.set_speed(JointId::LKnee, -1.0);
  c.set_speed(JointId::RShoulderPitch, 0.7);
  for (EmbeddedWorld* w : {&exact, &wire}) {
    w->place(0.0, 0.0, 0.3);
    w->set_play_mode(protocol::PlayMode::PlayOn);
    for (int i = 0; i < 20; ++i) w->step(c);
  }
  const protocol::Perception &e = exact.perception(), &p = wire.perception();
  bool any_differs = false;
  for (std::size_t j = 0; j < nao().joint_count(); ++j) {
    EXPECT_NEAR(p.joint_angle_rad[j], e.joint_angle_rad[j], deg_to_rad(0.005) + 1e-9) << j;
    any_differs = any_differs || p.joint_angle_rad[j] != e.joint_angle_rad[j];
  }
  EXPECT_TRUE(any_differs);  // it is the rounded text, not the exact value
  EXPECT_LT((p.gyro_rad_s - e.gyro_rad_s).cwiseAbs().maxCoeff(), deg_to_rad(0.005) + 1e-9);
  EXPECT_LT((p.accel_m_s2 - e.accel_m_s2).cwiseAbs().maxCoeff(), 0.005 + 1e-9);
  EXPECT_EQ(exact.truth().world_p_torso_m, wire.truth().world_p_torso_m);  // same physics
}

TEST(ServerWorld, PushScenarioIsRefusedWithAClearError) {
  Sim sim;
  RunOptions o = short_options(0.1);
  o.threads = 1;
  try {
    run_scenario("push", sim.factory(), o);
    ADD_FAILURE() << "push ran on a server";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("cannot push"), std::string::npos) << e.what();
  }
}
