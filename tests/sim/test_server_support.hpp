#pragma once
// Helpers for the TCP tests of strider-sim: child processes with bounded waits, a scripted agent
// and a monitor that follows the scene with the test monitor client.

#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "strider/net/connection.hpp"
#include "strider/net/net_error.hpp"
#include "test_monitor_client.hpp"

extern char** environ;

namespace server_test {

// A child process whose stdout the test reads; killed (SIGKILL) on destruction if still running.
class Process {
 public:
  explicit Process(const std::vector<std::string>& argv) {
    int fds[2];
    if (pipe(fds) != 0) throw std::runtime_error("pipe failed");
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_adddup2(&actions, fds[1], STDOUT_FILENO);
    posix_spawn_file_actions_addclose(&actions, fds[0]);
    std::vector<char*> args;
    for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    const int rc = posix_spawn(&pid_, args[0], &actions, nullptr, args.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    close(fds[1]);
    out_fd_ = fds[0];
    if (rc != 0) throw std::runtime_error("cannot start " + argv[0]);
  }
  ~Process() {
    if (running()) {
      ::kill(pid_, SIGKILL);
      wait_exit(5.0);
    }
    close(out_fd_);
  }
  Process(const Process&) = delete;
  Process& operator=(const Process&) = delete;

  // The next line of stdout within timeout_s (without the newline), or nothing.
  std::optional<std::string> read_line(double timeout_s) {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
    for (;;) {
      if (const auto nl = buffer_.find('\n'); nl != std::string::npos) {
        std::string line = buffer_.substr(0, nl);
        buffer_.erase(0, nl + 1);
        return line;
      }
      const auto left = std::chrono::duration<double>(deadline - std::chrono::steady_clock::now()).count();
      if (left <= 0) return std::nullopt;
      pollfd p{out_fd_, POLLIN, 0};
      if (poll(&p, 1, static_cast<int>(left * 1000) + 1) <= 0) continue;
      char buf[512];
      const ssize_t n = read(out_fd_, buf, sizeof buf);
      if (n <= 0) return std::nullopt;
      buffer_.append(buf, static_cast<std::size_t>(n));
    }
  }

  bool running() {
    if (exited_) return false;
    int status = 0;
    if (waitpid(pid_, &status, WNOHANG) == pid_) {
      exited_ = true;
      status_ = status;
      return false;
    }
    return true;
  }

  // The exit status within timeout_s: the code if it exited, 128 + signal if killed.
  std::optional<int> wait_exit(double timeout_s) {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
    while (running()) {
      if (std::chrono::steady_clock::now() > deadline) return std::nullopt;
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    if (WIFEXITED(status_)) return WEXITSTATUS(status_);
    if (WIFSIGNALED(status_)) return 128 + WTERMSIG(status_);
    return std::nullopt;
  }

  void signal(int sig) { ::kill(pid_, sig); }

 private:
  pid_t pid_ = 0;
  int out_fd_ = -1;
  std::string buffer_;
  bool exited_ = false;
  int status_ = 0;
};

// A monitor client on the monitor port: keeps its scene up to date with every message.
class Monitor {
 public:
  explicit Monitor(std::uint16_t port)
      : conn_("127.0.0.1", port, strider::net::ConnectionOptions{.read_timeout_s = 20.0}) {
    next();  // the full state the server sends at once
  }

  // Reads the next message into the scene; returns true if it was a full state.
  bool next() {
    const std::string_view msg = conn_.receive();
    last_ = std::string(msg);
    if (last_.find("(RSG 0 1)") != std::string::npos) {
      scene_ = monitor_client::read_full_state(last_);
      return true;
    }
    monitor_client::apply_update(scene_, last_);
    return false;
  }

  // Reads until a full state arrives (at most max_messages).
  void until_full_state(int max_messages = 200) {
    for (int i = 0; i < max_messages; ++i)
      if (next()) return;
    throw std::runtime_error("no full state");
  }

  // Reads what has already been sent (the server, in sync mode, then waits for its agents).
  void catch_up(double quiet_s = 0.1) {
    for (;;) {
      try {
        const std::string_view msg = conn_.receive(quiet_s);
        last_ = std::string(msg);
      } catch (const strider::net::NetError& e) {
        if (e.kind() == strider::net::NetErrorKind::Timeout) return;
        throw;
      }
      if (last_.find("(RSG 0 1)") != std::string::npos)
        scene_ = monitor_client::read_full_state(last_);
      else
        monitor_client::apply_update(scene_, last_);
    }
  }

  void send(std::string_view commands) { conn_.send(commands); }

  double game_time_s() const { return std::stod(scene_.header.at("time").at(0)); }
  std::vector<monitor_client::RobotView> robots() const { return monitor_client::find_robots(scene_); }
  const monitor_client::Scene& scene() const { return scene_; }
  const std::string& last_message() const { return last_; }

 private:
  strider::net::Connection conn_;
  monitor_client::Scene scene_;
  std::string last_;
};

// Angle between two rotations, degrees.
inline double rotation_angle_deg(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  const Eigen::AngleAxisd d(Eigen::Quaterniond(a.transpose() * b).normalized());
  return std::fabs(d.angle()) * 180.0 / M_PI;
}

// The rotation part of a received SLT, re-orthonormalised (it is printed with six digits).
inline Eigen::Matrix3d rotation_of(const Eigen::Matrix4f& slt) {
  return Eigen::Quaterniond(Eigen::Matrix3d(slt.topLeftCorner<3, 3>().cast<double>())).normalized().toRotationMatrix();
}

}  // namespace server_test
