// strider-agent: a SimSpark agent for the simulated NAO. For now it connects, creates the robot,
// inits, beams to its start pose and holds a standing posture; the walk replaces the tick later.
//
// Exit status: 0 when --cycles / --seconds is reached; 1 when the session fails (connection
// refused, dropped or silent; the reason on one line); 2 for a usage or configuration error.

#include <boost/program_options.hpp>

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <optional>
#include <string>

#include "agent.hpp"
#include "agent_config.hpp"
#include "strider/common/units.hpp"
#include "strider/net/net_error.hpp"
#include "strider/protocol/effector_command.hpp"
#include "strider/robot/robot_model.hpp"

namespace po = boost::program_options;
namespace fs = std::filesystem;
using namespace strider;

namespace {

constexpr int kExitSessionFailed = 1;
constexpr int kExitUsage = 2;

struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Joint limits and max speeds from the robot data.
control::JointServoLimits servo_limits(const robot::RobotModel& model) {
  control::JointServoLimits l;
  l.joint_count = model.joint_count();
  for (std::size_t i = 0; i < model.joint_count(); ++i) {
    const robot::Hinge& h = model.hinge(joint_at(i));
    l.lower_rad[i] = h.lower_rad;
    l.upper_rad[i] = h.upper_rad;
    l.max_speed_rad_s[i] = h.max_speed_rad_s;
  }
  return l;
}

bool team_name_valid(const std::string& team) {
  if (team.empty() || team.size() > protocol::kTeamNameCapacity) return false;
  for (char c : team)
    if (c <= ' ' || c > '~' || c == '(' || c == ')') return false;
  return true;
}

int run(int argc, char** argv) {
  po::options_description opts("strider-agent options");
  // clang-format off
  opts.add_options()
    ("help,h", "print this help and exit")
    ("host", po::value<std::string>(), "server host (default: agent.server.host)")
    ("port", po::value<int>(), "server agent port (default: agent.server.port)")
    ("team", po::value<std::string>(), "team name (default: agent.team)")
    ("unum", po::value<int>(), "player number 1-11, 0: the server picks (default: agent.unum)")
    ("type", po::value<int>(), "robot type 0-4 (default: agent.robot_type)")
    ("config", po::value<std::string>()->default_value("config/agent.yaml"), "deployment configuration")
    ("params", po::value<std::string>(), "parameter folder (default: ../params beside the config folder)")
    ("sync", "sync mode: every answer ends with (syn)")
    ("realtime", "real-time mode: no (syn)")
    ("cycles", po::value<long long>(), "stop after N cycles (exit 0)")
    ("seconds", po::value<double>(), "stop after S seconds of server time (exit 0)")
    ("read-timeout-s", po::value<double>(), "give up when the server is silent this long")
    ("describe-params", "print every parameter (key, unit, default, range, meaning) and exit")
    ("write-default-params", po::value<std::string>(), "write agent.yaml and posture.yaml with every default into DIR and exit");
  // clang-format on
  po::variables_map vm;
  try {
    po::store(po::parse_command_line(argc, argv, opts), vm);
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
    std::cout << "# config/agent.yaml\n" << params::describe<agent::AgentConfig>() << "\n# params/posture.yaml\n"
              << params::describe<agent::PostureParams>();
    return 0;
  }
  if (vm.count("write-default-params")) {
    const fs::path dir = vm["write-default-params"].as<std::string>();
    params::write_defaults<agent::AgentConfig>(dir / "agent.yaml");
    params::write_defaults<agent::PostureParams>(dir / "posture.yaml");
    return 0;
  }
  if (vm.count("sync") && vm.count("realtime")) throw UsageError("--sync and --realtime exclude each other");

  const fs::path config_file = vm["config"].as<std::string>();
  agent::AgentConfig config = params::load<agent::AgentConfig>(config_file);
  const fs::path config_dir = config_file.parent_path().empty() ? fs::path(".") : config_file.parent_path();
  const fs::path params_dir = vm.count("params") ? fs::path(vm["params"].as<std::string>()) : config_dir / ".." / "params";
  const agent::PostureParams posture = params::load<agent::PostureParams>(params_dir / "posture.yaml");

  if (vm.count("host")) config.server.host = vm["host"].as<std::string>();
  if (vm.count("port")) config.server.port = vm["port"].as<int>();
  if (vm.count("team")) config.team = vm["team"].as<std::string>();
  if (vm.count("unum")) config.unum = vm["unum"].as<int>();
  if (vm.count("type")) config.robot_type = vm["type"].as<int>();
  if (vm.count("sync")) config.server.mode = agent::SyncMode::Sync;
  if (vm.count("realtime")) config.server.mode = agent::SyncMode::Realtime;
  if (vm.count("read-timeout-s")) config.server.read_timeout_s = vm["read-timeout-s"].as<double>();
  if (config.server.port < 1 || config.server.port > 65535) throw UsageError("--port must be in [1, 65535]");
  if (config.unum < 0 || config.unum > 11) throw UsageError("--unum must be in [0, 11]");
  if (config.robot_type < 0 || config.robot_type > 4) throw UsageError("--type must be in [0, 4]");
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

  const fs::path robot_file = fs::path(config.robot_file).is_absolute() ? fs::path(config.robot_file)
                                                                         : config_dir / config.robot_file;
  const robot::RobotModel model = robot::load_robot_model(robot_file, config.robot_type);

  const agent::SessionSummary s = agent::run_session(config, posture, servo_limits(model), stop);
  std::fprintf(stderr,
               "strider-agent: done after %lld cycles (%lld perceptions failed to decode, %zu skipped); "
               "last perception: torso tilt %.1f deg, foot force %.1f N\n",
               static_cast<long long>(s.cycles), static_cast<long long>(s.decode_failures), s.frames_skipped,
               rad_to_deg(s.torso_tilt_rad), s.foot_force_z_n);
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
