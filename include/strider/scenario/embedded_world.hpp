#pragma once
// ScenarioWorld on the in-process embedded simulator (sim::World), no sockets: one robot, team
// Left, the agent's command handed to the world directly.

#include <cstdint>

#include "strider/scenario/world.hpp"
#include "strider/sim/world.hpp"

namespace strider::scenario {

class EmbeddedWorld final : public ScenarioWorld {
 public:
  // seed: the world's noise seed; noise: the server's beam and vision noise on or off.
  EmbeddedWorld(const robot::RobotModel& model, std::uint64_t seed, bool noise = false);

  void place(double x_m, double y_m, double yaw_rad) override;
  void set_play_mode(protocol::PlayMode mode) override;
  void step(const protocol::EffectorCommand& command) override;
  const protocol::Perception& perception() const override;
  const GroundTruth& truth() const override { return truth_; }
  void push_torso(const Eigen::Vector3d& world_impulse_n_s) override;
  const robot::RobotModel& model() const override;

  sim::World& world() { return world_; }

 private:
  void read_truth();

  sim::World world_;
  sim::RobotIndex robot_ = 0;
  GroundTruth truth_;
};

}  // namespace strider::scenario
