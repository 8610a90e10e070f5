#pragma once
// The scenario stage's world interface: what a scenario needs from a simulator, whichever it is
// (the in-process embedded simulator, or a SimSpark server over its agent and monitor ports):
// place the robot, set the play mode, step one cycle (the agent's command in, its next
// perception out), read the ground truth, push the torso.

#include <array>
#include <cstddef>

#include <Eigen/Core>

#include "strider/protocol/effector_command.hpp"
#include "strider/protocol/perception.hpp"
#include "strider/robot/robot_model.hpp"

namespace strider::scenario {

// Ground truth of the robot after the last step (field frame: x towards the right goal, y left,
// z up; Strider's body axes x forward, y left, z up).
struct GroundTruth {
  double time_s = 0.0;                                        // simulation time
  Eigen::Vector3d world_p_torso_m = Eigen::Vector3d::Zero();  // torso centre
  Eigen::Matrix3d world_R_torso = Eigen::Matrix3d::Identity();
  std::array<Eigen::Vector3d, robot::kBodyCount> world_p_body_m{};  // by BodyId
  std::size_t body_count = 0;                                 // 0: only the torso is known
  Eigen::Vector3d world_p_com_m = Eigen::Vector3d::Zero();
  bool has_com = false;
  // Joints under the server's self-collision freeze this cycle (sim/world.hpp: two overlapping
  // boxes of the robot stop their joints for 1 s). Known to the embedded world only; 0 elsewhere.
  std::size_t frozen_joints = 0;

  // The ball and the other robots (their torso centres), as the world tells them: the embedded
  // world from its bodies, a server from the monitor's scene.
  bool has_ball = false;
  Eigen::Vector3d world_p_ball_m = Eigen::Vector3d::Zero();
  struct OtherRobot {
    protocol::TeamSide side = protocol::TeamSide::Left;
    int unum = 0;                          // 0: the server gave it no number yet
    Eigen::Vector3d world_p_torso_m = Eigen::Vector3d::Zero();
  };
  static constexpr std::size_t kMaxOtherRobots = 21;
  std::array<OtherRobot, kMaxOtherRobots> others{};
  std::size_t other_count = 0;

  // Heading of the torso's x axis on the ground (0 = +x, counter-clockwise).
  double yaw_rad() const;
  // Angle between the torso's z axis and the vertical.
  double tilt_rad() const;
  // Standing: the torso within 0.5 rad of upright and more than 0.22 m above the ground.
  bool upright() const;
};

class ScenarioWorld {
 public:
  virtual ~ScenarioWorld() = default;

  // Puts the robot at rest in the zero pose (every joint 0), torso upright at the ground point
  // (x, y), heading yaw_rad (0 faces +x), feet on the ground.
  virtual void place(double x_m, double y_m, double yaw_rad) = 0;
  virtual void set_play_mode(protocol::PlayMode mode) = 0;
  // One cycle: the command answers the current perception(); the world advances 0.02 s.
  virtual void step(const protocol::EffectorCommand& command) = 0;
  virtual const protocol::Perception& perception() const = 0;
  virtual const GroundTruth& truth() const = 0;
  // An impulse (N s, field frame) at the torso's centre, applied over the next step.
  virtual void push_torso(const Eigen::Vector3d& world_impulse_n_s) = 0;
  // Puts the ball at rest at a point (field frame); the truth shows it after the next step.
  virtual void place_ball(const Eigen::Vector3d& world_p_ball_m) = 0;
  virtual const robot::RobotModel& model() const = 0;
};

}  // namespace strider::scenario
