// strider-agent: a SimSpark agent for the simulated NAO. It connects, creates the robot, inits,
// beams to its start pose in BeforeKickOff and runs the walking engine every cycle: standing
// until the play mode lets it move, then walking with the --walk command or as steered over UDP
// (agent_tick.hpp).
//
// Exit status: 0 when --cycles / --seconds is reached or on SIGTERM / SIGINT (the cycle in
// progress is finished and a one-line summary printed); 1 when the session fails (connection
// refused, dropped or silent; the reason on one line); 2 for a usage or configuration error.

#include <boost/program_options.hpp>

#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include "strider/agent/agent.hpp"
#include "strider/agent/agent_config.hpp"
#include "strider/agent/agent_tick.hpp"
#include "strider/agent/debug_drawing.hpp"
#include "strider/net/udp_sender.hpp"
#include "strider/common/units.hpp"
#include "strider/control/dare.hpp"
#include "strider/control/walk_params.hpp"
#include "strider/motion/motion_config.hpp"
#include "strider/net/net_error.hpp"
#include "strider/net/udp_command.hpp"
#include "strider/planning/walk_params.hpp"
#include "strider/policy/policy_file.hpp"
#include "strider/protocol/effector_command.hpp"
#include "strider/robot/robot_model.hpp"
#include "strider/walk/walk_params.hpp"
#include "strider/agent/walk_flag.hpp"

namespace po = boost::program_options;
namespace fs = std::filesystem;
using namespace strider;

namespace {

constexpr int kExitSessionFailed = 1;
constexpr int kExitUsage = 2;

using agent::UsageError;

// The signal that asked the agent to stop (SIGTERM or SIGINT), 0 while none has.
volatile std::sig_atomic_t g_stop_signal = 0;

extern "C" void on_stop_signal(int sig) { g_stop_signal = sig; }

void install_stop_handlers() {
  struct sigaction sa {};
  sa.sa_handler = on_stop_signal;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGTERM, &sa, nullptr);
  sigaction(SIGINT, &sa, nullptr);
}

// "--walk VX VY TURN_RATE" as one token "--walk=VX VY TURN_RATE", so that negative numbers are not
// taken for options: up to three words after --walk, up to the next "--" option (so a quoted
// "--walk 'VX VY T'" is taken as well; the count is checked by parse_walk_flag).
std::vector<std::string> join_walk_flag(int argc, char** argv) {
  const std::vector<std::string> args(argv, argv + argc);
  std::vector<std::string> out;
  for (std::size_t i = 0; i < args.size(); ++i) {
    if (args[i] != "--walk" || i + 1 == args.size()) {
      out.push_back(args[i]);
      continue;
    }
    std::string joined = "--walk=";
    std::size_t k = i + 1;
    for (; k < args.size() && k <= i + 3 && !args[k].starts_with("--"); ++k) joined += (k > i + 1 ? " " : "") + args[k];
    out.push_back(joined);
    i = k - 1;
  }
  return out;
}

const char* signal_name(int sig) { return sig == SIGINT ? "SIGINT" : sig == SIGTERM ? "SIGTERM" : "a signal"; }

bool team_name_valid(const std::string& team) {
  if (team.empty() || team.size() > protocol::kTeamNameCapacity) return false;
  for (char c : team)
    if (c <= ' ' || c > '~' || c == '(' || c == ')') return false;
  return true;
}

// --roboviz HOST[:PORT] (an IP address; the port defaults to RoboViz's 32769).
net::UdpSenderConfig parse_roboviz_flag(const std::string& text) {
  net::UdpSenderConfig c;
  const std::size_t colon = text.rfind(':');
  c.host = text.substr(0, colon);
  if (colon != std::string::npos) {
    const std::string port = text.substr(colon + 1);
    char* end = nullptr;
    const long p = std::strtol(port.c_str(), &end, 10);
    if (port.empty() || *end != '\0' || p < 1 || p > 65535)
      throw UsageError("--roboviz " + text + ": the port '" + port + "' is not in [1, 65535]");
    c.port = static_cast<std::uint16_t>(p);
  }
  if (c.host.empty()) throw UsageError("--roboviz " + text + ": no host (HOST[:PORT], e.g. 127.0.0.1:32769)");
  return c;
}

int run(int argc, char** argv) {
  install_stop_handlers();
  po::options_description opts("strider-agent options");
  // clang-format off
  opts.add_options()
    ("help,h", "print this help and exit")
    ("host", po::value<std::string>(), "server host (default: agent.server.host)")
    ("port", po::value<int>(), "server agent port (default: agent.server.port)")
    ("team", po::value<std::string>(), "team name (default: agent.team)")
    ("unum", po::value<int>(), "player number 1-11, 0: the server picks (default: agent.unum)")
    ("type", po::value<int>(), "robot type 0-4 (default: agent.robot_types by --unum, agent.robot_type for unum 0)")
    ("config", po::value<std::string>()->default_value("config/agent.yaml"), "deployment configuration")
    ("params", po::value<std::string>(), "parameter folder (default: ../params beside the config folder)")
    ("walk-params", po::value<std::string>(), "a walk.yaml-like file replacing PARAMS/walk.yaml "
                                              "(e.g. params/walk_ga_two_mass.yaml)")
    ("policy", po::value<std::string>(), "residual-policy weights replacing walk_machine.policy.file "
                                         "(e.g. params/policy/stability_two_mass.policy)")
    ("sync", "sync mode: every answer ends with (syn)")
    ("realtime", "real-time mode: no (syn)")
    ("cycles", po::value<long long>(), "stop after N cycles (exit 0)")
    ("seconds", po::value<double>(), "stop after S seconds of server time (exit 0)")
    ("read-timeout-s", po::value<double>(), "give up when the server is silent this long")
    ("walk", po::value<std::string>(), "VX VY TURN_RATE: walk at this velocity whenever the play mode allows (VX, VY "
                                       "in [-1, 1] of the fastest forward and sideways speed, TURN_RATE rad/s); "
                                       "default: stand")
    ("steer-port", po::value<int>(), "listen for steering datagrams on this UDP port (0: any free port, printed); "
                                     "'walk VX VY TURN_RATE [GAME_TIME]' or 'stop', the latest wins over --walk; "
                                     "'fall front|back|left|right' falls on purpose (get-up trials)")
    ("steer-bind", po::value<std::string>()->default_value("127.0.0.1"), "address the steering socket binds "
                                                                         "(0.0.0.0: every interface)")
    ("play", "play soccer (without --walk or a steering datagram): the team's striker dribbles the ball to "
             "the opponent goal, number 1 keeps goal, the others take positions for the play mode; teammates "
             "share their claims on the ball over say/hear")
    ("formation", "without --walk or a steering datagram: walk to the formation position (config/agent.yaml's "
                  "start pose of the unum, where the agent beams) and face the ball, from the world model")
    ("log-dir", po::value<std::string>(), "write DIR/agent.csv: a row per cycle (game time, play mode, the estimated "
                                          "pose and its SD, the ball, the motion, the walk's state, the head)")
    ("roboviz", po::value<std::string>()->implicit_value("127.0.0.1:32769"),
                "send RoboViz debug drawings (footsteps, ZMP, COM, the pose, ball and player estimates, the "
                "motion) to HOST:PORT every cycle (default when given alone: 127.0.0.1:32769); off without it")
    ("describe-params", "print every parameter (key, unit, default, range, meaning) and exit")
    ("write-default-params", po::value<std::string>(), "write agent.yaml, walk.yaml, walk_machine.yaml and motion.yaml with every "
                                                       "default into DIR and exit");
  // clang-format on
  po::variables_map vm;
  try {
    po::store(po::command_line_parser(join_walk_flag(argc, argv)).options(opts).run(), vm);
    po::notify(vm);
  } catch (const po::error& e) {
    throw UsageError(std::string(e.what()) + " (see --help)");
  }
  if (vm.count("help")) {
    std::cout << "Usage: strider-agent [options]\n\n" << opts
              << "\nExit status: 0 done (--cycles/--seconds), 1 session failed (reason on one line), 2 usage or "
                 "configuration error.\n";
    return 0;
  }
  if (vm.count("describe-params")) {
    std::cout << "# config/agent.yaml\n" << params::describe<agent::AgentConfig>() << "\n# params/walk.yaml\n"
              << params::describe<control::WalkParams>() << "\n# params/walk_machine.yaml\n"
              << params::describe<walk::WalkMachineParams>() << "\n# params/motion/motion.yaml\n"
              << params::describe<motion::MotionConfig>();
    return 0;
  }
  if (vm.count("write-default-params")) {
    const fs::path dir = vm["write-default-params"].as<std::string>();
    params::write_defaults<agent::AgentConfig>(dir / "agent.yaml");
    params::write_defaults<control::WalkParams>(dir / "walk.yaml");
    params::write_defaults<walk::WalkMachineParams>(dir / "walk_machine.yaml");
    params::write_defaults<motion::MotionConfig>(dir / "motion.yaml");
    return 0;
  }
  if (vm.count("sync") && vm.count("realtime")) throw UsageError("--sync and --realtime exclude each other");

  const fs::path config_file = vm["config"].as<std::string>();
  agent::AgentConfig config = params::load<agent::AgentConfig>(config_file);
  const fs::path config_dir = config_file.parent_path().empty() ? fs::path(".") : config_file.parent_path();
  const fs::path params_dir = vm.count("params") ? fs::path(vm["params"].as<std::string>()) : config_dir / ".." / "params";

  if (vm.count("host")) config.server.host = vm["host"].as<std::string>();
  if (vm.count("port")) config.server.port = vm["port"].as<int>();
  if (vm.count("team")) config.team = vm["team"].as<std::string>();
  if (vm.count("unum")) config.unum = vm["unum"].as<int>();
  for (std::size_t k = 0; k < config.robot_types.size(); ++k)
    if (config.robot_types[k] != std::floor(config.robot_types[k]))
      throw params::Error(config_file.string() + ": agent.robot_types[" + std::to_string(k) + "] = " +
                          std::to_string(config.robot_types[k]) + " is not a whole number in [0, 4]");
  if (config.unum >= 1 && config.unum <= 11)
    config.robot_type = static_cast<int>(config.robot_types[static_cast<std::size_t>(config.unum - 1)]);
  if (vm.count("type")) config.robot_type = vm["type"].as<int>();
  if (vm.count("sync")) config.server.mode = agent::SyncMode::Sync;
  if (vm.count("realtime")) config.server.mode = agent::SyncMode::Realtime;
  if (vm.count("read-timeout-s")) config.server.read_timeout_s = vm["read-timeout-s"].as<double>();
  if (config.server.port < 1 || config.server.port > 65535) throw UsageError("--port must be in [1, 65535]");
  if (config.unum < 0 || config.unum > 11) throw UsageError("--unum must be in [0, 11]");
  if (config.robot_type < 0 || config.robot_type > 4) throw UsageError("--type must be in [0, 4]");
  // The walk: --walk-params, else the type's own file in the parameter folder, else its walk.yaml.
  const fs::path walk_file = vm.count("walk-params") ? fs::path(vm["walk-params"].as<std::string>())
                                                     : walk::walk_file_for_type(params_dir, config.robot_type);
  const walk::WalkEngineConfig walk_config = walk::load_walk_engine_config(params_dir, walk_file);
  if (!(config.server.read_timeout_s > 0.0)) throw UsageError("--read-timeout-s must be positive");
  if (!team_name_valid(config.team))
    throw UsageError("team name '" + config.team + "' must be 1-32 characters without spaces or parentheses");

  agent::SessionLimits stop;
  if (vm.count("cycles")) {
    if (vm["cycles"].as<long long>() < 1) throw UsageError("--cycles must be at least 1");
    stop.cycles = vm["cycles"].as<long long>();
  }
  if (vm.count("seconds")) {
    if (!(vm["seconds"].as<double>() > 0.0)) throw UsageError("--seconds must be positive");
    stop.seconds = vm["seconds"].as<double>();
  }

  std::optional<walk::SteeringMessage> fixed;
  if (vm.count("walk"))
    fixed = agent::parse_walk_flag(vm["walk"].as<std::string>(), walk_config.walk.planners.footsteps,
                                   planning::step_period_s(walk_config.walk.planners), walk_file.string());
  std::optional<net::UdpCommandConfig> steer;
  if (vm.count("steer-port")) {
    const int p = vm["steer-port"].as<int>();
    if (p < 0 || p > 65535) throw UsageError("--steer-port " + std::to_string(p) + " is outside [0, 65535]");
    steer = net::UdpCommandConfig{vm["steer-bind"].as<std::string>(), static_cast<std::uint16_t>(p)};
  }

  const fs::path robot_file = fs::path(config.robot_file).is_absolute() ? fs::path(config.robot_file)
                                                                         : config_dir / config.robot_file;
  const robot::RobotModel model = robot::load_robot_model(robot_file, config.robot_type);
  policy::ResidualPolicy policy = policy::ResidualPolicy::from_file(
      vm.count("policy") ? std::optional<fs::path>(vm["policy"].as<std::string>())
                         : walk::resolve_policy_path(walk_config.machine.policy_file, params_dir));

  std::optional<net::UdpCommandListener> listener;
  if (steer) {
    listener.emplace(*steer);
    std::printf("strider-agent: steering on udp %s:%u\n", steer->bind_address.c_str(), static_cast<unsigned>(listener->port()));
    std::fflush(stdout);
  }
  agent::AgentTick tick = [&] {
    try {
      return agent::AgentTick(model, walk_config, std::move(policy), fixed, listener ? &*listener : nullptr, params_dir);
    } catch (const std::invalid_argument& e) {
      throw UsageError(e.what());  // inconsistent walk parameters
    }
  }();

  tick.set_formation(vm.count("formation") > 0);
  tick.set_play(vm.count("play") > 0);
  stop.interrupt = &g_stop_signal;
  std::optional<agent::CycleLog> log;
  if (vm.count("log-dir")) log.emplace(fs::path(vm["log-dir"].as<std::string>()));
  std::optional<agent::DebugDrawing> drawing;
  if (vm.count("roboviz")) drawing.emplace(parse_roboviz_flag(vm["roboviz"].as<std::string>()));
  const agent::SessionSummary s = agent::run_session(config, tick, stop, log ? &*log : nullptr, drawing ? &*drawing : nullptr);
  std::string steering = "off";
  if (listener)
    steering = std::to_string(tick.steering().accepted()) + " accepted, " + std::to_string(tick.steering_malformed()) +
               " malformed, " + std::to_string(tick.steering().stale()) + " stale";
  std::string emergency;
  if (s.emergencies > 0)
    emergency = " (last: " + std::string(walk::cause_name(s.last_emergency_cause)) + " at server time " +
                std::to_string(s.last_emergency_time_s) + " s)";
  const std::string why = s.signal ? std::string("stopped by ") + signal_name(*s.signal) + ", " : std::string();
  std::fprintf(stderr,
               "strider-agent: %sdone after %lld cycles (%lld perceptions failed to decode, %zu skipped, "
               "%lld passed over in the sync catch-up); "
               "last perception: torso tilt %.1f deg, foot force %.1f N; walk: %s, %llu steps, %llu emergencies%s; "
               "motion: %s, %llu falls, %llu get-ups, %llu stood up; steering: %s; player %s, %lld late cycles, answer after %.2f / %.2f / %.2f ms (median / 99th "
               "percentile / max)\n",
               why.c_str(), static_cast<long long>(s.cycles), static_cast<long long>(s.decode_failures),
               s.frames_skipped, static_cast<long long>(s.sync_passed_over), rad_to_deg(s.torso_tilt_rad),
               s.foot_force_z_n,
               std::string(walk::state_name(s.walk_state)).c_str(), static_cast<unsigned long long>(s.steps),
               static_cast<unsigned long long>(s.emergencies), emergency.c_str(),
               std::string(motion::motion_name(s.motion)).c_str(), static_cast<unsigned long long>(s.falls),
               static_cast<unsigned long long>(s.get_ups), static_cast<unsigned long long>(s.stood_up), steering.c_str(),
               s.unum ? std::to_string(*s.unum).c_str() : "unnumbered", static_cast<long long>(s.late_cycles),
               1e3 * s.think.quantile_s(0.5), 1e3 * s.think.quantile_s(0.99), 1e3 * s.think.max_s());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const UsageError& e) {
    std::fprintf(stderr, "strider-agent: %s\n", e.what());
    return kExitUsage;
  } catch (const params::Error& e) {
    std::fprintf(stderr, "strider-agent: %s\n", e.what());
    return kExitUsage;
  } catch (const robot::RobotModelError& e) {
    std::fprintf(stderr, "strider-agent: %s\n", e.what());
    return kExitUsage;
  } catch (const policy::PolicyFileError& e) {
    std::fprintf(stderr, "strider-agent: %s\n", e.what());
    return kExitUsage;
  } catch (const control::DareError& e) {
    std::fprintf(stderr, "strider-agent: %s\n", e.what());
    return kExitUsage;
  } catch (const net::NetError& e) {
    std::fprintf(stderr, "strider-agent: %s\n", e.what());
    return kExitSessionFailed;
  } catch (const agent::AgentError& e) {
    std::fprintf(stderr, "strider-agent: %s\n", e.what());
    return kExitSessionFailed;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "strider-agent: %s\n", e.what());
    return kExitSessionFailed;
  }
}
