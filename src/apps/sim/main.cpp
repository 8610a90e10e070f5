// strider-sim: the embedded simulator as a server on rcssserver3d's ports, so that agents,
// monitors and trainer scripts written for the real server work unchanged (see
// include/strider/sim/server.hpp). Headless; loopback unless --bind says otherwise.
//
//   strider-sim [--agent-port 3100] [--server-port 3200] [--sync] [--bind 127.0.0.1]
//               [--seed N] [--no-noise] [--fast] [--monitor-every-second-cycle]
//
// Prints one line once both ports listen ("strider-sim: agent port N, monitor port M, ...");
// ends on (killsim) from a monitor, or on SIGINT/SIGTERM, with exit status 0.

#include <csignal>
#include <cstdio>
#include <iostream>
#include <string>

#include <boost/program_options.hpp>

#include "strider/sim/server.hpp"

namespace {

std::atomic<bool> g_stop{false};
static_assert(std::atomic<bool>::is_always_lock_free, "the signal handler needs a lock-free flag");

extern "C" void on_signal(int) { g_stop.store(true); }

}  // namespace

int main(int argc, char** argv) {
  namespace po = boost::program_options;
  strider::sim::ServerOptions o;
  std::uint16_t agent_port = 3100;
  std::uint16_t server_port = 3200;
  std::uint64_t seed = 1;
  std::string robots = STRIDER_DEFAULT_ROBOTS;
  std::string ignored;

  po::options_description desc("strider-sim options");
  desc.add_options()
      ("help,h", "print this help")
      ("agent-port", po::value(&agent_port)->default_value(3100), "agent port (rcssserver3d's flag); 0: any free port")
      ("server-port", po::value(&server_port)->default_value(3200), "monitor/trainer port (rcssserver3d's flag); 0: any free port")
      ("bind", po::value(&o.bind_address)->default_value("127.0.0.1"), "address to listen on (0.0.0.0: every interface)")
      ("sync", "sync mode: step when every agent has sent (syn) (default: real time, 50 Hz)")
      ("agent-timeout-s", po::value(&o.agent_timeout_s)->default_value(10.0), "sync mode: drop an agent silent this long")
      ("seed", po::value(&seed)->default_value(1), "seed of the beam and vision noise")
      ("no-noise", "no beam and no vision noise")
      ("fast", "dWorldQuickStep instead of the server's exact dWorldStep")
      ("monitor-every-second-cycle", "monitor updates every 0.04 s, as the server (default: every cycle)")
      ("robots", po::value(&robots), "robot description (default: the repository's config/robots/nao.yaml)")
      ("script-path", po::value(&ignored), "accepted for rcssserver3d compatibility, ignored")
      ("init-script-prefix", po::value(&ignored), "accepted for rcssserver3d compatibility, ignored");
  po::variables_map vm;
  try {
    po::store(po::parse_command_line(argc, argv, desc), vm);
    po::notify(vm);
  } catch (const std::exception& e) {
    std::cerr << "strider-sim: " << e.what() << "\n" << desc;
    return 2;
  }
  if (vm.count("help")) {
    std::cout << desc;
    return 0;
  }
  o.agent_port = agent_port;
  o.monitor_port = server_port;
  o.mode = vm.count("sync") ? strider::sim::StepMode::Sync : strider::sim::StepMode::RealTime;
  o.monitor_interval_cycles = vm.count("monitor-every-second-cycle") ? 2 : 1;
  o.robot_model_path = robots;
  o.world.seed = seed;
  o.world.fast = vm.count("fast") > 0;
  if (vm.count("no-noise")) {
    o.world.beam_noise = false;
    o.world.vision_noise = false;
  }

  struct sigaction sa {};
  sa.sa_handler = on_signal;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
  std::signal(SIGPIPE, SIG_IGN);

  try {
    strider::sim::Server server(o);
    std::printf("strider-sim: agent port %u, monitor port %u, %s mode%s\n", server.agent_port(), server.monitor_port(),
                o.mode == strider::sim::StepMode::Sync ? "sync" : "real-time", o.world.fast ? ", fast solver" : "");
    std::fflush(stdout);
    const strider::sim::StopReason why = server.run(g_stop);
    const auto& s = server.stats();
    std::printf("strider-sim: %s after %llu cycles (%.0f cycles/s), %llu agents connected, %llu dropped\n",
                why == strider::sim::StopReason::KillSim ? "killsim" : "stopped",
                static_cast<unsigned long long>(s.cycles), s.busy_s > 0 ? static_cast<double>(s.cycles) / s.busy_s : 0.0,
                static_cast<unsigned long long>(s.agents_connected), static_cast<unsigned long long>(s.agents_dropped));
    std::fflush(stdout);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "strider-sim: %s\n", e.what());
    return 1;
  }
  return 0;
}
