// strider::sim::Server over TCP (ephemeral ports, loopback): the agent handshake, trainer
// commands placing the robot where asked (read back through the monitor port, as a monitor
// written for the real server reads it), kill, killsim.

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <thread>

#include "strider/net/net_error.hpp"
#include "strider/sim/server.hpp"
#include "strider_test_paths.hpp"
#include "test_server_support.hpp"

namespace {

using namespace strider;
using server_test::Monitor;
using server_test::rotation_angle_deg;
using server_test::rotation_of;

constexpr double kPositionTolerance_m = 0.001;
constexpr double kAngleTolerance_deg = 0.1;

sim::ServerOptions sync_options() {
  sim::ServerOptions o;
  o.agent_port = 0;
  o.monitor_port = 0;
  o.mode = sim::StepMode::Sync;
  o.robot_model_path = strider::testing::source_dir() / "config/robots/nao.yaml";
  o.world.beam_noise = false;
  o.world.vision_noise = false;
  o.agent_timeout_s = 20.0;
  return o;
}

// The server on its own thread for the life of the fixture.
class RunningServer {
 public:
  explicit RunningServer(const sim::ServerOptions& o)
      : server_(o), thread_([this] {
          reason_ = server_.run(stop_);
          done_.store(true);
        }) {}
  ~RunningServer() { stop(); }
  sim::StopReason stop() {
    stop_.store(true);
    if (thread_.joinable()) thread_.join();
    return reason_;
  }
  sim::Server& server() { return server_; }

 private:
  sim::Server server_;
  std::atomic<bool> stop_{false};
  std::atomic<bool> done_{false};
  sim::StopReason reason_ = sim::StopReason::Stopped;
  std::thread thread_;
};

// A scripted agent: scene, init, then one (syn) per perception.
class Agent {
 public:
  // A robot's first perception comes with the third step after its scene (as on rcssserver3d),
  // and with another agent on the server those steps wait for that one's answers: `pacer`
  // answers its cycles meanwhile.
  Agent(std::uint16_t port, int robot_type, int unum, std::string_view team, Agent* pacer = nullptr)
      : conn_("127.0.0.1", port, net::ConnectionOptions{.read_timeout_s = 20.0}) {
    conn_.send("(scene rsg/agent/nao/nao_hetero.rsg " + std::to_string(robot_type) + ")");
    for (int i = 0; pacer != nullptr && i < 50 && first_.empty(); ++i) {
      try {
        first_ = std::string(conn_.receive(0.05));
      } catch (const net::NetError& e) {
        if (e.kind() != net::NetErrorKind::Timeout) throw;
        pacer->cycle();
      }
    }
    if (first_.empty()) first_ = std::string(conn_.receive());
    conn_.send("(init (unum " + std::to_string(unum) + ")(teamname " + std::string(team) + "))(syn)");
  }
  // Receives a perception and answers it.
  std::string cycle(std::string_view answer = "(syn)") {
    std::string p(conn_.receive());
    conn_.send(answer);
    return p;
  }
  const std::string& first_perception() const { return first_; }
  net::Connection& connection() { return conn_; }

 private:
  net::Connection conn_;
  std::string first_;
};

// One agent cycle, then the monitor message of that step.
void lockstep(Agent& agent, Monitor& monitor, int cycles) {
  for (int i = 0; i < cycles; ++i) {
    agent.cycle();
    monitor.next();
  }
}

// Sends trainer commands with (reqfullstate) and returns once the full state has arrived.
void command_and_read_back(Agent& agent, Monitor& monitor, const std::string& commands) {
  monitor.send(commands + "(reqfullstate)");
  for (int i = 0; i < 50; ++i) {
    agent.cycle();
    if (monitor.next()) return;
  }
  FAIL() << "no full state after " << commands;
}

// The (time (now T)) of a perception.
double sim_time_s(const std::string& perception) {
  const auto p = perception.find("(now ");
  if (p == std::string::npos) throw std::runtime_error("no time in perception");
  return std::stod(perception.substr(p + 5));
}

Eigen::Vector3d position_of(const Eigen::Matrix4f& slt) { return slt.topRightCorner<3, 1>().cast<double>(); }

Eigen::Matrix3d yaw_simspark(double deg) {
  // The trainer's angle turns SimSpark's body frame (y forward) about +z.
  return Eigen::AngleAxisd(deg * M_PI / 180.0, Eigen::Vector3d::UnitZ()).toRotationMatrix();
}

TEST(Server, AgentHandshakeAndStartSlot) {
  RunningServer s(sync_options());
  Monitor monitor(s.server().monitor_port());
  EXPECT_TRUE(monitor.robots().empty());
  Agent agent(s.server().agent_port(), 0, 0, "Strider");
  // The first perception comes at once, before any (init).
  EXPECT_NE(agent.first_perception().find("(time (now"), std::string::npos);
  EXPECT_NE(agent.first_perception().find("(HJ (n hj1)"), std::string::npos);
  // The next GS carries (unum N) (team left) once.
  int unum_messages = 0;
  for (int i = 0; i < 30; ++i)
    if (agent.cycle().find("(unum 1) (team left)") != std::string::npos) ++unum_messages;
  EXPECT_EQ(unum_messages, 1);
  monitor.until_full_state();  // robot created and initialised: the scene was resent
  for (int i = 0; i < 40; ++i) lockstep(agent, monitor, 1);
  const auto robots = monitor.robots();
  ASSERT_EQ(robots.size(), 1u);
  EXPECT_EQ(robots[0].unum, 1);
  EXPECT_EQ(robots[0].team, "matLeft");
  EXPECT_EQ(monitor.scene().header.at("team_left").at(0), "Strider");
  // Start slot k = 0 of the left team: (-14.2, 9.2), facing +x (SimSpark body +y = world +x).
  const Eigen::Matrix4f& t = robots[0].world_T_torso;
  EXPECT_NEAR(t(0, 3), -14.2, 0.01);
  EXPECT_NEAR(t(1, 3), 9.2, 0.01);
  EXPECT_NEAR(t(0, 1), 1.0, 0.01);
}

TEST(Server, TrainerCommandsPlaceTheRobotWhereAsked) {
  RunningServer s(sync_options());
  Monitor monitor(s.server().monitor_port());
  Agent agent(s.server().agent_port(), 0, 1, "Strider");
  lockstep(agent, monitor, 60);  // settle on the feet after init
  command_and_read_back(agent, monitor, "");
  const Eigen::Matrix4f start = monitor.robots().at(0).world_T_torso;
  const double stand_z = start(2, 3);
  EXPECT_GT(stand_z, 0.35);

  // (pos x y z): rigid move, orientation kept.
  command_and_read_back(agent, monitor, "(agent (unum 1) (team Left) (pos 2.5 -3 " + std::to_string(stand_z) + "))");
  Eigen::Matrix4f t = monitor.robots().at(0).world_T_torso;
  EXPECT_LT((position_of(t) - Eigen::Vector3d(2.5, -3, stand_z)).norm(), kPositionTolerance_m) << position_of(t).transpose();
  EXPECT_LT(rotation_angle_deg(rotation_of(t), rotation_of(start)), kAngleTolerance_deg);

  // (move x y z ang): upright with the trainer's yaw; 0 faces +y, -90 faces +x.
  for (const double ang : {0.0, -90.0, 90.0, 180.0, 30.0}) {
    command_and_read_back(agent, monitor,
                          "(agent (unum 1) (team Left) (move -1 4 " + std::to_string(stand_z) + " " + std::to_string(ang) + "))");
    t = monitor.robots().at(0).world_T_torso;
    EXPECT_LT((position_of(t) - Eigen::Vector3d(-1, 4, stand_z)).norm(), kPositionTolerance_m) << "ang " << ang;
    EXPECT_LT(rotation_angle_deg(rotation_of(t), yaw_simspark(ang)), kAngleTolerance_deg) << "ang " << ang;
    const Eigen::Vector3d forward = t.block<3, 1>(0, 1).cast<double>();  // body +y: (m4, m5, m6)
    if (ang == 0.0) {
      EXPECT_GT(forward.y(), 0.999);
    } else if (ang == -90.0) {
      EXPECT_GT(forward.x(), 0.999);
    }
  }

  // Ball, play mode, game time and score reach the monitor header and scene.
  command_and_read_back(agent, monitor, "(ball (pos 3 1 0.042))(playMode PlayOn)(score (left 2) (right 1))");
  EXPECT_EQ(monitor.scene().header.at("play_mode").at(0), "3");
  EXPECT_EQ(monitor.scene().header.at("score_left").at(0), "2");
  EXPECT_EQ(monitor.scene().header.at("score_right").at(0), "1");
  bool ball_found = false;
  for (const auto& n : monitor.scene().roots)
    for (const auto& c : n.children)
      if (c.load == "models/soccerball.obj") {
        ball_found = true;
        EXPECT_NEAR((*n.slt)(0, 3), 3.0, kPositionTolerance_m);
        EXPECT_NEAR((*n.slt)(1, 3), 1.0, kPositionTolerance_m);
      }
  EXPECT_TRUE(ball_found);
  lockstep(agent, monitor, 50);
  EXPECT_GT(monitor.game_time_s(), 0.9);  // game time runs in PlayOn
  command_and_read_back(agent, monitor, "(time 0)(playMode BeforeKickOff)");
  EXPECT_LT(monitor.game_time_s(), 0.05);
  monitor.send("(nonsense 1)(agent (unum 9) (team Left) (pos 0 0 1))");
  lockstep(agent, monitor, 5);
  s.stop();
  EXPECT_EQ(s.server().stats().trainer.unknown_commands, 1u);
  EXPECT_EQ(s.server().stats().trainer.unknown_agents, 1u);
}

TEST(Server, BeamRotZeroFacesPlusX) {
  RunningServer s(sync_options());
  Monitor monitor(s.server().monitor_port());
  Agent agent(s.server().agent_port(), 0, 1, "Strider");
  lockstep(agent, monitor, 10);
  for (const double rot : {0.0, 90.0, -45.0}) {
    const std::string beam = "(beam -5 2 " + std::to_string(rot) + ")(syn)";
    for (int i = 0; i < 3; ++i) {
      agent.cycle(beam);
      monitor.next();
    }
    lockstep(agent, monitor, 30);
    command_and_read_back(agent, monitor, "");
    const Eigen::Matrix4f t = monitor.robots().at(0).world_T_torso;
    EXPECT_NEAR(t(0, 3), -5.0, 0.01) << "rot " << rot;
    EXPECT_NEAR(t(1, 3), 2.0, 0.01) << "rot " << rot;
    // Heading rot (from +x) = trainer angle rot - 90.
    EXPECT_LT(rotation_angle_deg(rotation_of(t), yaw_simspark(rot - 90.0)), 0.5) << "rot " << rot;
  }
}

TEST(Server, KilledOrDisconnectedAgentLosesItsRobotAndTheServerGoesOn) {
  RunningServer s(sync_options());
  Monitor monitor(s.server().monitor_port());
  Agent a(s.server().agent_port(), 0, 1, "Strider");
  Agent b(s.server().agent_port(), 2, 2, "Strider", &a);
  for (int i = 0; i < 20; ++i) {
    a.cycle();
    b.cycle();
  }
  // The trainer kills robot 2: its connection closes, the other robot goes on.
  monitor.send("(kill (unum 2) (team Left))(reqfullstate)");
  bool closed = false;
  for (int i = 0; i < 50 && !closed; ++i) {
    try {
      b.cycle();
    } catch (const net::NetError&) {
      closed = true;
    }
    a.cycle();
  }
  EXPECT_TRUE(closed);
  monitor.catch_up();
  ASSERT_EQ(monitor.robots().size(), 1u);
  EXPECT_EQ(monitor.robots()[0].unum, 1);

  // A third agent connects and goes away without a word: its robot is removed, nothing stops.
  {
    Agent c(s.server().agent_port(), 4, 3, "Strider", &a);
    for (int i = 0; i < 10; ++i) {
      a.cycle();
      c.cycle();
    }
  }
  const double before_s = sim_time_s(a.cycle());
  for (int i = 0; i < 20; ++i) a.cycle();
  EXPECT_NEAR(sim_time_s(a.cycle()) - before_s, 21 * 0.02, 1e-6);
  monitor.catch_up();
  EXPECT_EQ(monitor.robots().size(), 1u);
  s.stop();
  EXPECT_EQ(s.server().stats().agents_dropped, 2u);
  EXPECT_EQ(s.server().world().robot_count(), 1u);
}

TEST(Server, KillSimEndsTheServer) {
  sim::ServerOptions o = sync_options();
  sim::Server server(o);
  std::atomic<bool> stop{false};
  std::atomic<bool> done{false};
  sim::StopReason reason = sim::StopReason::Stopped;
  std::thread t([&] {
    reason = server.run(stop);
    done.store(true);
  });
  {
    Monitor monitor(server.monitor_port());
    monitor.send("(killsim)");
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(5);
    while (!done.load() && std::chrono::steady_clock::now() < deadline)
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  EXPECT_TRUE(done.load());
  if (!done.load()) stop.store(true);
  t.join();
  EXPECT_EQ(reason, sim::StopReason::KillSim);
}

TEST(Server, RealTimeModeStepsAt50HzWithoutAgents) {
  sim::ServerOptions o = sync_options();
  o.mode = sim::StepMode::RealTime;
  RunningServer s(o);
  Monitor monitor(s.server().monitor_port());
  const auto start = std::chrono::steady_clock::now();
  for (int i = 0; i < 25; ++i) monitor.next();
  const double elapsed_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  // 25 updates at 50 Hz: 0.5 s.
  EXPECT_NEAR(elapsed_s, 0.5, 0.1);
}

TEST(Server, MonitorEverySecondCycleLikeTheServer) {
  sim::ServerOptions o = sync_options();
  o.mode = sim::StepMode::RealTime;
  o.monitor_interval_cycles = 2;
  RunningServer s(o);
  Monitor monitor(s.server().monitor_port());
  monitor.send("(playMode PlayOn)");
  for (int i = 0; i < 3; ++i) monitor.next();  // the command takes effect
  double last_s = monitor.game_time_s();
  for (int i = 0; i < 10; ++i) {
    monitor.next();
    // Game time runs 0.02 s a cycle; one update every second cycle: 0.04 s apart.
    EXPECT_NEAR(monitor.game_time_s() - last_s, 0.04, 1e-4);
    last_s = monitor.game_time_s();
  }
}

}  // namespace
