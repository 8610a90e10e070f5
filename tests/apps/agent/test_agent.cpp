// strider-agent as a process against a scripted server inside the test (net::FrameServer on an
// ephemeral port) that replays perceptions recorded from the real server and checks what the
// agent answers: scene, init, beam, then every joint's speed within the NAO's max speed (the rsg)
// and equal to the walking engine's command computed in-process from the same perceptions.
// Plus the agent's failure modes (server closing, silent server, refused connection, bad config,
// bad --walk), SIGTERM, and in-process: the play-mode gate, the steering datagrams and the
// allocation-free cycle.

#include <gtest/gtest.h>

#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <string>
#include <thread>
#include <vector>

#include "allocation_counter.hpp"
#include "capture_files.hpp"
#include "child_process.hpp"
#include "loopback_udp.hpp"
#include "strider/agent/agent_config.hpp"
#include "strider/agent/agent_tick.hpp"
#include "strider/agent/debug_drawing.hpp"
#include "roboviz_reader.hpp"
#include "strider/motion/motion_config.hpp"
#include "strider/agent/walk_flag.hpp"
#include "strider/common/units.hpp"
#include "strider/control/walk_params.hpp"
#include "strider/motion/motion_stage.hpp"
#include "strider/net/frame_server.hpp"
#include "strider/net/udp_command.hpp"
#include "strider/planning/walk_params.hpp"
#include "strider/protocol/effector_writer.hpp"
#include "strider/protocol/perception_decoder.hpp"
#include "strider/robot/robot_model.hpp"
#include "strider/walk/walk_engine.hpp"
#include "strider/walk/walk_params.hpp"
#include "strider_test_paths.hpp"

namespace {

namespace fs = std::filesystem;
using namespace strider;
using strider::testing::ChildProcess;
using strider::testing::send_loopback_datagram;

// The server's hinge speed clamp, from simspark/rsg/hingejoint.rsg: $PI * 351.77 / 180 (type 0).
constexpr double kNaoMaxSpeed_rad_s = 3.14159265 * 351.77 / 180.0;
constexpr double kStartTimeout_s = 20.0;        // agent start-up (sanitizer builds are slow)

std::vector<std::string> capture_lines() {
  return strider::testing::read_lines(strider::testing::simspark_dir() / "captures" /
                                      "perception_300_nao_hetero_type0.txt");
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

// strider-agent started with these arguments, its stdout and stderr into files in dir.
ChildProcess start_agent(std::vector<std::string> args, const fs::path& dir) {
  args.insert(args.begin(), STRIDER_AGENT_BIN);
  return ChildProcess(args, dir);
}

robot::RobotModel nao() { return robot::load_robot_model(source("config/robots/nao.yaml"), 0); }

// The shipped parameters with the hand-tuned walk (the numbers below are its); with `loose` the emergency triggers are off (a recorded standing robot
// does not follow the walk's targets, so the controller error would stop the walk at once), so
// that every stage of the walking tick runs in every cycle.
walk::WalkEngineConfig walk_config(bool loose) {
  walk::WalkEngineConfig c = walk::load_walk_engine_config(source("params"), source("params/walk_hand_tuned.yaml"));
  if (loose) {
    c.machine.emergency.limits.max_controller_error_m = 10.0;
    c.machine.emergency.limits.max_com_outside_support_m = 10.0;
    c.machine.emergency.limits.max_torso_tilt_rad = 3.0;
  }
  return c;
}


// Loopback delivery is immediate but not synchronous: a moment for the datagrams to land.
void let_datagrams_land() { std::this_thread::sleep_for(std::chrono::milliseconds(20)); }

// Waits for the agent to connect; returns its id.
std::optional<net::ClientId> accept_agent(net::FrameServer& server) {
  const auto e = server.poll(kStartTimeout_s);
  if (!e || e->kind != net::ServerEventKind::Connected) return std::nullopt;
  return e->client;
}

std::map<std::string, double> hinge_speeds(const std::string& message) {
  static const std::regex he(R"(\(([a-z]+[0-9]) (-?[0-9.]+)\))");
  std::map<std::string, double> out;
  for (auto it = std::sregex_iterator(message.begin(), message.end(), he); it != std::sregex_iterator(); ++it)
    if ((*it)[1].str() != "unum") out[(*it)[1].str()] = std::stod((*it)[2].str());
  return out;
}

TEST(Agent, HandshakeBeamAndTheWalkingEngineAgainstRecordedPerceptions) {
  const auto lines = capture_lines();
  ASSERT_GE(lines.size(), 40u);
  const auto config = params::load<agent::AgentConfig>(source("config/agent.yaml"));

  // The same tick in-process, fed the same perceptions: the process must answer with its command
  // (the recorded game is in BeforeKickOff, so with --walk the engine still stands).
  const robot::RobotModel model = nao();
  agent::AgentTick reference(model, walk::load_walk_engine_config(source("params")), policy::ResidualPolicy(),
                             walk::SteeringMessage{walk::SteeringVerb::Walk, 0.5, 0.0, 0.0, std::nullopt}, nullptr,
                             source("params"));
  protocol::PerceptionDecoder decoder;
  protocol::Perception perception;

  net::FrameServer server;
  const fs::path dir = temp_dir("handshake");
  ChildProcess agent = start_agent(agent_args(server.port(), {"--sync", "--walk", "0.5", "0", "0"}), dir);
  const auto id = accept_agent(server);
  ASSERT_TRUE(id.has_value()) << agent.err();

  auto scene = server.receive(*id, kStartTimeout_s);
  ASSERT_TRUE(scene.has_value()) << agent.err();
  EXPECT_EQ(*scene, "(scene rsg/agent/nao/nao_hetero.rsg 0)");

  ASSERT_TRUE(server.send(*id, lines[0]));
  auto init = server.receive(*id, 5.0);
  ASSERT_TRUE(init.has_value());
  EXPECT_EQ(*init, "(init (unum 3)(teamname StriderTest))(syn)");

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
      // Once, in answer to the perception whose GS gives the number ("(unum 1) (team left)",
      // the third recorded one): to that player's pose, whatever number was asked for.
      EXPECT_EQ(k, 2u) << "beam only once, once numbered, in BeforeKickOff";
      EXPECT_NEAR(std::stod(m[1].str()), config.start.x_m[0], 1e-4);
      EXPECT_NEAR(std::stod(m[2].str()), config.start.y_m[0], 1e-4);
      EXPECT_NEAR(deg_to_rad(std::stod(m[3].str())), config.start.rot_rad[0], 1e-4);
    }

    ASSERT_FALSE(decoder.decode(lines[k], perception));
    ASSERT_EQ(perception.game.play_mode, protocol::PlayMode::BeforeKickOff);
    const protocol::EffectorCommand& expected = reference.step(perception, perception.game.play_mode);
    EXPECT_EQ(reference.engine().telemetry().phase.state, walk::WalkState::Idle);

    // Every hinge of type 0, no toes; within the server's clamp; the engine's speed (printed
    // with five decimals).
    const auto speeds = hinge_speeds(reply);
    EXPECT_EQ(speeds.size(), kJointCountNoToes) << reply;
    EXPECT_EQ(speeds.count("lle7"), 0u);
    for (std::size_t i = 0; i < kJointCountNoToes; ++i) {
      const auto& n = kJointNames[i];
      ASSERT_TRUE(speeds.count(std::string(n.effector))) << n.effector << " in " << reply;
      const double v = speeds.at(std::string(n.effector));
      EXPECT_LE(std::abs(v), kNaoMaxSpeed_rad_s + 1e-5) << n.label;
      EXPECT_NEAR(v, expected.hinge_speed_rad_s[i], 1e-5) << n.label << " cycle " << k;
    }
  }
  EXPECT_EQ(beams, 1);

  // The server goes away: a one-line reason and a non-zero exit.
  server.close(*id);
  const auto status = agent.wait_exit(10.0);
  ASSERT_TRUE(status.has_value()) << "agent did not exit";
  EXPECT_EQ(*status, 1);
  EXPECT_EQ(agent.err(), "strider-agent: connection to 127.0.0.1:" + std::to_string(server.port()) +
                             " closed by the peer\n");
}

// Sync mode: the server's first cycles do not wait for the agent (FACTS.md: the first 5 count
// as synced), so several perceptions can come before the first answer. The agent reads them
// without answering until the server has been silent for server.sync_catch_up_s and answers only
// the newest, with the engine's first tick on it; then one answer per perception. Answered one
// by one, late, they would leave the agent a cycle behind the server for the whole session.
TEST(Agent, SyncModeAnswersOnlyTheNewestOfTheServersFirstPerceptions) {
  const auto lines = capture_lines();
  const auto config = params::load<agent::AgentConfig>(source("config/agent.yaml"));
  ASSERT_GT(config.server.sync_catch_up_s, 0.0);
  const robot::RobotModel model = nao();
  agent::AgentTick reference(model, walk::load_walk_engine_config(source("params")), policy::ResidualPolicy(), std::nullopt,
                             nullptr, source("params"));  // the process's own: the shipped parameters
  protocol::PerceptionDecoder decoder;
  protocol::Perception perception;
  const auto expect_engine_command = [&](const std::string& reply, std::size_t line) {
    ASSERT_FALSE(decoder.decode(lines[line], perception));
    const protocol::EffectorCommand& expected = reference.step(perception, perception.game.play_mode);
    const auto speeds = hinge_speeds(reply);
    ASSERT_EQ(speeds.size(), kJointCountNoToes) << reply;
    for (std::size_t i = 0; i < kJointCountNoToes; ++i)
      EXPECT_NEAR(speeds.at(std::string(kJointNames[i].effector)), expected.hinge_speed_rad_s[i], 1e-5)
          << kJointNames[i].label << " answering line " << line;
    EXPECT_TRUE(reply.ends_with("(syn)")) << reply;
  };

  net::FrameServer server;
  ChildProcess agent = start_agent(agent_args(server.port(), {"--sync"}), temp_dir("catch_up"));
  const auto id = accept_agent(server);
  ASSERT_TRUE(id.has_value()) << agent.err();
  ASSERT_TRUE(server.receive(*id, kStartTimeout_s).has_value());  // the scene
  ASSERT_TRUE(server.send(*id, lines[0]));
  const auto init = server.receive(*id, 5.0);
  ASSERT_TRUE(init.has_value()) << agent.err();
  EXPECT_EQ(*init, "(init (unum 3)(teamname StriderTest))(syn)");

  // Three cycles that do not wait, a moment apart (keep_newest alone would answer each one, as
  // it comes): one answer, to the newest, with the beam.
  for (std::size_t k = 1; k <= 3; ++k) {
    ASSERT_TRUE(server.send(*id, lines[k]));
    std::this_thread::sleep_for(std::chrono::milliseconds(30));
  }
  const auto first = server.receive(*id, 5.0);
  ASSERT_TRUE(first.has_value()) << agent.err();
  const std::string first_reply(*first);
  EXPECT_NE(first_reply.find("(beam "), std::string::npos) << first_reply;
  expect_engine_command(first_reply, 3);
  EXPECT_FALSE(server.receive(*id, 2.0 * config.server.sync_catch_up_s).has_value()) << "a second answer";

  // From then on every perception is answered, in step.
  for (std::size_t k = 4; k <= 6; ++k) {
    ASSERT_TRUE(server.send(*id, lines[k]));
    const auto reply = server.receive(*id, 5.0);
    ASSERT_TRUE(reply.has_value()) << agent.err();
    expect_engine_command(std::string(*reply), k);
  }
  ASSERT_TRUE(agent.signal(SIGTERM));
  const auto status = agent.wait_exit(10.0);
  ASSERT_TRUE(status.has_value());
  EXPECT_EQ(*status, 0) << agent.err();
  // 5 cycles: the init, the newest of the three and the three after; the two older ones were
  // passed over by the catch-up (or, arriving together after all, skipped by keep_newest).
  static const std::regex counts(R"(done after 5 cycles \(0 perceptions failed to decode, ([0-9]+) skipped, ([0-9]+) passed over in the sync catch-up\))");
  std::smatch m;
  const std::string err = agent.err();
  ASSERT_TRUE(std::regex_search(err, m, counts)) << err;
  EXPECT_EQ(std::stoi(m[1].str()) + std::stoi(m[2].str()), 2) << err;
}

// The catch-up ends after at most 50 perceptions, silent server or not: with --sync against a
// server that never falls silent (one in real-time mode) the agent still answers.
TEST(Agent, SyncCatchUpDoesNotWaitForeverOnAServerThatNeverFallsSilent) {
  const auto lines = capture_lines();
  ASSERT_GE(lines.size(), 80u);
  net::FrameServer server;
  ChildProcess agent = start_agent(agent_args(server.port(), {"--sync"}), temp_dir("never_silent"));
  const auto id = accept_agent(server);
  ASSERT_TRUE(id.has_value()) << agent.err();
  ASSERT_TRUE(server.receive(*id, kStartTimeout_s).has_value());  // the scene
  ASSERT_TRUE(server.send(*id, lines[0]));
  ASSERT_TRUE(server.receive(*id, 5.0).has_value()) << agent.err();  // the init
  std::optional<std::size_t> answered_after;
  for (std::size_t k = 1; k < 80 && !answered_after; ++k) {
    ASSERT_TRUE(server.send(*id, lines[k]));
    if (server.receive(*id, 0.01).has_value()) answered_after = k;
  }
  ASSERT_TRUE(answered_after.has_value()) << agent.err();
  EXPECT_LE(*answered_after, 52u);
  agent.signal(SIGTERM);
  EXPECT_TRUE(agent.wait_exit(10.0).has_value());
}

TEST(Agent, SigtermFinishesTheCycleAndExitsZeroWithASummary) {
  const auto lines = capture_lines();
  net::FrameServer server;
  ChildProcess agent = start_agent(agent_args(server.port(), {"--sync", "--steer-port", "0"}), temp_dir("sigterm"));
  const auto id = accept_agent(server);
  ASSERT_TRUE(id.has_value()) << agent.err();
  ASSERT_TRUE(server.receive(*id, kStartTimeout_s).has_value());
  for (std::size_t k = 0; k < 4; ++k) {
    ASSERT_TRUE(server.send(*id, lines[k]));
    ASSERT_TRUE(server.receive(*id, 5.0).has_value()) << agent.err();
  }
  // Between cycles the agent waits for the next perception; the signal ends the wait: it exits
  // at once (the answered cycle was the last), without the server saying anything more.
  const auto t0 = std::chrono::steady_clock::now();
  ASSERT_TRUE(agent.signal(SIGTERM));
  const auto status = agent.wait_exit(10.0);
  const double waited_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  ASSERT_TRUE(status.has_value());
  EXPECT_EQ(*status, 0) << agent.err();
  EXPECT_LT(waited_s, 2.0);
  const std::string err = agent.err();
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
  EXPECT_TRUE(err.starts_with("strider-agent: stopped by SIGTERM, done after 4 cycles")) << err;
  EXPECT_NE(err.find("walk: Idle, 0 steps, 0 emergencies; motion: walk, 0 falls, 0 get-ups, 0 stood up; steering: 0 accepted, 0 malformed, 0 stale"), std::string::npos)
      << err;
  EXPECT_NE(agent.out().find("strider-agent: steering on udp 127.0.0.1:"), std::string::npos) << agent.out();
}

TEST(Agent, LogDirWritesARowPerCycleTheTickRan) {
  const auto lines = capture_lines();
  net::FrameServer server;
  const fs::path dir = temp_dir("log_dir");
  ChildProcess agent = start_agent(agent_args(server.port(), {"--sync", "--log-dir", (dir / "log").string()}), dir);
  const auto id = accept_agent(server);
  ASSERT_TRUE(id.has_value()) << agent.err();
  ASSERT_TRUE(server.receive(*id, kStartTimeout_s).has_value());
  for (std::size_t k = 0; k < 6; ++k) {
    ASSERT_TRUE(server.send(*id, lines[k]));
    ASSERT_TRUE(server.receive(*id, 5.0).has_value()) << agent.err();
  }
  ASSERT_TRUE(agent.signal(SIGTERM));
  ASSERT_TRUE(agent.wait_exit(10.0).has_value());
  std::ifstream in(dir / "log" / "agent.csv");
  ASSERT_TRUE(in) << agent.err();
  std::string header, row;
  std::getline(in, header);
  EXPECT_TRUE(header.starts_with("game_time_s,sim_time_s,play_mode,localised,x_m,y_m,theta_rad,position_sd_m")) << header;
  int rows = 0;
  while (std::getline(in, row)) {
    ++rows;
    EXPECT_EQ(std::count(row.begin(), row.end(), ','), std::count(header.begin(), header.end(), ',')) << row;
    EXPECT_NE(row.find(",walk,"), std::string::npos) << row;
  }
  EXPECT_EQ(rows, 5);  // the first perception is answered with the init, before the tick runs
}

TEST(Agent, StopsCleanlyAfterTheRequestedCyclesInRealtimeMode) {
  const auto lines = capture_lines();
  net::FrameServer server;
  ChildProcess agent = start_agent(agent_args(server.port(), {"--realtime", "--cycles", "5"}), temp_dir("cycles"));
  const auto id = accept_agent(server);
  ASSERT_TRUE(id.has_value()) << agent.err();
  ASSERT_TRUE(server.receive(*id, kStartTimeout_s).has_value());
  for (std::size_t k = 0; k < 5; ++k) {
    ASSERT_TRUE(server.send(*id, lines[k]));
    const auto reply = server.receive(*id, 5.0);
    ASSERT_TRUE(reply.has_value()) << agent.err();
    EXPECT_EQ(reply->find("(syn)"), std::string_view::npos) << *reply;
  }
  const auto status = agent.wait_exit(10.0);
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
  ChildProcess agent = start_agent(args, temp_dir("unum0"));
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
  const auto status = agent.wait_exit(10.0);
  ASSERT_TRUE(status.has_value());
  EXPECT_EQ(*status, 0) << agent.err();
  EXPECT_NE(agent.err().find("done after 6 cycles"), std::string::npos) << agent.err();
}

TEST(Agent, SilentServerEndsTheAgentAfterTheReadTimeout) {
  net::FrameServer server;
  ChildProcess agent = start_agent(agent_args(server.port(), {"--read-timeout-s", "0.3"}), temp_dir("silent"));
  const auto id = accept_agent(server);
  ASSERT_TRUE(id.has_value()) << agent.err();
  ASSERT_TRUE(server.receive(*id, kStartTimeout_s).has_value());  // the scene; then say nothing
  const auto t0 = std::chrono::steady_clock::now();
  const auto status = agent.wait_exit(10.0);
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
  ChildProcess agent = start_agent(agent_args(port), temp_dir("refused"));
  const auto status = agent.wait_exit(kStartTimeout_s);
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
  ChildProcess agent = start_agent({"--config", bad.string(), "--params", source("params").string()}, dir);
  const auto status = agent.wait_exit(kStartTimeout_s);
  ASSERT_TRUE(status.has_value());
  EXPECT_EQ(*status, 2);
  EXPECT_EQ(agent.err(), "strider-agent: " + bad.string() + ": agent.server.port = 70000 is outside [1, 65535]\n");
}

TEST(Agent, ABadMotionFileNamesFileKeyValueAndRange) {
  const fs::path dir = temp_dir("badmotion");
  fs::create_directories(dir / "params");
  fs::copy(source("params"), dir / "params", fs::copy_options::recursive);
  const fs::path bad = dir / "params" / "motion" / "motion.yaml";
  std::string text = strider::testing::read_text(bad);
  const auto pos = text.find("settled_time_s: 0.1");
  ASSERT_NE(pos, std::string::npos);
  text.replace(pos, 19, "settled_time_s: 9.0");
  std::ofstream(bad) << text;
  ChildProcess agent = start_agent(
      {"--config", source("config/agent.yaml").string(), "--params", (dir / "params").string(), "--port", "1"}, dir);
  const auto status = agent.wait_exit(kStartTimeout_s);
  ASSERT_TRUE(status.has_value());
  EXPECT_EQ(*status, 2);
  EXPECT_EQ(agent.err(), "strider-agent: " + bad.string() +
                             ": motion.fall_detector.settled_time_s = 9.0 is outside [0.0, 3.0] s\n");
}

TEST(Agent, WalkFlagOutOfRangeNamesTheFlagValueAndRange) {
  const fs::path dir = temp_dir("badwalk");
  ChildProcess agent = start_agent(agent_args(1, {"--walk", "1.2", "0", "0"}), dir);
  const auto status = agent.wait_exit(kStartTimeout_s);
  ASSERT_TRUE(status.has_value());
  EXPECT_EQ(*status, 2);
  EXPECT_EQ(agent.err(), "strider-agent: --walk VX = 1.2 is outside [-1, 1]\n");
  // The turn rate's limit, and the file named, are the walk file's (--walk-params).
  const fs::path ga = source("params/walk_ga_two_mass.yaml");
  ChildProcess other = start_agent(agent_args(1, {"--walk-params", ga.string(), "--walk", "0 0 2.5"}), dir);
  const auto other_status = other.wait_exit(kStartTimeout_s);
  ASSERT_TRUE(other_status.has_value());
  EXPECT_EQ(*other_status, 2);
  EXPECT_EQ(other.err(), "strider-agent: --walk TURN_RATE = 2.5 rad/s is outside [-2.29085, 2.29085] rad/s "
                         "(walk.footstep.max_step_angle_deg = 28 deg every 2 steps of 0.107 s in " + ga.string() + ")\n");
}

TEST(WalkFlag, TakesTheSteeringVelocitiesWithinTheWalksReach) {
  const walk::WalkEngineConfig config = walk_config(false);
  const planning::FootstepParams limits = config.walk.planners.footsteps;
  const double period = planning::step_period_s(config.walk.planners);
  ASSERT_NEAR(limits.max_step_angle_rad, deg_to_rad(20.0), 1e-12);  // params/walk.yaml, the messages below
  ASSERT_DOUBLE_EQ(period, 0.2);

  walk::SteeringMessage m = agent::parse_walk_flag("0.5 -0.4 -0.3", limits, period, "params/walk.yaml");
  EXPECT_EQ(m.verb, walk::SteeringVerb::Walk);
  EXPECT_DOUBLE_EQ(m.vx_fraction, 0.5);
  EXPECT_DOUBLE_EQ(m.vy_fraction, -0.4);
  EXPECT_DOUBLE_EQ(m.turn_rate_rad_s, -0.3);
  EXPECT_FALSE(m.game_time_s.has_value());
  // The limits themselves (20 deg every two steps of 0.2 s: 0.872665 rad/s); commas.
  m = agent::parse_walk_flag("+1,1,-0.8726646", limits, period, "params/walk.yaml");
  EXPECT_DOUBLE_EQ(m.vx_fraction, 1.0);
  EXPECT_DOUBLE_EQ(m.vy_fraction, 1.0);

  const auto message = [&](const std::string& text) {
    try {
      (void)agent::parse_walk_flag(text, limits, period, "params/walk.yaml");
    } catch (const agent::UsageError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_EQ(message("0 -1.01 0"), "--walk VY = -1.01 is outside [-1, 1]");
  EXPECT_EQ(message("0 0 0.9"), "--walk TURN_RATE = 0.9 rad/s is outside [-0.872665, 0.872665] rad/s "
                                "(walk.footstep.max_step_angle_deg = 20 deg every 2 steps of 0.2 s in params/walk.yaml)");
  const std::string usage = "--walk takes three numbers VX VY TURN_RATE (fractions of the fastest forward and sideways "
                            "speed, rad/s), got ";
  EXPECT_EQ(message("0 0"), usage + "'0 0'");
  EXPECT_EQ(message("0 0 0 0"), usage + "'0 0 0 0'");
  EXPECT_EQ(message("0 0x 0"), usage + "'0 0x 0'");
  EXPECT_EQ(message("nan 0 0"), usage + "'nan 0 0'");
}

TEST(AgentTick, WalksOnlyInPlayModesThatLetTheRobotMove) {
  for (const auto m : {protocol::PlayMode::Unknown, protocol::PlayMode::BeforeKickOff, protocol::PlayMode::GameOver,
                       protocol::PlayMode::GoalLeft, protocol::PlayMode::GoalRight})
    EXPECT_FALSE(agent::walk_allowed(m)) << static_cast<int>(m);
  for (const auto m : {protocol::PlayMode::PlayOn, protocol::PlayMode::KickOffLeft, protocol::PlayMode::KickInRight,
                       protocol::PlayMode::FreeKickLeft, protocol::PlayMode::GoalKickRight})
    EXPECT_TRUE(agent::walk_allowed(m)) << static_cast<int>(m);

  // --walk given: Idle through BeforeKickOff (longer than the walk's start-up), Initialize as
  // soon as PlayOn arrives.
  const auto lines = capture_lines();
  const robot::RobotModel model = nao();
  const walk::WalkEngineConfig config = walk_config(false);
  const auto before = static_cast<std::size_t>(std::lround(config.machine.startup_s / kCycle_s)) + 10;
  ASSERT_LT(before, lines.size());
  const walk::SteeringMessage half{walk::SteeringVerb::Walk, 0.5, 0.0, 0.0, std::nullopt};
  agent::AgentTick tick(model, config, policy::ResidualPolicy(), half, nullptr, source("params"));
  protocol::PerceptionDecoder decoder;
  protocol::Perception p;
  for (std::size_t k = 0; k < before; ++k) {
    ASSERT_FALSE(decoder.decode(lines[k], p));
    (void)tick.step(p, protocol::PlayMode::BeforeKickOff);
    EXPECT_TRUE(tick.request().walk);
    EXPECT_FALSE(tick.walking_allowed());
    EXPECT_EQ(tick.engine().telemetry().phase.state, walk::WalkState::Idle) << "cycle " << k;
  }
  ASSERT_FALSE(decoder.decode(lines[before], p));
  (void)tick.step(p, protocol::PlayMode::PlayOn);
  EXPECT_EQ(tick.engine().telemetry().phase.state, walk::WalkState::Initialize);
}

TEST(AgentTick, LatestSteeringDatagramWinsOverTheWalkFlagAndStopStands) {
  const auto lines = capture_lines();
  const robot::RobotModel model = nao();
  const walk::WalkEngineConfig config = walk_config(true);
  net::UdpCommandListener listener({"127.0.0.1", 0});
  const walk::SteeringMessage slow{walk::SteeringVerb::Walk, 0.2, 0.0, 0.0, std::nullopt};
  agent::AgentTick tick(model, config, policy::ResidualPolicy(), slow, &listener, source("params"));
  protocol::PerceptionDecoder decoder;
  protocol::Perception p;
  std::size_t k = 0;
  const auto cycle = [&]() {
    ASSERT_FALSE(decoder.decode(lines[k++ % lines.size()], p));
    (void)tick.step(p, protocol::PlayMode::PlayOn);
  };
  cycle();
  EXPECT_TRUE(tick.request().walk);
  EXPECT_NEAR(tick.request().command.step_length_m, 0.02, 1e-15);  // --walk (0.2 of 0.1 m) until a datagram comes

  // X = VX * max_step_length_m, Y = VY * max_step_width_m, alpha = TURN_RATE * 2 * (T_ss + T_ds),
  // with the numbers of params/walk.yaml: 0.1 m, 0.05 m, 0.2 s + 0 s, 20 deg.
  send_loopback_datagram(listener.port(), "walk 0.5 -0.5 0.3");
  let_datagrams_land();
  cycle();
  EXPECT_TRUE(tick.request().walk);
  EXPECT_DOUBLE_EQ(tick.request().command.step_length_m, 0.05);
  EXPECT_DOUBLE_EQ(tick.request().command.step_width_m, -0.025);
  EXPECT_NEAR(tick.request().command.step_angle_rad, 0.3 * 2 * 0.2, 1e-12);
  send_loopback_datagram(listener.port(), "walk 0 0 -5");  // -2 rad per two steps: clamped to -20 deg
  let_datagrams_land();
  cycle();
  EXPECT_NEAR(tick.request().command.step_angle_rad, -deg_to_rad(20.0), 1e-12);

  // Malformed ones are counted and ignored, so is one longer than the listener's buffer.
  send_loopback_datagram(listener.port(), "walk 2 0 0");
  send_loopback_datagram(listener.port(), "run 1 0 0");
  send_loopback_datagram(listener.port(), "walk 1 0 0" + std::string(net::kMaxSteeringDatagramBytes, ' '));
  let_datagrams_land();
  cycle();
  EXPECT_EQ(tick.steering_malformed(), 3u);
  EXPECT_EQ(tick.steering_oversized(), 1u);
  EXPECT_NEAR(tick.request().command.step_angle_rad, -deg_to_rad(20.0), 1e-12);

  // Out of order by GAME_TIME: stale, ignored.
  send_loopback_datagram(listener.port(), "walk 1 0 0 10.0");
  send_loopback_datagram(listener.port(), "walk -1 0 0 9.98");
  let_datagrams_land();
  cycle();
  EXPECT_EQ(tick.steering().stale(), 1u);
  EXPECT_DOUBLE_EQ(tick.request().command.step_length_m, 0.1);

  send_loopback_datagram(listener.port(), "stop");
  let_datagrams_land();
  cycle();
  EXPECT_FALSE(tick.request().walk);
  EXPECT_EQ(tick.steering().accepted(), 4u);
}

TEST(AgentTick, AFallDatagramHandsTheJointsToTheFallAndKeepsTheWalkRequest) {
  const auto lines = capture_lines();
  const robot::RobotModel model = nao();
  net::UdpCommandListener listener({"127.0.0.1", 0});
  agent::AgentTick tick(model, walk_config(true), policy::ResidualPolicy(), std::nullopt, &listener, source("params"));
  protocol::PerceptionDecoder decoder;
  protocol::Perception p;
  ASSERT_FALSE(decoder.decode(lines[0], p));
  send_loopback_datagram(listener.port(), "walk 0.5 0 0");
  let_datagrams_land();
  (void)tick.step(p, protocol::PlayMode::PlayOn);
  EXPECT_EQ(tick.motion().telemetry().kind, motion::MotionKind::Walk);
  send_loopback_datagram(listener.port(), "fall back");
  let_datagrams_land();
  ASSERT_FALSE(decoder.decode(lines[1], p));
  (void)tick.step(p, protocol::PlayMode::PlayOn);
  EXPECT_EQ(tick.motion().telemetry().kind, motion::MotionKind::Fall);
  EXPECT_TRUE(tick.request().walk);  // the walk request stays for after the get-up
  EXPECT_DOUBLE_EQ(tick.request().command.step_length_m, 0.05);
  EXPECT_EQ(tick.steering().accepted(), 2u);
}

TEST(Agent, DescribeParamsDocumentsEveryFile) {
  const fs::path dir = temp_dir("describe");
  ChildProcess agent = start_agent({"--describe-params"}, dir);
  const auto status = agent.wait_exit(kStartTimeout_s);
  ASSERT_TRUE(status.has_value());
  EXPECT_EQ(*status, 0);
  const std::string out = agent.out();
  EXPECT_NE(out.find("agent.server.read_timeout_s  (real in [0.05, 600.0] s, default 10.0)"), std::string::npos) << out;
  EXPECT_NE(out.find("# params/walk.yaml"), std::string::npos);
  EXPECT_NE(out.find("walk.footstep.max_step_length_m"), std::string::npos);
  EXPECT_NE(out.find("# params/walk_machine.yaml"), std::string::npos);
  EXPECT_NE(out.find("walk_machine.policy.file"), std::string::npos);
  EXPECT_NE(out.find("# params/motion/motion.yaml"), std::string::npos);
  EXPECT_NE(out.find("motion.fall_detector.settled_time_s"), std::string::npos);
}

TEST(Agent, ShippedFilesLoadAndDefaultsRoundTrip) {
  const fs::path dir = temp_dir("defaults");
  ChildProcess agent = start_agent({"--write-default-params", dir.string()}, dir);
  ASSERT_EQ(agent.wait_exit(kStartTimeout_s).value_or(-1), 0) << agent.err();
  EXPECT_EQ(params::load<agent::AgentConfig>(dir / "agent.yaml").start.x_m, params::defaults<agent::AgentConfig>().start.x_m);
  EXPECT_EQ(params::load<control::WalkParams>(dir / "walk.yaml").planners.footsteps.max_step_length_m,
            params::defaults<control::WalkParams>().planners.footsteps.max_step_length_m);
  EXPECT_EQ(params::load<walk::WalkMachineParams>(dir / "walk_machine.yaml").servo.gain_per_s,
            params::defaults<walk::WalkMachineParams>().servo.gain_per_s);
  EXPECT_NO_THROW((void)params::load<agent::AgentConfig>(source("config/agent.yaml")));
  EXPECT_NO_THROW((void)walk::load_walk_engine_config(source("params")));
  const motion::MotionConfig written = params::load<motion::MotionConfig>(dir / "motion.yaml");
  const motion::MotionConfig defaults = params::defaults<motion::MotionConfig>();
  EXPECT_EQ(written.stage.fall.settled_time_s, defaults.stage.fall.settled_time_s);
  EXPECT_EQ(written.head.scan_period_s, defaults.head.scan_period_s);
  EXPECT_NO_THROW((void)motion::load_motion_config(source("params")));
}

TEST(Agent, BadPolicyFileIsAConfigurationError) {
  const fs::path dir = temp_dir("badpolicy");
  fs::create_directories(dir / "params");
  fs::copy_file(source("params/walk.yaml"), dir / "params/walk.yaml", fs::copy_options::overwrite_existing);
  std::string text = strider::testing::read_text(source("params/walk_machine.yaml"));
  const auto pos = text.find("file: \"\"");
  ASSERT_NE(pos, std::string::npos);
  text.replace(pos, 8, "file: \"missing.policy\"");
  std::ofstream(dir / "params/walk_machine.yaml") << text;
  ChildProcess agent = start_agent({"--config", source("config/agent.yaml").string(), "--params",
                                    (dir / "params").string(), "--port", "1"}, dir);
  const auto status = agent.wait_exit(kStartTimeout_s);
  ASSERT_TRUE(status.has_value());
  EXPECT_EQ(*status, 2);
  const std::string err = agent.err();
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
  EXPECT_NE(err.find((dir / "missing.policy").string()), std::string::npos) << err;  // beside params/
}

TEST(Agent, PolicyAndWalkParamsFlagsReplaceTheParameterFolderFiles) {
  // --policy: a missing file is a configuration error naming it.
  const fs::path dir = temp_dir("policyflag");
  fs::create_directories(dir / "a");
  fs::create_directories(dir / "b");
  ChildProcess a = start_agent({"--config", source("config/agent.yaml").string(), "--policy",
                                (dir / "none.policy").string(), "--port", "1"}, dir / "a");
  ASSERT_EQ(a.wait_exit(kStartTimeout_s), std::optional<int>(2));
  EXPECT_NE(a.err().find((dir / "none.policy").string()), std::string::npos) << a.err();
  // --walk-params: its values are checked like walk.yaml's, naming that file and the key.
  std::string text = strider::testing::read_text(source("params/walk_ga_two_mass.yaml"));
  const auto pos = text.find("max_step_length_m: ");
  ASSERT_NE(pos, std::string::npos);
  text.replace(pos, text.find('\n', pos) - pos, "max_step_length_m: 0.9");
  std::ofstream(dir / "walk.yaml") << text;
  ChildProcess b = start_agent({"--config", source("config/agent.yaml").string(), "--walk-params",
                                (dir / "walk.yaml").string(), "--port", "1"}, dir / "b");
  ASSERT_EQ(b.wait_exit(kStartTimeout_s), std::optional<int>(2));
  EXPECT_NE(b.err().find((dir / "walk.yaml").string() + ": walk.footstep.max_step_length_m = 0.9"), std::string::npos)
      << b.err();
}

TEST(Agent, CycleDecodeTickAndWriteDoNotAllocate) {
  // The whole cycle with the walk running (PlayOn, emergency triggers off) and the steering
  // socket polled, datagrams (good, malformed, stop) arriving during the counted cycles.
  const auto lines = capture_lines();
  const robot::RobotModel model = nao();
  net::UdpCommandListener listener({"127.0.0.1", 0});
  agent::AgentTick tick(model, walk_config(true), policy::ResidualPolicy(),
                        walk::SteeringMessage{walk::SteeringVerb::Walk, 0.5, 0.0, 0.0, std::nullopt}, &listener,
                        source("params"));
  protocol::PerceptionDecoder decoder;
  protocol::Perception perception;
  protocol::EffectorWriter writer;
  std::string_view message;
  for (std::size_t k = 0; k < 20; ++k) {  // warm up: the reader's node storage grows once
    ASSERT_FALSE(decoder.decode(lines[k], perception));
    ASSERT_FALSE(writer.write(tick.step(perception, protocol::PlayMode::PlayOn), message));
  }
  // The RoboViz drawings on (--roboviz), into a socket nobody reads.
  const strider::testing::LoopbackReceiver roboviz;
  agent::DebugDrawing drawing({"127.0.0.1", roboviz.port()});
  drawing.draw(tick, 3, false);  // names its groups once
  const std::string datagrams[] = {"walk 0.5 0.2 0.3", "walk 1 nope 0", "walk 0.8 0 -0.2 12.5", "stop", "walk 0 -1 0"};
  std::size_t bytes = 0;
  std::size_t walking_cycles = 0;
  std::size_t allocations = 0;
  for (std::size_t k = 20; k < lines.size(); ++k) {
    if (k % 50 == 0)  // outside the count
      send_loopback_datagram(listener.port(), datagrams[(k / 50) % std::size(datagrams)]);
    const strider::testing::AllocationCounter counter;
    if (decoder.decode(lines[k], perception)) continue;
    protocol::EffectorCommand cmd = tick.step(perception, protocol::PlayMode::PlayOn);
    cmd.syn = true;
    if (!writer.write(cmd, message)) bytes += message.size();
    drawing.draw(tick, 3, false);
    allocations += counter.count();
    const walk::WalkState s = tick.engine().telemetry().phase.state;
    walking_cycles += s == walk::WalkState::SingleSupport || s == walk::WalkState::DoubleSupport;
  }
  EXPECT_EQ(allocations, 0u);
  EXPECT_GT(bytes, 0u);
  EXPECT_GT(walking_cycles, 100u);
  EXPECT_GE(tick.steering().accepted() + tick.steering_malformed(), 4u);  // the datagrams were polled
  EXPECT_GT(drawing.datagrams_sent(), lines.size() - 20);
}

TEST(Agent, ThePlayingCycleDoesNotAllocateAndSaysItsClaimInItsSlot) {
  // --play: the soccer player decides every cycle (the recorded robot sees the ball and the
  // landmarks), hears and says; the drawings show its role.
  const auto lines = capture_lines();
  const robot::RobotModel model = nao();
  agent::AgentTick tick(model, walk_config(true), policy::ResidualPolicy(), std::nullopt, nullptr, source("params"));
  tick.set_play(true);
  tick.set_team("Strider", 1);  // the recording's game clock stands at 0: number 1's say slot
  tick.set_home(-14.0, 0.0, 0.0);
  protocol::PerceptionDecoder decoder;
  protocol::Perception perception;
  protocol::EffectorWriter writer;
  std::string_view message;
  for (std::size_t k = 0; k < 20; ++k) {
    ASSERT_FALSE(decoder.decode(lines[k], perception));
    ASSERT_FALSE(writer.write(tick.step(perception, protocol::PlayMode::PlayOn), message));
  }
  const strider::testing::LoopbackReceiver roboviz;
  agent::DebugDrawing drawing({"127.0.0.1", roboviz.port()});
  drawing.draw(tick, 1, false);
  std::size_t allocations = 0, said = 0, decided = 0, cycles = 0;
  for (std::size_t k = 20; k < lines.size(); ++k) {
    const strider::testing::AllocationCounter counter;
    if (decoder.decode(lines[k], perception)) continue;
    protocol::EffectorCommand cmd = tick.step(perception, protocol::PlayMode::PlayOn);
    cmd.say = tick.say();
    cmd.syn = true;
    (void)writer.write(cmd, message);
    drawing.draw(tick, 1, false);
    allocations += counter.count();
    ++cycles;
    said += message.find("(say S1c") != std::string_view::npos;
    decided += tick.decision().skill != behaviour::Skill::Stand;
  }
  EXPECT_EQ(allocations, 0u);
  EXPECT_EQ(decided, cycles);
  EXPECT_EQ(said, cycles);
}

TEST(DebugDrawing, EachCycleDrawsTheWalkTheWorldAndTheSkillAndSwapsTheirGroups) {
  const auto lines = capture_lines();
  const robot::RobotModel model = nao();
  agent::AgentTick tick(model, walk_config(true), policy::ResidualPolicy(),
                        walk::SteeringMessage{walk::SteeringVerb::Walk, 0.5, 0.0, 0.0, std::nullopt}, nullptr,
                        source("params"));
  tick.note_beam(-14.0, 0.0, 0.0, false);  // localised from the first cycle (vision then corrects it)
  const strider::testing::LoopbackReceiver roboviz;
  agent::DebugDrawing drawing({"127.0.0.1", roboviz.port()});
  protocol::PerceptionDecoder decoder;
  protocol::Perception perception;
  std::vector<strider::testing::DrawCommand> frame;
  for (std::size_t k = 0; k < 60; ++k) {
    ASSERT_FALSE(decoder.decode(lines[k], perception));
    (void)tick.step(perception, protocol::PlayMode::PlayOn);
    drawing.draw(tick, 7, true);
    frame.clear();
    for (;;) {  // one frame: the datagrams up to the last swap
      const auto d = roboviz.receive();
      ASSERT_TRUE(d) << "cycle " << k;
      const auto commands = strider::testing::read_draw_commands(*d);
      frame.insert(frame.end(), commands.begin(), commands.end());
      if (!frame.empty() && frame.back().kind == 0 && frame.back().group == "strider.R7.skill") break;
    }
  }
  std::map<std::string, int> swaps, polygons, points, circles, annotations;
  for (const auto& c : frame) {
    if (c.kind == 0) ++swaps[c.group];
    if (c.kind == 1 && c.shape == 4) ++polygons[c.group];
    if (c.kind == 1 && c.shape == 2) ++points[c.group];
    if (c.kind == 1 && c.shape == 0) ++circles[c.group];
    if (c.kind == 2) ++annotations[c.group];
  }
  EXPECT_EQ(swaps, (std::map<std::string, int>{{"strider.R7.skill", 1}, {"strider.R7.walk", 1}, {"strider.R7.world", 1}}));
  EXPECT_EQ(polygons["strider.R7.walk"], 2);  // the support sole and the landing
  EXPECT_EQ(points["strider.R7.walk"], 3);    // ZMP, planned and estimated COM
  EXPECT_GE(circles["strider.R7.world"], 1);  // the pose
  EXPECT_EQ(annotations["strider.R7.skill"], 1);
  const world::WorldState& w = tick.world();
  for (const auto& c : frame) {
    if (c.kind == 1 && c.shape == 0 && c.group == "strider.R7.world" && c.numbers[2] == 0.15) {  // the pose circle
      EXPECT_NEAR(c.numbers[0], w.pose.x_m, 0.01);  // six characters: "-14.20"
      EXPECT_NEAR(c.numbers[1], w.pose.y_m, 0.01);
    }
    if (c.kind == 2) {
      EXPECT_EQ(c.text.rfind("walk ", 0), 0u) << c.text;  // the motion, then the walk's state
    }
    if (c.kind == 1 && c.shape == 4) {  // the soles lie near the robot
      for (std::size_t i = 0; i + 2 < c.numbers.size(); i += 3)
        EXPECT_LT(std::hypot(c.numbers[i] - w.pose.x_m, c.numbers[i + 1] - w.pose.y_m), 0.4);
    }
  }
  EXPECT_EQ(drawing.send_errors(), 0u);
}

}  // namespace
