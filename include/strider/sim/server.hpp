#pragma once
// strider::sim::Server: the embedded simulator behind rcssserver3d's two TCP ports, so that an
// agent or a monitor written for the real server talks to it unchanged (FACTS.md, "Framing and
// handshake" and "Monitor / trainer port 3200"):
//
// Agent port (3100). A connection gets nothing until it sends (scene rsg/agent/nao/nao_hetero.rsg
// T) or (scene rsg/agent/nao/nao.rsg): that creates a robot of type T (0 for nao.rsg) and its
// first perception is sent at once. (init (unum N)(teamname NAME)) gives it a number and a side
// (the first team name ever seen is Left, the second Right) and moves it to its start slot.
// From then on every cycle sends each robot its perception; whatever the agent sends is read as
// effectors. A connection that closes (or is (kill ...)ed) loses its robot; the server goes on.
//
// Cycle. Real-time mode: one step every 20 ms (50 Hz) whatever the agents do. Sync mode: the
// server steps once every agent with a robot has answered with (syn) (a new robot's first 3
// cycles need no answer, the 4th waits for one at most 1 s), as fast as they answer. Unlike the
// real server, nothing waits forever: an agent silent for agent_timeout_s in sync mode is
// disconnected, and with no robot at all a sync-mode server paces itself at 50 Hz instead of
// free-running.
//
// Monitor port (3200). Each new monitor gets a full state at once, then an update every
// monitor_interval_cycles cycles (1: every cycle; 2: every 0.04 s as the server); it may send
// trainer commands (trainer.hpp) at any time; (reqfullstate) makes the next message to every
// monitor a full state; (killsim) ends run().
//
// Single-threaded: run() owns the sockets and the World. stop may be set from a signal handler.

#include <atomic>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>

#include "strider/sim/trainer.hpp"
#include "strider/sim/world.hpp"

namespace strider::sim {

enum class StepMode : std::uint8_t { RealTime, Sync };

struct ServerOptions {
  std::string bind_address = "127.0.0.1";  // loopback by default
  std::uint16_t agent_port = 3100;         // 0: an ephemeral port (see Server::agent_port())
  std::uint16_t monitor_port = 3200;
  StepMode mode = StepMode::RealTime;      // rcssserver3d's default
  int monitor_interval_cycles = 1;         // 2: every second cycle, like the server
  double agent_timeout_s = 10.0;           // sync mode: disconnect an agent silent this long
  std::filesystem::path robot_model_path;  // config/robots/nao.yaml
  WorldOptions world;
};

struct ServerStats {
  std::uint64_t cycles = 0;
  std::uint64_t agents_connected = 0;    // connections ever accepted on the agent port
  std::uint64_t agents_dropped = 0;      // closed, reset, killed or timed out
  std::uint64_t agents_timed_out = 0;
  std::uint64_t monitors_connected = 0;
  std::uint64_t monitor_messages = 0;
  std::uint64_t ignored_agent_messages = 0;  // not S-expressions, scene errors, a second init
  std::uint64_t inits_refused = 0;           // by the referee: a third team, a taken number, type limits
  TrainerCounters trainer;
  double busy_s = 0.0;                   // wall time spent in run()
};

enum class StopReason : std::uint8_t { KillSim, Stopped };

class Server {
 public:
  // Loads the robot model, binds both ports; throws std::runtime_error (naming the address and
  // port, or the model file) on failure.
  explicit Server(ServerOptions options);
  ~Server();
  Server(const Server&) = delete;
  Server& operator=(const Server&) = delete;

  std::uint16_t agent_port() const;
  std::uint16_t monitor_port() const;

  // Runs cycles until (killsim) arrives or stop becomes true (checked at least every 20 ms).
  StopReason run(const std::atomic<bool>& stop);

  const ServerStats& stats() const;
  const World& world() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace strider::sim
