#pragma once
// The agent's tick: Perception (+ the play mode) -> EffectorCommand, one call per 20 ms cycle.
// It reads top to bottom like the cycle it runs:
//   drain the steering socket (if any) -> the walk request -> gate it by the play mode
//   -> the motion stage (motion/motion_stage.hpp): the walking engine (estimate, state machine,
//      planners, LQG, IK, policy, servo) while the robot is up; fall detection, get-up and the
//      walk's restart when it is down; the deliberate falls the `fall` datagram asks for; the
//      head's target (motion/head_control.hpp) from the last cycle's world state
//   -> the world model (world/world_model.hpp): the pose on the field and the ball, from vision,
//      the walk's odometry and the gyro. A beam (note_beam) sets its pose.
//
// The walk request, in this order of precedence:
//   1. the latest well-formed steering datagram (walk/steering.hpp), once one has arrived:
//      "walk VX VY TURN_RATE" walks with walk::command_from_steering's (X, Y, alpha) (scaled by
//      the footstep limits and the step period of params/walk.yaml); "stop" stands;
//   2. else the fixed command of --walk, if given (the same message as a datagram): walk with it;
//   3. else, with `play` (--play), the soccer player's request (behaviour/soccer.hpp: the role,
//      dribbling, positions for the play mode), and its claim on the ball said in its say slot;
//   4. else, with `formation` (--formation), walk to the formation position (the last beam's pose)
//      and face the ball (behaviour/go_to_pose.hpp), once the world model is sure of the pose;
//   5. else stand.
// Play-mode gate: the robot walks only in play modes that let it move (walk_allowed below);
// in BeforeKickOff, after a goal, at game over and before the first game state it stands (the
// engine finishes the step in progress, then stays Idle), and the request is kept for the next
// play mode that allows it.
//
// Allocation: the engine, the inbox and the listener's buffer are built before the first cycle;
// step() allocates nothing (tests/apps/agent counts operator new).

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string_view>

#include "strider/behaviour/go_to_pose.hpp"
#include "strider/behaviour/soccer.hpp"
#include "strider/motion/motion_config.hpp"
#include "strider/net/udp_command.hpp"
#include "strider/planning/footstep_planner.hpp"
#include "strider/policy/residual_policy.hpp"
#include "strider/protocol/effector_command.hpp"
#include "strider/protocol/perception.hpp"
#include "strider/robot/robot_model.hpp"
#include "strider/walk/steering.hpp"
#include "strider/walk/walk_engine.hpp"
#include "strider/world/world_model.hpp"

namespace strider::agent {

// The play modes in which the agent walks: every mode of a running game (PlayOn, kick-offs,
// kick-ins, corner / goal / free kicks, offside); not BeforeKickOff, GoalLeft / GoalRight
// (the server repositions the players), GameOver and Unknown (no game state seen yet).
bool walk_allowed(protocol::PlayMode mode);

// What the caller asks for before the play-mode gate.
struct WalkRequest {
  planning::WalkCommand command;
  bool walk = false;
};

class AgentTick {
 public:
  // `fixed` is the --walk command (nullopt: stand until steered). `steering` may be null (no
  // socket); it must outlive the tick. The motion stage's tuning and its motions come from
  // params_dir/motion/ (motion.yaml, the keyframe files). Throws what WalkEngine's constructor and
  // the motion files throw.
  AgentTick(const robot::RobotModel& model, const walk::WalkEngineConfig& config, policy::ResidualPolicy policy,
            std::optional<walk::SteeringMessage> fixed, net::UdpCommandListener* steering,
            const std::filesystem::path& params_dir);

  // One cycle. No heap allocation.
  const protocol::EffectorCommand& step(const protocol::Perception& perception, protocol::PlayMode mode);

  // The request of the last step, before the play-mode gate, and whether it was let through.
  const WalkRequest& request() const { return request_; }
  bool walking_allowed() const { return allowed_; }

  const walk::SteeringInbox& steering() const { return inbox_; }
  // Datagrams longer than net::kMaxSteeringDatagramBytes (ignored; counted with the malformed).
  std::uint64_t steering_oversized() const { return oversized_; }
  std::uint64_t steering_malformed() const { return inbox_.malformed() + oversized_; }

  const walk::WalkEngine& engine() const { return engine_; }
  const motion::MotionStage& motion() const { return motion_; }
  const world::WorldState& world() const { return world_.state(); }
  const motion::HeadTarget& head() const { return head_; }

  // The robot was beamed to (x, y, rot) of its team's frame (the beam command's); a right-team
  // player stands at the mirror image in the field frame. Sets the world model's pose.
  void note_beam(double x_m, double y_m, double rot_rad, bool right_team);
  // Walk to the formation position when nothing else is asked for (request order 4).
  void set_formation(bool on) { formation_ = on; }
  // Play soccer when no steering or --walk asks for something else (request order 3).
  void set_play(bool on) { play_ = on; }
  bool playing() const { return play_; }
  // The own team's name and number: the world model tells teammates from opponents by the name,
  // and its own body parts (the camera sees its feet and arms) by the number; the soccer player
  // speaks and listens under them.
  void set_team(std::string_view name, int unum);
  // The side the server gave the team (the GS's (team left|right)).
  void set_side(protocol::TeamSide side) { side_ = side; }
  // The player's formation position in its team's frame (the beam pose of its number).
  void set_home(double x_m, double y_m, double rot_rad) { player_.set_home({x_m, y_m, rot_rad}); }

  // The soccer player's decision of the last step (meaningful with set_play(true)).
  const behaviour::SoccerDecision& decision() const { return decision_; }
  // What to say this cycle (the soccer player's claim), if anything.
  const std::optional<protocol::SayText>& say() const { return decision_.say; }

 private:
  void drain_steering();
  void update_request(const protocol::Perception* perception, protocol::PlayMode mode);

  walk::WalkEngine engine_;
  walk::WalkEngine initial_engine_;  // the engine as built: a get-up restarts the walk from it
  motion::MotionConfig motion_config_;
  motion::MotionStage motion_;
  world::WorldModel world_;
  motion::HeadTarget head_;
  double time_s_ = 0.0;  // since the first step (the head's scan clock)
  bool formation_ = false;
  std::optional<world::Pose2> formation_target_;  // field frame, from the last beam
  behaviour::PoseFollower follower_;
  bool play_ = false;
  behaviour::SoccerPlayer player_;
  behaviour::SoccerDecision decision_;
  protocol::TeamName team_;
  int unum_ = 0;
  protocol::TeamSide side_ = protocol::TeamSide::Left;
  double game_time_s_ = 0.0;
  planning::FootstepParams footstep_limits_;
  double step_period_s_ = 0.0;
  std::optional<walk::SteeringMessage> fixed_;
  net::UdpCommandListener* listener_ = nullptr;
  walk::SteeringInbox inbox_;
  std::uint64_t oversized_ = 0;
  std::optional<Side> steered_kick_;  // a `kick` datagram's, asked for until taken ...
  double steered_kick_s_ = 0.0;       // ... or for this long
  WalkRequest request_;
  bool allowed_ = false;
};

}  // namespace strider::agent
