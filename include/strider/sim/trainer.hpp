#pragma once
// Trainer commands: what a monitor (or a training harness) sends on rcssserver3d's
// monitor/trainer port, parsed into typed commands as the server's TrainerCommandParser reads
// them (see ../shared/simspark/FACTS.md, "Monitor / trainer port 3200"):
//
//   (agent (unum 1) (team Left) (pos x y z))         move rigidly, keep orientation
//   (agent (unum 1) (team Left) (move x y z ang))    also upright, yaw ang deg: 0 faces +y, -90 +x
//   (ball (pos x y z) (vel vx vy vz))                 either part optional
//   (playMode PlayOn)  (kickOff Left)  (dropBall)  (time 0)  (score (left 2) (right 1))
//   (kill (unum 1) (team Left))  (reqfullstate)  (killsim)
//
// One message may hold several commands; each top-level list is one. As on the server, a list
// whose name is not a command is skipped and counted (the server logs "Couldn't parse command"),
// a known command with missing or bad arguments does nothing (counted as rejected), and text
// that is not an S-expression at all is dropped whole (counted). The server's select, repos and
// getAck are not supported (counted as unknown).
//
// Units: metres, m/s, s; the angle of `move` is converted here to the robot's heading in
// radians (0 faces +x, counter-clockwise, as beam's rot), so both conventions live in one place.

#include <cstdint>
#include <optional>
#include <variant>
#include <vector>

#include <Eigen/Core>

#include "strider/protocol/perception.hpp"
#include "strider/sexp/sexp.hpp"

namespace strider::sim {

class World;

// The robot a command names: its uniform number and side, both required by the server.
struct TrainerAgent {
  int unum = 0;
  protocol::TeamSide side = protocol::TeamSide::Left;
  friend bool operator==(const TrainerAgent&, const TrainerAgent&) = default;
};

// (agent (unum N) (team T) [(pos x y z)] [(move x y z ang)]): pos is applied before move.
struct AgentCommand {
  TrainerAgent agent;
  std::optional<Eigen::Vector3d> pos_world_p_torso_m;   // (pos x y z)
  std::optional<Eigen::Vector3d> move_world_p_torso_m;  // (move x y z ang): the position
  double move_heading_rad = 0.0;  // (move ... ang) as a heading: deg_to_rad(ang + 90), 0 faces +x
};

// (ball [(pos x y z)] [(vel vx vy vz)])
struct BallCommand {
  std::optional<Eigen::Vector3d> world_p_ball_m;
  std::optional<Eigen::Vector3d> world_v_ball_m_s;
};

struct PlayModeCommand { protocol::PlayMode mode = protocol::PlayMode::BeforeKickOff; };
// (kickOff Left|Right|None); None: the server's choice (the left team).
struct KickOffCommand { protocol::TeamSide side = protocol::TeamSide::Left; };
struct DropBallCommand {};
struct KillCommand { TrainerAgent agent; };
struct RequestFullStateCommand {};
struct GameTimeCommand { double game_time_s = 0.0; };  // (time T), T >= 0
struct ScoreCommand { int left = 0; int right = 0; };   // both >= 0
struct KillSimCommand {};

using TrainerCommand = std::variant<AgentCommand, BallCommand, PlayModeCommand, KickOffCommand,
                                    DropBallCommand, KillCommand, RequestFullStateCommand,
                                    GameTimeCommand, ScoreCommand, KillSimCommand>;

struct TrainerCounters {
  std::uint32_t commands = 0;            // parsed into a TrainerCommand
  std::uint32_t unknown_commands = 0;    // a list whose name is no trainer command
  std::uint32_t rejected_commands = 0;   // a known command with missing or bad arguments
  std::uint32_t malformed_messages = 0;  // not an S-expression (unbalanced, truncated, ...)
  std::uint32_t unknown_agents = 0;      // applied to a (unum, team) no robot has
};

// Parses one monitor-port message, appending its commands to out (cleared first). The document
// is scratch space, reused across messages.
void parse_trainer_message(std::string_view message, sexp::Document& doc, std::vector<TrainerCommand>& out,
                           TrainerCounters& counters);

// What applying a command asks of the server beyond the World.
struct TrainerEffect {
  bool request_full_state = false;            // (reqfullstate): next monitor message is a full state
  bool quit = false;                          // (killsim)
  std::optional<std::size_t> remove_robot;    // (kill ...): the robot (World index) to disconnect
};

// Applies a command to the world (robot moves, ball, play mode, time, score). Commands naming a
// robot that does not exist do nothing and are counted.
TrainerEffect apply_trainer_command(const TrainerCommand& command, World& world, TrainerCounters& counters);

// The World index of the robot with that uniform number and side, if any.
std::optional<std::size_t> find_robot(const World& world, const TrainerAgent& agent);

}  // namespace strider::sim
