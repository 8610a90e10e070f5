// The two binaries over TCP, as a user runs them: strider-sim in sync mode on ephemeral ports,
// strider-agent (unchanged) connecting to it, and the test watching through the monitor port
// like any monitor written for rcssserver3d. The agent must hold its posture for 10 s of game
// time: torso above kMinTorsoHeight_m and upright (torso up axis z above kMinUpZ).

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <functional>
#include <string>

#include "strider_test_paths.hpp"
#include "test_server_support.hpp"

namespace {

using server_test::Monitor;
using server_test::Process;

constexpr double kMinTorsoHeight_m = 0.28;  // standing: 0.384 m; a fallen NAO's torso: < 0.15 m
constexpr double kMinUpZ = 0.9;             // torso tilted less than 25.8 deg
constexpr double kHold_s = 10.0;

struct Ports {
  std::uint16_t agent = 0;
  std::uint16_t monitor = 0;
};

// Starts strider-sim on ephemeral ports and reads them from its first line.
Ports start_sim(Process& sim) {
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

std::vector<std::string> agent_command(const Ports& ports, int unum) {
  return {STRIDER_AGENT_BIN, "--sync", "--host", "127.0.0.1", "--port", std::to_string(ports.agent),
          "--team", "Strider", "--unum", std::to_string(unum), "--type", "0",
          "--config", (strider::testing::source_dir() / "config/agent.yaml").string()};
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

void killsim(Monitor& monitor, Process& sim) {
  monitor.send("(killsim)");
  EXPECT_EQ(sim.wait_exit(20.0), 0);
}

TEST(SimAndAgentOverTcp, AgentHoldsItsPostureFor10sInSyncMode) {
  Process sim(sim_command());
  const Ports ports = start_sim(sim);
  Monitor monitor(ports.monitor);
  Process agent(agent_command(ports, 1));
  wait_for_robots(monitor, 1);
  monitor.send("(playMode PlayOn)");
  const double wall_s = hold(monitor, kHold_s, 1);
  std::printf("sync mode over TCP with strider-agent: %.0f cycles/s\n", kHold_s / 0.02 / wall_s);
  EXPECT_TRUE(sim.running());
  killsim(monitor, sim);
  EXPECT_TRUE(agent.wait_exit(20.0).has_value());  // the agent sees the server go and ends
}

TEST(SimAndAgentOverTcp, TwoAgentsAtOnceAndAKilledOneDoesNotStopTheServer) {
  Process sim(sim_command());
  const Ports ports = start_sim(sim);
  Monitor monitor(ports.monitor);
  Process first(agent_command(ports, 1));
  Process second(agent_command(ports, 2));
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

TEST(SimAndAgentOverTcp, SigtermEndsTheServerCleanly) {
  Process sim(sim_command());
  start_sim(sim);
  sim.signal(SIGTERM);
  EXPECT_EQ(sim.wait_exit(10.0), 0);
}

}  // namespace
