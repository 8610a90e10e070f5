// How a session starts, message by message, on the league's server (rcssserver3d-sync) and on
// strider-sim (--sync): the same script of agent messages on both, and what each server sends
// back after each of them, in cycles (from the perceptions' time stamps) and structure (which
// perception carries the player number and the side). Measured on rcssserver3d:
//   (scene)       -> the robot's first perception (about 2 s later there: it builds the robot);
//   (init)(syn)   -> at once, one perception, still without a number (unanswered, the server
//                    would have sent it 1 s after the first, unasked);
//   (syn)         -> the perception that carries (unum 1) (team left), once;
//   (syn) ...     -> one perception each.
// A second agent of another team meets the same sequence, numbered (unum 1) (team right); the
// first agent's cycles go on one per (syn). The monitor's scene then shows both robots with
// their numbers and sides.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "child_process.hpp"
#include "real_server.hpp"
#include "strider/net/connection.hpp"
#include "strider/net/net_error.hpp"
#include "strider/protocol/perception_decoder.hpp"
#include "test_server_support.hpp"

namespace {

using strider::testing::ChildProcess;
using strider::testing::RealServer;

struct Ports {
  std::uint16_t agent = 0;
  std::uint16_t monitor = 0;
};

// One perception as the script saw it: after which message, in which cycle (from the first
// perception of the first agent), and whether the GS carried the number and the side.
struct Seen {
  std::string after;
  int cycle = 0;
  std::optional<int> unum;
  std::optional<strider::protocol::TeamSide> side;
  bool operator==(const Seen&) const = default;
};

std::string describe(const std::vector<Seen>& seen) {
  std::ostringstream s;
  for (const Seen& e : seen) {
    s << "  after " << e.after << ": cycle " << e.cycle;
    if (e.unum) s << " (unum " << *e.unum << ")";
    if (e.side) s << (*e.side == strider::protocol::TeamSide::Left ? " (team left)" : " (team right)");
    s << "\n";
  }
  return s.str();
}

class ScriptedAgent {
 public:
  ScriptedAgent(std::uint16_t port, std::vector<Seen>& log, std::optional<double>& origin_s)
      : conn_("127.0.0.1", port, strider::net::ConnectionOptions{.read_timeout_s = 30.0}), log_(log), origin_(origin_s) {}

  // Sends the message and notes every perception until the server has been quiet for quiet_s
  // (the first one waited for up to first_wait_s).
  void say(const std::string& name, const std::string& message, double first_wait_s, double quiet_s) {
    conn_.send(message);
    collect(name, first_wait_s, quiet_s);
  }
  void send(const std::string& message) { conn_.send(message); }
  void collect(const std::string& name, double first_wait_s, double quiet_s) {
    double wait = first_wait_s;
    for (;;) {
      std::string_view frame;
      try {
        frame = conn_.receive(wait);
      } catch (const strider::net::NetError& e) {
        if (e.kind() != strider::net::NetErrorKind::Timeout) throw;
        return;
      }
      wait = quiet_s;
      strider::protocol::Perception p;
      if (decoder_.decode(frame, p)) throw std::runtime_error("a perception did not decode");
      if (!origin_) origin_ = p.sim_time_s;
      log_.push_back(Seen{name, static_cast<int>(std::lround((p.sim_time_s - *origin_) / 0.02)), p.game.unum,
                          p.game.team_side});
    }
  }

 private:
  strider::net::Connection conn_;
  strider::protocol::PerceptionDecoder decoder_;
  std::vector<Seen>& log_;
  std::optional<double>& origin_;
};

struct Session {
  std::vector<Seen> first, second;
  std::vector<std::pair<int, bool>> monitor_robots;  // (unum, left) of each robot in the monitor's scene
  bool monitor_began_with_full_state = false;
};

// The script. The waits are long enough for rcssserver3d, which takes about 2 s to build a
// robot and 1 s more for its second perception.
Session run_script(const Ports& ports) {
  Session s;
  server_test::Monitor monitor(ports.monitor);
  s.monitor_began_with_full_state = monitor.last_message().find("(RSG 0 1)") != std::string::npos &&
                                    monitor.last_message().find("(FieldLength 30)") != std::string::npos;
  std::optional<double> origin;
  ScriptedAgent a(ports.agent, s.first, origin);
  // As an agent does: the init in answer to the first perception, at once.
  a.say("scene", "(scene rsg/agent/nao/nao_hetero.rsg 0)", 15.0, 0.0);
  a.say("init", "(init (unum 0)(teamname Alpha))(syn)", 5.0, 0.5);
  for (int k = 0; k < 3; ++k) a.say("syn" + std::to_string(k), "(syn)", 5.0, 0.3);
  // A second agent of another team, which (as every agent) sends its init once it has a
  // perception; the first one answers every cycle.
  ScriptedAgent b(ports.agent, s.second, origin);
  b.say("scene", "(scene rsg/agent/nao/nao_hetero.rsg 2)", 3.0, 0.3);
  for (int k = 3; k < 10 && s.second.empty(); ++k) {
    a.say("syn" + std::to_string(k), "(syn)", 5.0, 0.3);
    b.collect("first's syn" + std::to_string(k), 3.0, 1.5);
  }
  b.send("(init (unum 0)(teamname Beta))(syn)");
  a.say("syn10", "(syn)", 5.0, 0.3);
  b.collect("init", 5.0, 0.5);
  for (int k = 0; k < 3; ++k) {
    b.send("(syn)");
    a.say("syn" + std::to_string(k + 11), "(syn)", 5.0, 0.3);
    b.collect("syn" + std::to_string(k), 5.0, 0.3);
  }
  monitor.send("(reqfullstate)");  // answered with the next cycle
  b.send("(syn)");
  a.say("syn14", "(syn)", 5.0, 0.3);
  b.collect("syn3", 5.0, 0.3);
  monitor.catch_up(0.5);
  for (const auto& r : monitor.robots()) s.monitor_robots.emplace_back(r.unum.value_or(0), r.team == "matLeft");
  std::sort(s.monitor_robots.begin(), s.monitor_robots.end());
  return s;
}

Ports start_strider_sim(ChildProcess& sim) {
  const auto line = sim.read_line(60.0);
  unsigned agent = 0, monitor = 0;
  if (!line || std::sscanf(line->c_str(), "strider-sim: agent port %u, monitor port %u", &agent, &monitor) != 2)
    throw std::runtime_error("strider-sim did not print its ports");
  return {static_cast<std::uint16_t>(agent), static_cast<std::uint16_t>(monitor)};
}

}  // namespace

TEST(SessionStart, StriderSimStartsASessionAsRcssserver3dDoes) {
  STRIDER_REQUIRE_REAL_SERVER();
  Session real;
  {
    RealServer server;
    real = run_script({server.agent_port(), server.monitor_port()});
  }
  ChildProcess sim({STRIDER_SIM_BIN, "--sync", "--agent-port", "0", "--server-port", "0", "--no-noise"});
  const Session ours = run_script(start_strider_sim(sim));
  std::printf("rcssserver3d, first agent:\n%ssecond agent:\n%s", describe(real.first).c_str(), describe(real.second).c_str());
  EXPECT_EQ(describe(ours.first), describe(real.first));
  EXPECT_EQ(describe(ours.second), describe(real.second));
  EXPECT_TRUE(real.monitor_began_with_full_state);
  EXPECT_EQ(ours.monitor_began_with_full_state, real.monitor_began_with_full_state);
  EXPECT_EQ(ours.monitor_robots, real.monitor_robots);
  // What was measured on rcssserver3d, stated: the number comes in the second perception after
  // the init, on the left for the first team and the right for the second.
  ASSERT_GE(real.first.size(), 4u);
  EXPECT_EQ(real.first[0].after, "scene");
  const auto numbered = std::find_if(real.first.begin(), real.first.end(), [](const Seen& e) { return e.unum.has_value(); });
  ASSERT_NE(numbered, real.first.end());
  EXPECT_EQ(numbered->after, "syn0");
  EXPECT_EQ(*numbered->unum, 1);
  EXPECT_EQ(real.monitor_robots, (std::vector<std::pair<int, bool>>{{1, false}, {1, true}}));
}

// An agent alone on the server that leaves its first perception unanswered: the second comes
// unasked about a second later (rcssserver3d waits that long for the answer), then none until it
// answers; on both servers.
TEST(SessionStart, AnUnansweredFirstPerceptionIsFollowedByOneMoreUnasked) {
  STRIDER_REQUIRE_REAL_SERVER();
  const auto script = [](const Ports& ports) {
    std::vector<Seen> seen;
    std::optional<double> origin;
    server_test::Monitor monitor(ports.monitor);
    ScriptedAgent a(ports.agent, seen, origin);
    a.say("scene", "(scene rsg/agent/nao/nao_hetero.rsg 0)", 15.0, 2.5);
    a.say("init", "(init (unum 0)(teamname Alpha))(syn)", 5.0, 0.5);
    a.say("syn0", "(syn)", 5.0, 0.5);
    return seen;
  };
  std::vector<Seen> real;
  {
    RealServer server;
    real = script({server.agent_port(), server.monitor_port()});
  }
  ChildProcess sim({STRIDER_SIM_BIN, "--sync", "--agent-port", "0", "--server-port", "0", "--no-noise"});
  const std::vector<Seen> ours = script(start_strider_sim(sim));
  std::printf("rcssserver3d:\n%s", describe(real).c_str());
  EXPECT_EQ(describe(ours), describe(real));
  ASSERT_EQ(real.size(), 4u);
  EXPECT_EQ(real[1].after, "scene");
  EXPECT_EQ(real[1].cycle, 1);
  EXPECT_TRUE(real[3].unum.has_value());
}
