#pragma once
// Helpers for the TCP tests of strider-sim: a monitor that follows the scene with the test
// monitor client, and the rotation helpers its checks use.

#include <chrono>
#include <cmath>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "child_process.hpp"
#include "strider/net/connection.hpp"
#include "strider/net/net_error.hpp"
#include "test_monitor_client.hpp"

namespace server_test {

// The child processes (strider-sim, strider-agent) are tests/support/child_process.hpp's.
using Process = strider::testing::ChildProcess;

// A connection to the monitor port. rcssserver3d can open it a moment after the agent port that
// RealServer waits for (a test's monitor was refused once under load), so a refusal is retried
// for up to 10 s. (Probing the port first instead cost the server's first scene update to the
// real monitor its full state now and then.)
inline strider::net::Connection connect_monitor(std::uint16_t port) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  for (;;) {
    try {
      return strider::net::Connection("127.0.0.1", port, strider::net::ConnectionOptions{.read_timeout_s = 20.0});
    } catch (const strider::net::NetError& e) {
      if (e.kind() != strider::net::NetErrorKind::Refused || std::chrono::steady_clock::now() > deadline) throw;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
}

// A monitor client on the monitor port: keeps its scene up to date with every message.
class Monitor {
 public:
  explicit Monitor(std::uint16_t port) : conn_(connect_monitor(port)) {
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
