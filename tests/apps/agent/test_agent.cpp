// strider-agent as a process against a scripted server inside the test (net::FrameServer on an
// ephemeral port) that replays perceptions recorded from the real server and checks what the
// agent answers: scene, init, beam, then every joint's speed against the servo law computed here
// by hand from the recorded joint angles, the posture file and the NAO's max speed (the rsg).
// Plus the agent's failure modes: server closing, silent server, refused connection, bad config.

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <string>
#include <vector>

#include "../../policy/alloc_counter.hpp"
#include "agent_config.hpp"
#include "process.hpp"
#include "stand_tick.hpp"
#include "strider/common/units.hpp"
#include "strider/net/frame_server.hpp"
#include "strider/protocol/effector_writer.hpp"
#include "strider/protocol/perception_decoder.hpp"
#include "strider_test_paths.hpp"

namespace {

namespace fs = std::filesystem;
using namespace strider;
using strider::testing::ChildProcess;

// The server's hinge speed clamp, from simspark/rsg/hingejoint.rsg: $PI * 351.77 / 180 (type 0).
constexpr double kNaoMaxSpeed_rad_s = 3.14159265 * 351.77 / 180.0;
constexpr double kStartTimeout_s = 20.0;        // agent start-up (sanitizer builds are slow)

std::vector<std::string> capture_lines() {
  std::ifstream in(strider::testing::simspark_dir() / "captures" / "perception_300_nao_hetero_type0.txt");
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);)
    if (!line.empty()) lines.push_back(line);
  return lines;
}

fs::path source(const std::string& rel) { return strider::testing::source_dir() / rel; }

fs::path temp_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() /
                     ("strider_agent_" + name + "_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}

std::vector<std::string> agent_args(std::uint16_t port, std::vector<std::string> extra = {}) {
  std::vector<std::string> a{"--host", "127.0.0.1", "--port", std::to_string(port), "--team", "StriderTest",
                             "--unum", "3", "--type", "0", "--config", source("config/agent.yaml").string(),
                             "--params", source("params").string()};
  a.insert(a.end(), extra.begin(), extra.end());
  return a;
}

// Waits for the agent to connect; returns its id.
std::optional<net::ClientId> accept_agent(net::FrameServer& server) {
  const auto e = server.poll(kStartTimeout_s);
  if (!e || e->kind != net::ServerEventKind::Connected) return std::nullopt;
  return e->client;
}

// (HJ (n NAME) (ax DEG)) of one perception, in radians, parsed here without the decoder.
std::map<std::string, double> recorded_angles_rad(const std::string& perception) {
  static const std::regex hj(R"(\(HJ \(n ([a-z0-9]+)\) \(ax (-?[0-9.]+)\)\))");
  std::map<std::string, double> out;
  for (auto it = std::sregex_iterator(perception.begin(), perception.end(), hj); it != std::sregex_iterator(); ++it)
    out[(*it)[1].str()] = deg_to_rad(std::stod((*it)[2].str()));
  return out;
}

std::map<std::string, double> hinge_speeds(const std::string& message) {
  static const std::regex he(R"(\(([a-z]+[0-9]) (-?[0-9.]+)\))");
  std::map<std::string, double> out;
  for (auto it = std::sregex_iterator(message.begin(), message.end(), he); it != std::sregex_iterator(); ++it)
    if ((*it)[1].str() != "unum") out[(*it)[1].str()] = std::stod((*it)[2].str());
  return out;
}

TEST(Agent, HandshakeBeamAndPostureServoAgainstRecordedPerceptions) {
  const auto lines = capture_lines();
  ASSERT_GE(lines.size(), 40u);
  const auto config = params::load<agent::AgentConfig>(source("config/agent.yaml"));
  const auto posture = params::load<agent::PostureParams>(source("params/posture.yaml"));

  net::FrameServer server;
  const fs::path dir = temp_dir("handshake");
  ChildProcess agent(STRIDER_AGENT_BIN, agent_args(server.port(), {"--sync"}), dir);
  ASSERT_TRUE(agent.started());
  const auto id = accept_agent(server);
  ASSERT_TRUE(id.has_value()) << agent.err();

  auto scene = server.receive(*id, kStartTimeout_s);
  ASSERT_TRUE(scene.has_value()) << agent.err();
  EXPECT_EQ(*scene, "(scene rsg/agent/nao/nao_hetero.rsg 0)");

  ASSERT_TRUE(server.send(*id, lines[0]));
  auto init = server.receive(*id, 5.0);
  ASSERT_TRUE(init.has_value());
  EXPECT_EQ(*init, "(init (unum 3)(teamname StriderTest))(syn)");

  const double gain = posture.servo.gain_per_s;
  std::map<std::string, double> sent;  // the speeds of the last reply, still in flight
  int beams = 0;
  for (std::size_t k = 1; k < 40; ++k) {
    ASSERT_TRUE(server.send(*id, lines[k]));
    const auto reply_view = server.receive(*id, 5.0);
    ASSERT_TRUE(reply_view.has_value()) << "cycle " << k << ": " << agent.err();
    const std::string reply(*reply_view);
    EXPECT_TRUE(reply.ends_with("(syn)")) << reply;

    static const std::regex beam(R"(\(beam (-?[0-9.]+) (-?[0-9.]+) (-?[0-9.]+)\))");
    std::smatch m;
    if (std::regex_search(reply, m, beam)) {
      ++beams;
      EXPECT_EQ(k, 1u) << "beam only once, on the first cycle in BeforeKickOff";
      EXPECT_NEAR(std::stod(m[1].str()), config.start.x_m[2], 1e-4);
      EXPECT_NEAR(std::stod(m[2].str()), config.start.y_m[2], 1e-4);
      EXPECT_NEAR(deg_to_rad(std::stod(m[3].str())), config.start.rot_rad[2], 1e-4);
    }

    // Every hinge of type 0, no toes; speed = gain x (target - predicted angle), clamped, with
    // predicted = recorded angle + one cycle of the speed sent last (the posture is far from
    // every limit).
    const auto angles = recorded_angles_rad(lines[k]);
    const auto speeds = hinge_speeds(reply);
    EXPECT_EQ(speeds.size(), kJointCountNoToes) << reply;
    EXPECT_EQ(speeds.count("lle7"), 0u);
    for (std::size_t i = 0; i < kJointCountNoToes; ++i) {
      const auto& n = kJointNames[i];
      ASSERT_TRUE(angles.count(std::string(n.perceptor))) << n.perceptor;
      ASSERT_TRUE(speeds.count(std::string(n.effector))) << n.effector << " in " << reply;
      const double predicted = angles.at(std::string(n.perceptor)) + kCycle_s * sent[std::string(n.effector)];
      const double expected = std::clamp(gain * (posture.angle_rad[i] - predicted), -kNaoMaxSpeed_rad_s, kNaoMaxSpeed_rad_s);
      EXPECT_NEAR(speeds.at(std::string(n.effector)), expected, 1e-4) << n.label << " cycle " << k;
    }
    for (const auto& [name, speed] : speeds) sent[name] = speed;
  }
  EXPECT_EQ(beams, 1);

  // The server goes away: a one-line reason and a non-zero exit.
  server.close(*id);
  const auto status = agent.wait(10.0);
  ASSERT_TRUE(status.has_value()) << "agent did not exit";
  EXPECT_EQ(*status, 1);
  EXPECT_EQ(agent.err(), "strider-agent: connection to 127.0.0.1:" + std::to_string(server.port()) +
                             " closed by the peer\n");
}

TEST(Agent, StopsCleanlyAfterTheRequestedCyclesInRealtimeMode) {
  const auto lines = capture_lines();
  net::FrameServer server;
  ChildProcess agent(STRIDER_AGENT_BIN, agent_args(server.port(), {"--realtime", "--cycles", "5"}),
                     temp_dir("cycles"));
  const auto id = accept_agent(server);
  ASSERT_TRUE(id.has_value()) << agent.err();
  ASSERT_TRUE(server.receive(*id, kStartTimeout_s).has_value());
  for (std::size_t k = 0; k < 5; ++k) {
    ASSERT_TRUE(server.send(*id, lines[k]));
    const auto reply = server.receive(*id, 5.0);
    ASSERT_TRUE(reply.has_value()) << agent.err();
    EXPECT_EQ(reply->find("(syn)"), std::string_view::npos) << *reply;
  }
  const auto status = agent.wait(10.0);
  ASSERT_TRUE(status.has_value());
  EXPECT_EQ(*status, 0) << agent.err();
  EXPECT_NE(agent.err().find("done after 5 cycles"), std::string::npos) << agent.err();
}

TEST(Agent, ServerPicksTheUnumAndSecondsOfServerTimeEndTheSession) {
  // With unum 0 the agent learns its number from the GS of the third recorded perception
  // ("(GS (unum 1) (team left) ...") and beams to player 1's pose then; --seconds 0.1 of server
  // time (2465.74 -> 2465.84) is six perceptions.
  const auto lines = capture_lines();
  const auto config = params::load<agent::AgentConfig>(source("config/agent.yaml"));
  net::FrameServer server;
  auto args = agent_args(server.port(), {"--seconds", "0.1"});
  args[7] = "0";  // --unum 0
  ChildProcess agent(STRIDER_AGENT_BIN, args, temp_dir("unum0"));
  const auto id = accept_agent(server);
  ASSERT_TRUE(id.has_value()) << agent.err();
  ASSERT_TRUE(server.receive(*id, kStartTimeout_s).has_value());
  std::vector<std::string> replies;
  for (std::size_t k = 0; k < 6; ++k) {
    ASSERT_TRUE(server.send(*id, lines[k]));
    const auto reply = server.receive(*id, 5.0);
    ASSERT_TRUE(reply.has_value()) << agent.err();
    replies.emplace_back(*reply);
  }
  EXPECT_EQ(replies[0], "(init (unum 0)(teamname StriderTest))(syn)");
  EXPECT_EQ(replies[1].find("(beam"), std::string::npos) << replies[1];
  static const std::regex beam(R"(\(beam (-?[0-9.]+) (-?[0-9.]+) (-?[0-9.]+)\))");
  std::smatch m;
  ASSERT_TRUE(std::regex_search(replies[2], m, beam)) << replies[2];
  EXPECT_NEAR(std::stod(m[1].str()), config.start.x_m[0], 1e-4);
  EXPECT_NEAR(std::stod(m[2].str()), config.start.y_m[0], 1e-4);
  const auto status = agent.wait(10.0);
  ASSERT_TRUE(status.has_value());
  EXPECT_EQ(*status, 0) << agent.err();
  EXPECT_NE(agent.err().find("done after 6 cycles"), std::string::npos) << agent.err();
}

TEST(Agent, SilentServerEndsTheAgentAfterTheReadTimeout) {
  net::FrameServer server;
  ChildProcess agent(STRIDER_AGENT_BIN, agent_args(server.port(), {"--read-timeout-s", "0.3"}), temp_dir("silent"));
  const auto id = accept_agent(server);
  ASSERT_TRUE(id.has_value()) << agent.err();
  ASSERT_TRUE(server.receive(*id, kStartTimeout_s).has_value());  // the scene; then say nothing
  const auto t0 = std::chrono::steady_clock::now();
  const auto status = agent.wait(10.0);
  const double waited_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  ASSERT_TRUE(status.has_value());
  EXPECT_EQ(*status, 1);
  EXPECT_LT(waited_s, 5.0);
  EXPECT_EQ(agent.err(), "strider-agent: no complete frame from 127.0.0.1:" + std::to_string(server.port()) +
                             " within 0.3 s (read timeout)\n");
}

TEST(Agent, RefusedConnectionIsOneLineAndNonZero) {
  std::uint16_t port = 0;
  {
    net::FrameServer probe;  // a port that was free a moment ago, and is closed now
    port = probe.port();
  }
  ChildProcess agent(STRIDER_AGENT_BIN, agent_args(port), temp_dir("refused"));
  const auto status = agent.wait(kStartTimeout_s);
  ASSERT_TRUE(status.has_value());
  EXPECT_EQ(*status, 1);
  EXPECT_EQ(agent.err(), "strider-agent: cannot connect to 127.0.0.1:" + std::to_string(port) +
                             ": connection refused\n");
}

TEST(Agent, ConfigurationErrorNamesFileKeyValueAndRange) {
  const fs::path dir = temp_dir("badconfig");
  std::string text = strider::testing::read_text(source("config/agent.yaml"));
  const auto pos = text.find("port: 3100");
  ASSERT_NE(pos, std::string::npos);
  text.replace(pos, 10, "port: 70000");
  const fs::path bad = dir / "agent.yaml";
  std::ofstream(bad) << text;
  ChildProcess agent(STRIDER_AGENT_BIN, {"--config", bad.string(), "--params", source("params").string()}, dir);
  const auto status = agent.wait(kStartTimeout_s);
  ASSERT_TRUE(status.has_value());
  EXPECT_EQ(*status, 2);
  EXPECT_EQ(agent.err(), "strider-agent: " + bad.string() + ": agent.server.port = 70000 is outside [1, 65535]\n");
}

TEST(Agent, DescribeParamsDocumentsEveryFile) {
  const fs::path dir = temp_dir("describe");
  ChildProcess agent(STRIDER_AGENT_BIN, {"--describe-params"}, dir);
  const auto status = agent.wait(kStartTimeout_s);
  ASSERT_TRUE(status.has_value());
  EXPECT_EQ(*status, 0);
  const std::string out = agent.out();
  EXPECT_NE(out.find("agent.server.read_timeout_s  (real in [0.05, 600.0] s, default 10.0)"), std::string::npos) << out;
  EXPECT_NE(out.find("posture.angles_deg  (one real per joint label"), std::string::npos);
  EXPECT_NE(out.find("posture.servo.gain_per_s"), std::string::npos);
}

TEST(Agent, ShippedFilesLoadAndDefaultsRoundTrip) {
  const fs::path dir = temp_dir("defaults");
  ChildProcess agent(STRIDER_AGENT_BIN, {"--write-default-params", dir.string()}, dir);
  ASSERT_EQ(agent.wait(kStartTimeout_s).value_or(-1), 0) << agent.err();
  const auto written = params::load<agent::PostureParams>(dir / "posture.yaml");
  const auto defaults = params::defaults<agent::PostureParams>();
  EXPECT_EQ(written.angle_rad, defaults.angle_rad);
  EXPECT_EQ(written.servo.gain_per_s, defaults.servo.gain_per_s);
  EXPECT_EQ(params::load<agent::AgentConfig>(dir / "agent.yaml").start.x_m, params::defaults<agent::AgentConfig>().start.x_m);
  EXPECT_NO_THROW((void)params::load<agent::AgentConfig>(source("config/agent.yaml")));
  EXPECT_NO_THROW((void)params::load<agent::PostureParams>(source("params/posture.yaml")));
}

TEST(Agent, CycleDecodeTickAndWriteDoNotAllocate) {
  const auto lines = capture_lines();
  const auto posture = params::load<agent::PostureParams>(source("params/posture.yaml"));
  control::JointServoLimits limits;
  limits.lower_rad.fill(-2.0);
  limits.upper_rad.fill(2.0);
  limits.max_speed_rad_s.fill(kNaoMaxSpeed_rad_s);
  agent::StandTick tick(posture, limits);
  protocol::PerceptionDecoder decoder;
  protocol::Perception perception;
  protocol::EffectorWriter writer;
  std::string_view message;
  for (std::size_t k = 0; k < 20; ++k) {  // warm up: the reader's node storage grows once
    ASSERT_FALSE(decoder.decode(lines[k], perception));
    ASSERT_FALSE(writer.write(tick.step(perception), message));
  }
  std::size_t bytes = 0;
  const strider::testing::AllocationCounter counter;
  for (std::size_t k = 20; k < lines.size(); ++k) {
    if (decoder.decode(lines[k], perception)) continue;
    protocol::EffectorCommand cmd = tick.step(perception);
    cmd.syn = true;
    if (!writer.write(cmd, message)) bytes += message.size();
  }
  EXPECT_EQ(counter.count(), 0u);
  EXPECT_GT(bytes, 0u);
}

}  // namespace
