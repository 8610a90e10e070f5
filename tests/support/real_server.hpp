#pragma once
// The league's own server, rcssserver3d (built by scripts/build-rcssserver3d.sh into a cache
// folder), as a test's child process: sync mode (rcssserver3d-sync) or competition mode
// (rcssserver3d-match), on two free loopback ports, beam noise off and a monitor message every
// cycle. A fresh server per test (its single-precision clock loses resolution as it runs).
//
// Where it is: $STRIDER_RCSSSERVER3D, else the build's STRIDER_RCSSSERVER3D (CMake cache,
// default ${XDG_CACHE_HOME:-~/.cache}/strider/rcssserver3d). A test on it starts with
// STRIDER_REQUIRE_REAL_SERVER(): without the server it is skipped, or fails where
// STRIDER_REQUIRE_RCSSSERVER3D=1 (scripts/test.sh, CI).

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <thread>

#include "child_process.hpp"

#ifndef STRIDER_RCSSSERVER3D
#define STRIDER_RCSSSERVER3D ""
#endif

namespace strider::testing {

inline std::filesystem::path rcssserver3d_prefix() {
  if (const char* env = std::getenv("STRIDER_RCSSSERVER3D"); env != nullptr && *env != '\0') return env;
  return STRIDER_RCSSSERVER3D;
}

inline bool rcssserver3d_available() {
  const std::filesystem::path p = rcssserver3d_prefix();
  return !p.empty() && std::filesystem::exists(p / "bin" / "rcssserver3d-sync");
}

inline bool rcssserver3d_required() {
  const char* env = std::getenv("STRIDER_REQUIRE_RCSSSERVER3D");
  return env != nullptr && std::string(env) == "1";
}

#define STRIDER_REQUIRE_REAL_SERVER()                                                                        \
  do {                                                                                                       \
    if (!::strider::testing::rcssserver3d_available()) {                                                     \
      if (::strider::testing::rcssserver3d_required())                                                       \
        FAIL() << "rcssserver3d not found in '" << ::strider::testing::rcssserver3d_prefix().string()        \
               << "' (scripts/build-rcssserver3d.sh builds it)";                                            \
      GTEST_SKIP() << "rcssserver3d not built (scripts/build-rcssserver3d.sh); set STRIDER_RCSSSERVER3D";    \
    }                                                                                                        \
  } while (false)

// A loopback TCP port nobody listens on now (the kernel's choice; free again once closed).
inline std::uint16_t free_tcp_port() {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  if (fd < 0) throw std::runtime_error("socket failed");
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  a.sin_port = 0;
  socklen_t len = sizeof a;
  if (::bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0 ||
      ::getsockname(fd, reinterpret_cast<sockaddr*>(&a), &len) != 0) {
    ::close(fd);
    throw std::runtime_error("bind to a free port failed");
  }
  ::close(fd);
  return ntohs(a.sin_port);
}

// Whether something accepts TCP connections on the loopback port (the connection is closed).
inline bool accepts(std::uint16_t port) {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  if (fd < 0) return false;
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  a.sin_port = htons(port);
  const bool ok = ::connect(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0;
  ::close(fd);
  return ok;
}

class RealServer {
 public:
  enum class Mode { Sync, Match };

  // Starts the server; its output goes to output_dir (stdout.txt, stderr.txt: the server's log,
  // where the self-collision fouls appear). Throws if it does not listen within 60 s.
  explicit RealServer(Mode mode = Mode::Sync, const std::filesystem::path& output_dir = default_dir()) {
    std::filesystem::create_directories(output_dir);
    for (int attempt = 0; attempt < 3; ++attempt) {
      agent_port_ = free_tcp_port();
      monitor_port_ = free_tcp_port();
      if (agent_port_ == monitor_port_) continue;
      const std::string script = (rcssserver3d_prefix() / "bin" / (mode == Mode::Sync ? "rcssserver3d-sync" : "rcssserver3d-match")).string();
      process_ = std::make_unique<ChildProcess>(
          std::vector<std::string>{"/usr/bin/env", "SIMSPARK_NO_BEAM_NOISE=1", "SIMSPARK_MONITOR_STEP=0.02", script,
                                   "--agent-port", std::to_string(agent_port_), "--server-port",
                                   std::to_string(monitor_port_)},
          output_dir);
      const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
      // The agent port opens last (the monitor port is bound first); probing it costs the
      // server one connect and close of an agent that never sent a scene.
      while (process_->running() && std::chrono::steady_clock::now() < deadline) {
        if (accepts(agent_port_)) return;
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
      }
      process_.reset();
    }
    throw std::runtime_error("rcssserver3d did not start (see " + output_dir.string() + ")");
  }

  std::uint16_t agent_port() const { return agent_port_; }
  std::uint16_t monitor_port() const { return monitor_port_; }
  std::string log() const { return process_->out() + process_->err(); }
  bool running() { return process_->running(); }

  static std::filesystem::path default_dir() {
    return std::filesystem::temp_directory_path() / ("strider-rcssserver3d-" + std::to_string(::getpid()) + "-" +
                                                     std::to_string(counter()++));
  }

 private:
  static int& counter() {
    static int n = 0;
    return n;
  }
  std::unique_ptr<ChildProcess> process_;
  std::uint16_t agent_port_ = 0;
  std::uint16_t monitor_port_ = 0;
};

}  // namespace strider::testing
