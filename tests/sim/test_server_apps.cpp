// The two binaries over TCP, as a user runs them: strider-sim in sync mode on ephemeral ports,
// strider-agent (unchanged) connecting to it, and the test watching through the monitor port
// like any monitor written for rcssserver3d. The agent must stand for 10 s of game time: torso
// above kMinTorsoHeight_m and upright (torso up axis z above kMinUpZ). And it walks: forward with
// --walk, sideways when steered over UDP, with the torso's displacement measured by the monitor.

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <string>

#include "child_process.hpp"
#include "loopback_udp.hpp"
#include "strider_test_paths.hpp"
#include "test_server_support.hpp"

namespace {

using server_test::Monitor;
using strider::testing::ChildProcess;
using strider::testing::send_loopback_datagram;

constexpr double kMinTorsoHeight_m = 0.28;  // standing: 0.384 m; a fallen NAO's torso: < 0.15 m
constexpr double kMinUpZ = 0.9;             // torso tilted less than 25.8 deg
constexpr double kHold_s = 10.0;

struct Ports {
  std::uint16_t agent = 0;
  std::uint16_t monitor = 0;
};

// Starts strider-sim on ephemeral ports and reads them from its first line.
Ports start_sim(ChildProcess& sim) {
  const auto line = sim.read_line(60.0);
  if (!line) throw std::runtime_error("strider-sim printed nothing");
  unsigned agent = 0;
  unsigned monitor = 0;
  if (std::sscanf(line->c_str(), "strider-sim: agent port %u, monitor port %u", &agent, &monitor) != 2)
    throw std::runtime_error("unexpected first line: " + *line);
  return {static_cast<std::uint16_t>(agent), static_cast<std::uint16_t>(monitor)};
}

std::vector<std::string> sim_command() {
  return {STRIDER_SIM_BIN, "--sync", "--agent-port", "0", "--server-port", "0", "--no-noise"};
}

std::vector<std::string> agent_command(const Ports& ports, int unum, const std::vector<std::string>& extra = {}) {
  std::vector<std::string> c{STRIDER_AGENT_BIN, "--sync", "--host", "127.0.0.1", "--port", std::to_string(ports.agent),
                             "--team", "Strider", "--unum", std::to_string(unum), "--type", "0",
                             "--config", (strider::testing::source_dir() / "config/agent.yaml").string()};
  c.insert(c.end(), extra.begin(), extra.end());
  return c;
}

// Reads monitor messages until `count` robots are on the field with their numbers.
void wait_for_robots(Monitor& monitor, std::size_t count) {
  for (int i = 0; i < 5000; ++i) {
    monitor.next();
    const auto robots = monitor.robots();
    if (robots.size() == count &&
        std::all_of(robots.begin(), robots.end(), [](const auto& r) { return r.unum.has_value(); }))
      return;
  }
  throw std::runtime_error("robots did not appear");
}

// Follows the game for hold_s of game time; every robot must stay up. Returns wall seconds.
double hold(Monitor& monitor, double hold_s, std::size_t robots_expected, const std::function<void(double)>& at_time = {}) {
  const double t0 = monitor.game_time_s();
  const auto wall0 = std::chrono::steady_clock::now();
  double lowest_m = 1.0;
  double least_up = 1.0;
  while (monitor.game_time_s() < t0 + hold_s) {
    monitor.next();
    if (at_time) at_time(monitor.game_time_s() - t0);
    const auto robots = monitor.robots();
    EXPECT_EQ(robots.size(), robots_expected) << "at t = " << monitor.game_time_s();
    for (const auto& r : robots) {
      lowest_m = std::min(lowest_m, static_cast<double>(r.world_T_torso(2, 3)));
      least_up = std::min(least_up, static_cast<double>(r.world_T_torso(2, 2)));
    }
    if (lowest_m < kMinTorsoHeight_m || least_up < kMinUpZ) break;
  }
  EXPECT_GE(lowest_m, kMinTorsoHeight_m);
  EXPECT_GE(least_up, kMinUpZ);
  std::printf("held %.1f s: lowest torso %.4f m, least up-z %.4f\n", hold_s, lowest_m, least_up);
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
}

// The torso's position on the field (x, y), from the monitor's scene.
Eigen::Vector2d torso_xy(const Monitor& monitor) {
  const auto robots = monitor.robots();
  if (robots.size() != 1) throw std::runtime_error("expected one robot");
  return {robots[0].world_T_torso(0, 3), robots[0].world_T_torso(1, 3)};
}

void killsim(Monitor& monitor, ChildProcess& sim) {
  monitor.send("(killsim)");
  EXPECT_EQ(sim.wait_exit(20.0), 0);
}

TEST(SimAndAgentOverTcp, AgentStandsFor10sInSyncMode) {
  // Until the agent answered only the newest of the server's first perceptions (its first cycles
  // do not wait; agent.server.sync_catch_up_s), it could stay a cycle behind the server for the
  // whole run: the robot then bobbed from the end of the walk's start-up on, 2 of 30 runs dipped
  // below 0.28 m and 11 of 25 fell when followed to the end. With the catch-up 100 of 100 runs
  // (Release, these three tests) held the same lowest torso, 0.3232 m.
  ChildProcess sim(sim_command());
  const Ports ports = start_sim(sim);
  Monitor monitor(ports.monitor);
  ChildProcess agent(agent_command(ports, 1));
  wait_for_robots(monitor, 1);
  monitor.send("(playMode PlayOn)");
  const double wall_s = hold(monitor, kHold_s, 1);
  std::printf("sync mode over TCP with strider-agent: %.0f cycles/s\n", kHold_s / 0.02 / wall_s);
  EXPECT_TRUE(sim.running());
  killsim(monitor, sim);
  EXPECT_TRUE(agent.wait_exit(20.0).has_value());  // the agent sees the server go and ends
}

TEST(SimAndAgentOverTcp, TwoAgentsAtOnceAndAKilledOneDoesNotStopTheServer) {
  ChildProcess sim(sim_command());
  const Ports ports = start_sim(sim);
  Monitor monitor(ports.monitor);
  ChildProcess first(agent_command(ports, 1));
  // Every robot is built at (0, -1, 1.5) and stays there until its init is realised, a few
  // cycles later (as on rcssserver3d): two robots created in the same cycles meet there. So
  // the second agent comes once the first robot has its number, as scripts/start.sh spaces them.
  wait_for_robots(monitor, 1);
  ChildProcess second(agent_command(ports, 2));
  wait_for_robots(monitor, 2);
  monitor.send("(playMode PlayOn)");
  hold(monitor, 2.0, 2);

  // SIGKILL the second agent: its robot goes, the server and the first agent go on.
  second.signal(SIGKILL);
  EXPECT_EQ(second.wait_exit(10.0), 128 + SIGKILL);
  for (int i = 0; i < 2000 && monitor.robots().size() != 1; ++i) monitor.next();
  ASSERT_EQ(monitor.robots().size(), 1u);
  EXPECT_EQ(monitor.robots()[0].unum, 1);
  hold(monitor, 2.0, 1);
  EXPECT_TRUE(sim.running());
  killsim(monitor, sim);
  EXPECT_TRUE(first.wait_exit(20.0).has_value());
}

// --walk 0.5 0 0 (half the default walk's fastest: X = 0.041 m per 0.107 s step, 0.39 m/s): the
// agent stands in BeforeKickOff and walks once the play mode is PlayOn. Over 8 s, less the
// Initialize phase and the command filter's ramp (0.4 s + 0.3 s), the command asks 2.8 m; the
// walk makes about 83 % of its commanded speed (measured here: 2.34 m). The test asks for
// 1.8-2.8 m straight ahead (|dy| < 0.3 m) without falling: a walk that stops in an emergency
// after its first steps fails it.
TEST(SimAndAgentOverTcp, AgentWalksForwardWithTheWalkFlag) {
  // (Before the sync catch-up 1 of 20 runs failed; with it 0 of 100.)
  constexpr double kWalk_s = 8.0;
  ChildProcess sim(sim_command());
  const Ports ports = start_sim(sim);
  Monitor monitor(ports.monitor);
  ChildProcess agent(agent_command(ports, 1, {"--walk", "0.5", "0", "0"}));
  wait_for_robots(monitor, 1);
  // BeforeKickOff (the game clock stands still, so count monitor messages, one per cycle):
  // beamed; the engine crouches from the spawn posture (straight legs) and settles.
  for (int i = 0; i < 250; ++i) monitor.next();
  const Eigen::Vector2d before_xy = torso_xy(monitor);
  for (int i = 0; i < 50; ++i) monitor.next();
  EXPECT_LT((torso_xy(monitor) - before_xy).norm(), 0.03) << "it must stand before the kick-off";
  const Eigen::Vector2d start = torso_xy(monitor);
  monitor.send("(playMode PlayOn)");
  const double wall_s = hold(monitor, kWalk_s, 1);
  const Eigen::Vector2d moved = torso_xy(monitor) - start;
  std::printf("walked dx %.3f m, dy %.3f m in %.1f s of game time (%.1f s wall)\n", moved.x(), moved.y(), kWalk_s, wall_s);
  // VX 0.5 of the default walk plans 0.0535 m per 0.12 s step (3.6 m in 8 s); the walk realises
  // about 0.8 of it after its start.
  EXPECT_GT(moved.x(), 2.2);
  EXPECT_LT(moved.x(), 3.6);
  EXPECT_LT(std::abs(moved.y()), 0.3);
  agent.signal(SIGTERM);  // finishes the cycle and exits 0
  EXPECT_EQ(agent.wait_exit(20.0), 0);
  killsim(monitor, sim);
}

// Steered over UDP: standing in PlayOn without a command; "walk 0 1 0" (VY = 1: Y = 0.05 m, the
// largest step width, per two 0.107 s steps, 0.23 m/s to the left), then "stop": the walk finishes
// its step and stands. The server runs in sync mode as fast as the agent answers, and this test
// reads the monitor stream behind it, so a datagram lands at no fixed game time: the test waits
// for outcomes rather than timing them. Expected: 0.2 m to the left within 10 s of game time
// (+y: the robot faces +x) with little forward drift; after "stop", within 10 s, a 1.5 s window
// in which the torso moves less than 3 cm; no fall throughout.
TEST(SimAndAgentOverTcp, AgentSteeredOverUdpWalksSidewaysThenStands) {
  // (Before the sync catch-up 1 of 20 runs failed; with it 0 of 100.)
  ChildProcess sim(sim_command());
  const Ports ports = start_sim(sim);
  Monitor monitor(ports.monitor);
  ChildProcess agent(agent_command(ports, 1, {"--steer-port", "0"}));
  const auto line = agent.read_line(60.0);
  ASSERT_TRUE(line.has_value());
  unsigned steer_port = 0;
  ASSERT_EQ(std::sscanf(line->c_str(), "strider-agent: steering on udp 127.0.0.1:%u", &steer_port), 1) << *line;
  wait_for_robots(monitor, 1);
  // BeforeKickOff first (its clock stands still: count monitor messages, one per cycle), so that
  // the agent's beam (allowed only then) has placed it facing +x before the kick-off.
  for (int i = 0; i < 100; ++i) monitor.next();
  monitor.send("(playMode PlayOn)");
  hold(monitor, 1.0, 1);
  const Eigen::Vector2d start = torso_xy(monitor);
  hold(monitor, 0.5, 1);
  EXPECT_LT((torso_xy(monitor) - start).norm(), 0.03) << "no command yet: it must stand";
  send_loopback_datagram(static_cast<std::uint16_t>(steer_port), "walk 0 1 0");
  const double t_walk = monitor.game_time_s();
  while (torso_xy(monitor).y() - start.y() < 0.2 && monitor.game_time_s() < t_walk + 10.0) hold(monitor, 0.1, 1);
  const Eigen::Vector2d moved = torso_xy(monitor) - start;
  std::printf("steered: dx %.3f m, dy %.3f m after %.1f s of game time\n", moved.x(), moved.y(),
              monitor.game_time_s() - t_walk);
  EXPECT_GE(moved.y(), 0.2);
  EXPECT_LT(std::abs(moved.x()), 0.15);
  send_loopback_datagram(static_cast<std::uint16_t>(steer_port), "stop");
  const double t_stop = monitor.game_time_s();
  double motion_m = 1.0;
  while (motion_m >= 0.03 && monitor.game_time_s() < t_stop + 10.0) {
    const Eigen::Vector2d before = torso_xy(monitor);
    hold(monitor, 1.5, 1);
    motion_m = (torso_xy(monitor) - before).norm();
  }
  std::printf("stop: %.3f m of motion over 1.5 s, %.1f s after the stop\n", motion_m, monitor.game_time_s() - t_stop);
  EXPECT_LT(motion_m, 0.03) << "stop: it must stand";
  agent.signal(SIGINT);
  EXPECT_EQ(agent.wait_exit(20.0), 0);
  killsim(monitor, sim);
}

TEST(SimAndAgentOverTcp, SigtermEndsTheServerCleanly) {
  ChildProcess sim(sim_command());
  start_sim(sim);
  sim.signal(SIGTERM);
  EXPECT_EQ(sim.wait_exit(10.0), 0);
}

}  // namespace
