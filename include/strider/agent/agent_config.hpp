#pragma once
// strider-agent's deployment file, declared once through the schema (common/params.hpp):
//   config/agent.yaml  what a deployment changes: server, team, robot type, timeouts, start poses
// The walk's tuning is the walk stage's (params/walk.yaml, params/walk_machine.yaml).

#include <array>
#include <cstddef>
#include <string>

#include "strider/common/params.hpp"

namespace strider::agent {

inline constexpr std::size_t kTeamSize = 11;

enum class SyncMode { Sync, Realtime };

struct ServerConfig {
  std::string host;
  int port = 0;
  SyncMode mode = SyncMode::Sync;
  double connect_timeout_s = 0.0;
  double read_timeout_s = 0.0;
  double write_timeout_s = 0.0;
  bool keep_newest = false;
  double sync_catch_up_s = 0.0;  // sync mode: the server silence that ends the catch-up after init; 0: none
};

// Where each player beams in BeforeKickOff (and after a goal), indexed by unum - 1; the team's
// own half (the server mirrors the right team).
struct StartPoses {
  std::array<double, kTeamSize> x_m{};
  std::array<double, kTeamSize> y_m{};
  std::array<double, kTeamSize> rot_rad{};
};

struct AgentConfig {
  ServerConfig server;
  std::string team;
  int unum = 0;  // 0: the server picks
  int robot_type = 0;       // the type when unum is 0 (the server picks the number)
  // The type of each player, indexed by unum - 1: the server fields at most 7 robots of one
  // type per team, at least 3 types in a team of 11, and no two types above 9 together.
  std::array<double, kTeamSize> robot_types{};
  std::string rsg;         // scene file sent with (scene ...)
  std::string robot_file;  // robot description, relative to the config file's folder
  StartPoses start;
};
void declare_params(params::Block& root, AgentConfig& c);

}  // namespace strider::agent
