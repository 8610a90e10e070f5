// strider-agent on the league's server (rcssserver3d-sync), as scripts/start.sh starts a team:
// a full team of 11 gets every number and beams to its formation (the server fields at most 7
// robots of one type per team: agent.robot_types gives unums 2-5 types 2 and 4), and an agent
// the server refuses (an 8th robot of type 0) ends with the reason on one line and exit 1; each
// residual policy that ships in params/policy/ walks 10 m on the default walk without a fall; the
// RoboViz drawings (--roboviz) arrive every cycle and put the robot where the monitor sees it; a
// playing team (--play) takes its kick-off and dribbles the ball towards the opponent goal.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "../../sim/test_server_support.hpp"
#include "child_process.hpp"
#include "loopback_udp.hpp"
#include "roboviz_reader.hpp"
#include "real_server.hpp"
#include "strider/agent/agent_config.hpp"
#include "strider/common/params.hpp"
#include "strider_test_paths.hpp"

namespace {

namespace fs = std::filesystem;
using strider::testing::ChildProcess;
using strider::testing::RealServer;

fs::path source(const std::string& rel) { return strider::testing::source_dir() / rel; }

std::unique_ptr<ChildProcess> start_agent(std::uint16_t port, const std::string& team, int unum,
                                          const std::vector<std::string>& extra, const fs::path& dir) {
  fs::create_directories(dir);
  std::vector<std::string> args{STRIDER_AGENT_BIN, "--sync", "--host", "127.0.0.1", "--port", std::to_string(port),
                                "--team", team, "--unum", std::to_string(unum),
                                "--config", source("config/agent.yaml").string(), "--params", source("params").string()};
  args.insert(args.end(), extra.begin(), extra.end());
  return std::make_unique<ChildProcess>(args, dir);
}

// Reads monitor messages (the server blocks on a monitor that does not read) until `done`.
template <class Done>
bool follow(server_test::Monitor& monitor, Done&& done, int max_messages) {
  for (int i = 0; i < max_messages; ++i) {
    monitor.next();
    if (done()) return true;
  }
  return false;
}

std::size_t numbered(const server_test::Monitor& monitor, const std::string& side) {
  std::size_t n = 0;
  for (const auto& r : monitor.robots()) n += r.unum.has_value() && r.team == side;
  return n;
}

}  // namespace

TEST(AgentOnRcssserver3d, AFullTeamIsElevenPlayersAndARefusedRobotEndsTheAgent) {
  STRIDER_REQUIRE_REAL_SERVER();
  const fs::path dir = fs::temp_directory_path() / ("strider_full_team_" + std::to_string(::getpid()));
  RealServer server(RealServer::Mode::Sync, dir / "server");
  server_test::Monitor monitor(server.monitor_port());
  const auto config = strider::params::load<strider::agent::AgentConfig>(source("config/agent.yaml"));

  std::vector<std::unique_ptr<ChildProcess>> team;
  for (int unum = 1; unum <= 11; ++unum) {
    team.push_back(start_agent(server.agent_port(), "Strider", unum, {}, dir / ("agent" + std::to_string(unum))));
    // One at a time, as scripts/start.sh spaces them: every robot is built at the same place.
    ASSERT_TRUE(follow(monitor, [&] { return numbered(monitor, "matLeft") == static_cast<std::size_t>(unum); }, 20000))
        << "player " << unum << " got no number: " << team.back()->err();
  }
  // 2 s of BeforeKickOff: every player has beamed to its formation pose and stands.
  for (int i = 0; i < 100; ++i) monitor.next();
  monitor.send("(reqfullstate)");
  for (int i = 0; i < 3; ++i) monitor.next();
  const auto robots = monitor.robots();
  ASSERT_EQ(numbered(monitor, "matLeft"), 11u);
  std::vector<bool> seen(12, false);
  for (const auto& r : robots) {
    ASSERT_TRUE(r.unum.has_value());
    const int u = *r.unum;
    ASSERT_GE(u, 1);
    ASSERT_LE(u, 11);
    seen[static_cast<std::size_t>(u)] = true;
    const auto k = static_cast<std::size_t>(u - 1);
    EXPECT_NEAR(r.world_T_torso(0, 3), config.start.x_m[k], 0.1) << "player " << u;
    EXPECT_NEAR(r.world_T_torso(1, 3), config.start.y_m[k], 0.1) << "player " << u;
    EXPECT_GT(r.world_T_torso(2, 3), 0.28) << "player " << u << " is not standing";
    // The mesh names the type: agent.robot_types.
    EXPECT_EQ(r.mesh, "models/naobody" + std::to_string(static_cast<int>(config.robot_types[k])) + ".obj");
  }
  for (int u = 1; u <= 11; ++u) EXPECT_TRUE(seen[static_cast<std::size_t>(u)]) << u;

  // Another team of type-0 robots: seven are players, the eighth is refused by the server
  // ("cannot insert robot of type 0"), and its agent says so and exits 1.
  std::vector<std::unique_ptr<ChildProcess>> other;
  for (int unum = 1; unum <= 7; ++unum) {
    other.push_back(start_agent(server.agent_port(), "Other", unum, {"--type", "0"}, dir / ("other" + std::to_string(unum))));
    ASSERT_TRUE(follow(monitor, [&] { return numbered(monitor, "matRight") == static_cast<std::size_t>(unum); }, 20000))
        << other.back()->err();
  }
  auto eighth = start_agent(server.agent_port(), "Other", 8, {"--type", "0"}, dir / "other8");
  follow(monitor, [&] { return !eighth->running(); }, 40000);
  const auto status = eighth->wait_exit(10.0);
  ASSERT_TRUE(status.has_value()) << "the refused agent did not end";
  EXPECT_EQ(*status, 1);
  const std::string err = eighth->err();
  EXPECT_NE(err.find("gave the robot no player number"), std::string::npos) << err;
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
  EXPECT_NE(server.log().find("cannot insert robot of type 0"), std::string::npos);
  EXPECT_EQ(numbered(monitor, "matRight"), 7u);
  EXPECT_TRUE(server.running());
}

TEST(AgentOnRcssserver3d, EachShippedPolicyWalksTenMetresOnTheDefaultWalk) {
  STRIDER_REQUIRE_REAL_SERVER();
  std::vector<fs::path> policies;
  for (const auto& e : fs::directory_iterator(source("params/policy")))
    if (e.path().extension() == ".policy" && e.path().stem() != "zero") policies.push_back(e.path());
  std::sort(policies.begin(), policies.end());
  ASSERT_FALSE(policies.empty());
  for (const fs::path& policy : policies) {
    SCOPED_TRACE(policy.filename().string());
    const fs::path dir = fs::temp_directory_path() /
                         ("strider_policy_walk_" + std::to_string(::getpid()) + "_" + policy.stem().string());
    RealServer server(RealServer::Mode::Sync, dir / "server");
    server_test::Monitor monitor(server.monitor_port());
    auto agent = start_agent(server.agent_port(), "Strider", 1,
                             {"--policy", policy.string(), "--walk", "1", "0", "0"}, dir / "agent");
    ASSERT_TRUE(follow(monitor, [&] { return numbered(monitor, "matLeft") == 1u; }, 20000)) << agent->err();
    for (int i = 0; i < 150; ++i) monitor.next();  // beamed, standing (3 s, as scripts/walk_on_server.py)
    monitor.send("(playMode PlayOn)");
    monitor.next();
    const auto torso = [&] { return monitor.robots().at(0).world_T_torso.block<3, 1>(0, 3).cast<double>().eval(); };
    const Eigen::Vector3d start = torso();
    const double t0 = monitor.game_time_s();
    double lowest = start.z();
    // 10 m at the walk's 0.6 m/s takes about 17 s: 30 s of game time is ample.
    const bool reached = follow(monitor, [&] {
      const Eigen::Vector3d p = torso();
      lowest = std::min(lowest, p.z());
      return p.x() - start.x() >= 10.0 || p.z() < 0.25 || monitor.game_time_s() - t0 > 30.0;
    }, 200000) && torso().x() - start.x() >= 10.0;
    std::printf("%s: %.2f m forward in %.2f s, %.2f m to the side, lowest torso %.3f m\n", policy.filename().c_str(),
                torso().x() - start.x(), monitor.game_time_s() - t0, torso().y() - start.y(), lowest);
    EXPECT_TRUE(reached) << "after " << monitor.game_time_s() - t0 << " s at x " << torso().x() << ": " << agent->err();
    EXPECT_GT(lowest, 0.25) << "it fell";
    EXPECT_LT(std::abs(torso().y() - start.y()), 2.0) << "lateral drift";
    EXPECT_TRUE(agent->running()) << agent->err();
  }
}

TEST(AgentOnRcssserver3d, RobovizDrawingsArriveEveryCycleWithThePoseWhereTheMonitorSeesIt) {
  STRIDER_REQUIRE_REAL_SERVER();
  const fs::path dir = fs::temp_directory_path() / ("strider_roboviz_" + std::to_string(::getpid()));
  RealServer server(RealServer::Mode::Sync, dir / "server");
  server_test::Monitor monitor(server.monitor_port());
  const strider::testing::LoopbackReceiver roboviz;
  auto agent = start_agent(server.agent_port(), "Strider", 1,
                           {"--roboviz", "127.0.0.1:" + std::to_string(roboviz.port()), "--walk", "0.5", "0", "0"},
                           dir / "agent");
  ASSERT_TRUE(follow(monitor, [&] { return numbered(monitor, "matLeft") == 1u; }, 20000)) << agent->err();
  for (int i = 0; i < 100; ++i) monitor.next();
  monitor.send("(playMode PlayOn)");
  // 4 s of walking, the frames read as they come. The monitor's messages queue up in its socket
  // (a slow reader, as under the sanitizers, sees the server seconds late) while the drawings are
  // the newest cycle's: so the drawn poses are held against the path the monitor shows, every
  // 0.5 s of it, not frame against message.
  int frames = 0;
  std::vector<strider::testing::DrawCommand> frame, last;
  std::vector<Eigen::Vector2d> drawn;
  const auto drain = [&] {
    while (const auto d = roboviz.receive(0))
      for (const auto& c : strider::testing::read_draw_commands(*d)) {
        frame.push_back(c);
        if (c.kind == 1 && c.shape == 0 && c.group == "strider.L1.world" && c.numbers[2] == 0.15)
          drawn.emplace_back(c.numbers[0], c.numbers[1]);  // the pose circle
        if (c.kind == 0 && c.group == "strider.L1.skill") {
          ++frames;
          last = frame;
          frame.clear();
        }
      }
  };
  const auto torso = [&] { return monitor.robots().at(0).world_T_torso.block<2, 1>(0, 3).cast<double>().eval(); };
  std::vector<Eigen::Vector2d> path;
  const double t0 = monitor.game_time_s();
  double next_sample_s = t0;
  follow(monitor, [&] {
    drain();
    if (monitor.game_time_s() >= next_sample_s) {
      path.push_back(torso());
      next_sample_s += 0.5;
    }
    return monitor.game_time_s() - t0 > 4.0;
  }, 100000);
  for (int i = 0; i < 10; ++i) {  // the drawings of the monitor's last cycles, if still on their way
    monitor.next();
    drain();
  }
  // Every answered cycle since the agent was numbered: the settle and the walk, 5 s or more.
  EXPECT_GT(frames, 250);
  ASSERT_GE(path.size(), 8u);
  EXPECT_GT((path.back() - path.front()).norm(), 0.8) << "the robot walked";
  for (const Eigen::Vector2d& p : path) {
    double nearest = 1e9;
    for (const Eigen::Vector2d& q : drawn) nearest = std::min(nearest, (q - p).norm());
    EXPECT_LT(nearest, 0.1) << "no drawn pose near the monitor's torso at (" << p.x() << ", " << p.y() << ")";
  }
  const auto walk = std::count_if(last.begin(), last.end(), [](const auto& c) { return c.group == "strider.L1.walk"; });
  EXPECT_EQ(walk, 6);  // two soles, three points, the swap
  EXPECT_TRUE(agent->running()) << agent->err();
}

TEST(AgentOnRcssserver3d, APlayingTeamKicksOffCleanlyAndTakesTheBallTowardsTheGoal) {
  STRIDER_REQUIRE_REAL_SERVER();
  const fs::path dir = fs::temp_directory_path() / ("strider_play_" + std::to_string(::getpid()));
  RealServer server(RealServer::Mode::Sync, dir / "server");
  server_test::Monitor monitor(server.monitor_port());
  // The goalie and the two kick-off players: three robots, so the server applies the rule that
  // the kick-off's taker may not touch the ball again before another player has (a foul makes
  // it the opponent's free kick, play mode 16). The kick-off is kicked: one touch.
  std::vector<std::unique_ptr<ChildProcess>> team;
  for (const int unum : {1, 10, 11}) {
    team.push_back(start_agent(server.agent_port(), "Strider", unum, {"--play"}, dir / ("agent" + std::to_string(unum))));
    const std::size_t n = team.size();
    ASSERT_TRUE(follow(monitor, [&] { return numbered(monitor, "matLeft") == n; }, 20000)) << team.back()->err();
  }
  for (int i = 0; i < 150; ++i) monitor.next();  // beamed, standing
  monitor.send("(kickOff Left)");
  monitor.next();
  const double t0 = monitor.game_time_s();
  double furthest = 0.0, furthest_40s = 0.0;
  bool fouled = false;
  std::map<int, double> down_since;
  double longest_down = 0.0;
  int messages = 0;
  follow(monitor, [&] {
    if (++messages % 25 == 0) monitor.send("(reqfullstate)");  // the play mode, surely (updates may omit it)
    const double t = monitor.game_time_s();
    if (const auto b = monitor_client::find_ball(monitor.scene())) furthest = std::max(furthest, static_cast<double>(b->x()));
    if (t - t0 <= 40.0) furthest_40s = furthest;
    fouled |= monitor.scene().header.count("play_mode") && monitor.scene().header.at("play_mode").at(0) == "16";  // free_kick_right
    for (const auto& r : monitor.robots()) {
      if (!r.unum) continue;
      const bool down = r.world_T_torso(2, 2) < 0.5;  // z of the up axis
      if (down && !down_since.count(*r.unum)) down_since[*r.unum] = t;
      if (!down && down_since.count(*r.unum)) {
        longest_down = std::max(longest_down, t - down_since[*r.unum]);
        down_since.erase(*r.unum);
      }
    }
    return t - t0 > 60.0;
  }, 600000);
  std::printf("the ball reached x %.2f m in 40 s of play, %.2f m in 60 s; longest down %.1f s; the kick-off %s\n",
              furthest_40s, furthest, longest_down, fouled ? "became a free kick for the opponent" : "was clean");
  EXPECT_FALSE(fouled) << "the kick-off's taker touched the ball twice";
  EXPECT_GT(furthest, 10.0) << "the ball did not go towards the opponent goal";
  EXPECT_LT(longest_down, 15.0);
  for (auto& a : team) EXPECT_TRUE(a->running()) << a->err();
}
