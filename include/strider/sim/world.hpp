#pragma once
// strider::sim::World: the embedded simulator. rcssserver3d 0.7.3's NAO on the same physics
// engine (ODE, double precision), stepped, sensed and driven as the server does it (see
// ../shared/simspark/FACTS.md and the source notes in src/sim/world.cpp):
//
//   one cycle (step()) = realize the actions that answered the PREVIOUS perception (hinge speeds,
//   beam, say), accelerometer sample, drag, collision (ground, other robots), one 0.02 s
//   dWorldStep, game clock, self-collision rule, then every robot's perceptors.
//
// So an action given with set_command() in answer to the perception stamped t first drives the
// step t+0.02 -> t+0.04 and first shows in the perception stamped t+0.04, as on the server.
//
// Frames. World = SimSpark's field frame (x towards the right goal, y left, z up). Ground truth
// is given both in Strider's robot axes (x forward, y left, z up: world_R_body) and in SimSpark's
// body axes (x right, y forward, z up: world_R_simspark, what the monitor's SLT matrices show).
// Yaw conventions: every yaw_rad in this API is the robot's heading, 0 = facing +x,
// counter-clockwise (beam's rot); move_agent() takes the trainer's `move` angle (0 faces +y,
// -90 faces +x) exactly as the trainer command does.
//
// No ODE type appears here (pimpl). Worlds are independent: many per process, each used by one
// thread at a time (different worlds from different threads are fine). Deterministic: the same
// options, seed and commands give the same trajectory bit for bit.

#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <stdexcept>
#include <string_view>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "strider/common/joints.hpp"
#include "strider/protocol/effector_command.hpp"
#include "strider/protocol/perception.hpp"
#include "strider/robot/robot_model.hpp"
#include "strider/sim/referee.hpp"

namespace strider::sim {

struct WorldOptions {
  std::uint64_t seed = 1;     // beam and vision noise (and the camera's calibration offset)
  bool beam_noise = true;     // server default: uniform +-0.05 m, +-10 deg
  bool vision_noise = true;   // server default (RestrictedVisionPerceptor addNoise true)
  // dWorldQuickStep instead of dWorldStep: NOT what the server does, and on this model (tiny
  // hip/ankle spheres, joint CFM 1e-8) the iterative solver does not converge: the robot cannot
  // stand (it collapses while settling, at 20 to 1000 iterations) and ODE may end in a NaN state
  // (step() then throws SimulationError). Kept for experiments and the benchmark only.
  bool fast = false;
  int quickstep_iterations = 20;  // only with fast (ODE's default)
  bool vision = true;         // See every third cycle (off: never, saves time in learners)
  bool auto_disable = true;   // ODE auto-disable as on the server (off only for experiments)
};

// ODE reported an internal error (a degenerate, NaN state). Seen only with the fast solver, on
// which this model does not stand (see WorldOptions::fast); the world is unusable afterwards.
class SimulationError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Index of a robot in its world, in the order of add_robot().
using RobotIndex = std::size_t;

// ---- the self-collision rule's box test -------------------------------------------------------
// A box collider as SoccerRuleAspect tests it, in single precision as the server holds it: the
// centre, the axes (columns: the body's Right, Up, Forward, i.e. its SimSpark x, y, z, in the
// world) and the half extents along them.
struct SelfCollisionBox {
  Eigen::Vector3f world_p_m = Eigen::Vector3f::Zero();
  Eigen::Matrix3f world_R_box = Eigen::Matrix3f::Identity();
  Eigen::Vector3f half_extent_m = Eigen::Vector3f::Zero();
};

// SelfCollisionsTolerance (naosoccersim.rb:106; read at the first BeforeKickOff update, so the
// code's default 0 never applies in a game).
inline constexpr float kSelfCollisionTolerance_m = 0.04f;

// BoxCollider::CheckCollisions (boxcollider.cpp:94-134), literally and in float: the 15 axes of
// the separating-axis test (3 + 3 face normals, 9 cross products) are NOT normalised, and L
// separates when |d.L| + tol > sum_i |h_ai (A_i.L)| + sum_k |h_bk (B_k.L)|. So the boxes collide
// only if they overlap by more than tol along each face normal and by more than tol / sin(angle)
// along each edge axis; boxes with any parallel pair of axes (L = 0) never collide.
bool self_collision_boxes_collide(const SelfCollisionBox& a, const SelfCollisionBox& b,
                                  float tolerance_m = kSelfCollisionTolerance_m);

// Two boxes of one robot that the self-collision rule found colliding, the earlier one in the
// server's scene order first (as its ANALYSECOLLISIONS line names them).
struct SelfCollisionPair {
  robot::BodyId first = robot::BodyId::Torso;
  robot::BodyId second = robot::BodyId::Torso;
};

inline constexpr std::size_t kMaxRobots = 22;
inline constexpr std::size_t kMaxContactsPerRobot = 64;

// One body's ground truth.
struct BodyState {
  Eigen::Vector3d world_p_m = Eigen::Vector3d::Zero();          // body centre (= centre of mass)
  Eigen::Matrix3d world_R_body = Eigen::Matrix3d::Identity();   // Strider axes (x fwd, y left)
  Eigen::Matrix3d world_R_simspark = Eigen::Matrix3d::Identity();  // SimSpark axes (x right, y fwd)
  Eigen::Vector3d world_v_m_s = Eigen::Vector3d::Zero();
  Eigen::Vector3d world_w_rad_s = Eigen::Vector3d::Zero();
  bool enabled = true;  // false while ODE's auto-disable has frozen the body
};

// A contact point of the last step (robot body against the ground or another robot).
struct ContactState {
  robot::BodyId body = robot::BodyId::Torso;
  Eigen::Vector3d world_p_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d world_normal = Eigen::Vector3d::UnitZ();
  double depth_m = 0.0;
  Eigen::Vector3d world_force_n = Eigen::Vector3d::Zero();  // on the body, from the step's solution
};

struct RobotTruth {
  std::array<BodyState, robot::kBodyCount> body{};   // indexed by BodyId (toes: type 4 only)
  std::size_t body_count = 0;
  JointArray<double> joint_angle_rad{};               // exact (ODE) hinge angles
  JointArray<double> joint_rate_rad_s{};
  std::array<ContactState, kMaxContactsPerRobot> contact{};
  std::size_t contact_count = 0;
  Eigen::Vector3d world_p_com_m = Eigen::Vector3d::Zero();
};

class World {
 public:
  explicit World(WorldOptions options = {});
  ~World();
  World(World&&) noexcept;
  World& operator=(World&&) noexcept;
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  const WorldOptions& options() const;

  // ---- robots -------------------------------------------------------------------------------
  // Creates a robot as the server's (scene ...) does: zero pose, torso at (0, -1, 1.5), facing
  // +y (the body frame of the model file), mid-air, no team yet. Its first perception is ready
  // at once. At most kMaxRobots.
  RobotIndex add_robot(const robot::RobotModel& model);
  // Removes the robot (an agent that left or was killed); the robots after it move down one
  // index. Its uniform number becomes free.
  void remove_robot(RobotIndex r);
  std::size_t robot_count() const;
  const robot::RobotModel& model(RobotIndex r) const;
  int robot_type(RobotIndex r) const;

  // (init (unum N)(teamname T)) as the server does it: the uniform number (0: the next free one
  // of that team), the team, and the move to the team's next start slot (left: (-14.2,
  // 9.2 - 1.2 k, 0.4) facing +x; right: mirrored, facing -x), velocities zeroed. The next
  // perception carries (unum N) (team side) once. Returns the uniform number.
  // The referee's rules apply (referee.hpp): a robot it refuses gets 0, no side and falls from
  // above the centre.
  int init_robot(RobotIndex r, protocol::TeamSide side, std::string_view team_name, int unum = 0);
  // The same with the side chosen by the team name, as the server chooses it.
  Admission init_robot(RobotIndex r, std::string_view team_name, int unum);
  const Referee& referee() const;
  std::optional<protocol::TeamSide> team_side(RobotIndex r) const;
  int unum(RobotIndex r) const;

  // Every joint at 0 (exactly), every velocity 0, the torso centre at world_p_torso_m, upright,
  // heading yaw_rad (0 faces +x). The robot is awake; its commanded speeds are cleared.
  void reset_zero_pose(RobotIndex r, const Eigen::Vector3d& world_p_torso_m, double yaw_rad);

  // Trainer (agent ... (pos x y z)): moves every body rigidly so the torso centre lands at
  // world_p_torso_m, orientation kept, velocities zeroed, joints unchanged. Does not wake a
  // frozen robot (as on the server).
  void move_agent_pos(RobotIndex r, const Eigen::Vector3d& world_p_torso_m);
  // Trainer (agent ... (move x y z ang)): rotates every body about the torso centre by
  // RotZ(ang) * R_torso^-1 (so the torso ends upright with yaw ang: 0 faces +y, -90 faces +x),
  // puts the torso centre at world_p_torso_m, velocities zeroed, joints unchanged.
  void move_agent(RobotIndex r, const Eigen::Vector3d& world_p_torso_m, double ang_deg);

  // ---- actions ------------------------------------------------------------------------------
  // The robot's answer to its current perception. Realized at the start of the step after the
  // next one (one cycle of latency, as on the server). Hinge speeds persist on the joint until
  // commanded again; joints not marked in send_hinge keep their speed.
  void set_command(RobotIndex r, const protocol::EffectorCommand& command);
  // The same from the agent's raw text ("(he1 0.5)(lae3 -1)(syn)"), read as the server reads it
  // (garbage and unknown effectors ignored). Returns false if the text was not well-formed.
  bool set_command_text(RobotIndex r, std::string_view agent_message);
  // The command already in flight: realized at the start of the NEXT step (what set_command in
  // the previous cycle would have left). For restoring a recorded state mid-stream.
  void set_pending_command(RobotIndex r, const protocol::EffectorCommand& command);
  bool set_pending_command_text(RobotIndex r, std::string_view agent_message);

  // ---- pushes -------------------------------------------------------------------------------
  // A force (N, world frame) at the body's centre, or at a world point, for the next step only.
  void apply_force(RobotIndex r, robot::BodyId body, const Eigen::Vector3d& world_force_n);
  void apply_force_at(RobotIndex r, robot::BodyId body, const Eigen::Vector3d& world_force_n,
                      const Eigen::Vector3d& world_point_m);
  // An impulse (N s, world frame) at the body's centre: changes its velocity now by J / m
  // (realised as a force J / 0.02 s over the next step).
  void apply_impulse(RobotIndex r, robot::BodyId body, const Eigen::Vector3d& world_impulse_n_s);

  // ---- the game -----------------------------------------------------------------------------
  // In-process the caller runs the game: it sets the play mode; game time runs (0.02 s a cycle)
  // outside BeforeKickOff and GameOver. The self-collision rule applies to the robots on a team
  // whenever the game is not paused: in every play mode except BeforeKickOff and Goal_Left/Right
  // (so also in GameOver, where its clock stands still); a pause ends every freeze and forgets
  // the rule's timers.
  void set_play_mode(protocol::PlayMode mode);
  protocol::PlayMode play_mode() const;
  void set_game_time(double game_time_s);
  double game_time_s() const;
  void set_score(int left, int right);
  // Simulation time (s since the world started, double precision, 0.02 s a step).
  double sim_time_s() const;
  std::uint64_t cycle() const;
  // Sets the cycle counter (sim time = cycle * 0.02); vision comes on cycles divisible by 3.
  void set_cycle(std::uint64_t cycle);

  // The ball (ball.rsg: 0.026 kg, radius 0.042 m, its drag and bouncy contact), a body of the
  // world: set_ball puts it at rest at a point, set_ball_velocity gives it a velocity.
  void set_ball(const Eigen::Vector3d& world_p_ball_m);
  void set_ball_velocity(const Eigen::Vector3d& world_v_ball_m_s);
  Eigen::Vector3d ball() const;
  Eigen::Vector3d ball_velocity() const;

  // ---- one cycle ----------------------------------------------------------------------------
  // Throws SimulationError if ODE reports an internal error (fast solver only, in practice).
  void step();

  // ---- reading ------------------------------------------------------------------------------
  // The robot's perception after the last step (or after add_robot), SI units, Strider axes.
  const protocol::Perception& perception(RobotIndex r) const;
  // The same as the server's wire text (two decimals, scene-graph order).
  std::string_view perception_text(RobotIndex r);
  const RobotTruth& truth(RobotIndex r) const;
  // True while ODE has every body of the robot disabled (auto-disable).
  bool frozen(RobotIndex r) const;
  // Seconds left of the self-collision freeze of a joint (0: not frozen), in game time.
  double joint_freeze_s(RobotIndex r, JointId j) const;
  // Seconds left before the rule can freeze the joint again: a freeze (1 s) is followed by 2 s of
  // immunity, so 3 s at the freeze; 0 once the rule's next check may freeze it.
  double joint_freeze_immunity_s(RobotIndex r, JointId j) const;
  // The box pairs found colliding by the last step's rule check (empty while paused).
  std::span<const SelfCollisionPair> self_collisions(RobotIndex r) const;

 private:
  friend void bare_ode_step(World& world);
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// For the benchmark: ODE's own share of a cycle (ground collision, one dWorldStep, contact joints
// emptied), without actions, drag, sensors or game rules.
void bare_ode_step(World& world);

}  // namespace strider::sim
