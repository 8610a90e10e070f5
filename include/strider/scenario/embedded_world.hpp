#pragma once
// ScenarioWorld on the in-process embedded simulator (sim::World), no sockets: one robot, team
// Left, the agent's command handed to the world directly.

#include <cstdint>
#include <string_view>

#include "strider/protocol/perception_decoder.hpp"
#include "strider/scenario/world.hpp"
#include "strider/sim/world.hpp"

namespace strider::scenario {

// What the agent perceives: the simulator's exact values, or its perception as the server's
// wire text (two decimals: 0.01 deg joints, 0.01 deg/s gyro, 0.01 m FRP contact point) decoded
// again, i.e. exactly what an agent gets from a server.
enum class PerceptionPath { Exact, Wire };

class EmbeddedWorld final : public ScenarioWorld {
 public:
  // seed: the world's noise seed; noise: the server's beam and vision noise on or off; unum:
  // the robot's number in team Strider (its own body parts are labelled with it).
  EmbeddedWorld(const robot::RobotModel& model, std::uint64_t seed, bool noise = false,
                PerceptionPath path = PerceptionPath::Exact, int unum = 1);

  void place(double x_m, double y_m, double yaw_rad) override;
  void set_play_mode(protocol::PlayMode mode) override;
  void step(const protocol::EffectorCommand& command) override;
  const protocol::Perception& perception() const override;
  const GroundTruth& truth() const override { return truth_; }
  void push_torso(const Eigen::Vector3d& world_impulse_n_s) override;
  void place_ball(const Eigen::Vector3d& world_p_ball_m) override;
  const robot::RobotModel& model() const override;

  // Another robot of the same type, standing in the zero pose at (x, y) (its joints hold still
  // unless the caller commands it through world()); the ground truth lists it among the others.
  sim::RobotIndex add_robot(protocol::TeamSide side, std::string_view team, int unum, double x_m, double y_m,
                            double yaw_rad);
  sim::World& world() { return world_; }

 private:
  void read_truth();
  void read_perception();

  sim::World world_;
  PerceptionPath path_;
  protocol::PerceptionDecoder decoder_;
  protocol::Perception wire_;
  sim::RobotIndex robot_ = 0;
  GroundTruth truth_;
};

}  // namespace strider::scenario
