#pragma once
// The training environment of the paper's section 8.3: the `stability` scenario
// (scenario/scenario.hpp) stepped one cycle at a time on the in-process embedded simulator,
// through the walking engine and its residual-policy hook (the agent's own Mlp acts).
//
// An episode: the scenario's own course (scenario/stability_course.hpp): the robot is placed at
// a random point of the 2 m square around the field's centre with a random heading and stands
// 1 s (not part of the episode); then it walks the walk's forward command (its tuned X, Y and
// alpha, planning::forward_command); outside the
// square and not facing its centre (within 15 deg) it turns at a random |alpha| in
// [30, 60] deg/s, either way, until it faces the centre or is back inside. The episode ends
// (Terminal) where the scenario's would (stability_course.hpp: the torso centre below 0.3 m, or
// joints under the server's self-collision freeze; measured, a stage-1 policy stood frozen to
// the 60 s cap in 4 of 100 episodes before the freeze ended them) or when the walk enters its
// Emergency state, or (Truncated) at the time cap.
// The Emergency ends it because the walk stops stepping there and crouches until it has
// settled: a policy rewarded for staying alive learns to trip it and stand (measured: 19 s of
// a 25 s episode in Emergency after 0.5M steps of stage 2) instead of walking. With
// StabilityEnvParams::walk_emergency false the walk's trigger is off instead, and only the fall
// ends an episode, as in the paper.
// With StabilityEnvParams::warm_up_max_s > 0 a training episode (reset) starts after the robot
// has walked the course for a time drawn from [0, warm_up_max_s] with the policy's mean action,
// so that training meets the states of later in an episode too (the shipped stage-1 policy's
// episodes end at 0.21 per minute of episode time in their first 20 s and 2.26 from 30 s on,
// strider-scenario stability, 500 uncapped episodes of the paper's rule); an end during the
// warm-up starts the episode over without one. Evaluations (reset_for_evaluation) always start
// at the start.
//
// With StabilityEnvParams::command_fraction > 0 that share of the episodes (chosen by the
// episode's seed, evaluations alike) starts the same way but is steered by random commands
// (scenario/random_steering.hpp: the command-tracking scenario's distribution, 2-5 s each) as
// the agent's steering gives them, instead of the course, and every episode then stands 1-3 s
// before it starts; corner_fraction of those jump between the range's corners instead
// (scenario::corner_steering_message, the command-changes scenario's draw). wire_perception and
// noise give the perception a server would send.
// With StabilityEnvParams::push_rate_per_s > 0 the torso is pushed at random times of the
// episode (a cycle holds a push with probability rate x 0.02 s), a horizontal impulse of uniform
// size up to push_max_n_s from a uniform direction, drawn from the episode's seed.
// With StabilityEnvParams::turn_error_weight w > 0 the reward adds -w |omega - omega_c| 0.02 s,
// omega the torso's yaw rate over the last two step periods (a left and a right step: the gait's
// yaw sway averages out over them), omega_c the command's (the course's or the steering's).
//
// Observation: the 67 values of policy/layout.hpp the hook built this cycle. Action: the 9
// outputs (8 arm residuals + COM height offset) the hook applied this cycle.
// Reward, eq. (11): r = max(v . o, 0) + k, v = P_t - P_{t-1} the torso's displacement on the
// ground over the cycle, o the torso's heading unit vector after it, k = 0.01. In a command
// episode o is the commanded direction of travel instead (the commanded forward and sideways
// velocity turned by the torso's heading); a command without translation (a stop, a turn in
// place) earns k alone.

#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <random>

#include "strider/policy/mlp.hpp"
#include "strider/robot/robot_model.hpp"
#include "strider/scenario/embedded_world.hpp"
#include "strider/scenario/random_steering.hpp"
#include "strider/scenario/stability_course.hpp"
#include "strider/train/ppo.hpp"
#include "strider/walk/walk_engine.hpp"

namespace strider::train {

inline constexpr double kAliveBonus = 0.01;         // eq. (11): k

// eq. (11) for one cycle: displacement (dx, dy) on the ground, heading yaw_rad.
double stability_reward(double dx_m, double dy_m, double yaw_rad);
// eq. (11) along the commanded direction of travel: (forward, lateral) in the robot frame (any
// scale; k alone when both are 0).
double command_reward(double dx_m, double dy_m, double yaw_rad, double forward, double lateral);

// The action scales of a stage (ActionSpec for the trainer): arm slots arm_residual_scale_rad,
// the COM slot com_height_scale_m in stage 2 and 0 (inactive) in stage 1.
ActionSpec stability_action_spec(const StabilityEnvParams& p);

class StabilityEnvironment final : public Environment {
 public:
  StabilityEnvironment(const robot::RobotModel& model, const walk::WalkEngineConfig& config,
                       const StabilityEnvParams& params);

  void set_policy(const policy::Mlp& net) override;
  // With StabilityEnvParams::warm_up_max_s > 0 the episode starts after a warm-up on the course.
  void reset(std::uint64_t seed) override;
  void reset_for_evaluation(std::uint64_t seed) override;  // never a warm-up
  StepResult step(const Eigen::VectorXd& exploration, Eigen::Ref<Eigen::VectorXd> observation,
                  Eigen::Ref<Eigen::VectorXd> action) override;
  double step_duration_s() const override;

  double time_s() const { return elapsed_s_; }
  walk::WalkState walk_state() const { return engine_->telemetry().phase.state; }
  double torso_height_m() const { return world_->truth().world_p_torso_m.z(); }
  const scenario::GroundTruth& truth() const { return world_->truth(); }
  std::size_t frozen_joints() const { return world_->truth().frozen_joints; }
  int pushes() const { return pushes_; }  // this episode's so far
  double last_turn_error_rad_s() const { return turn_error_rad_s_; }  // |omega - omega_c| over the last two steps (0 early on)
  bool steered() const { return steered_; }  // this episode follows random commands
  const planning::WalkCommand& command() const { return command_; }  // the last cycle's

 private:
  void start_episode(std::uint64_t seed);  // place, stand (1 s, or 1-3 s), episode time 0
  void cycle();                            // one cycle: the course's or the steering's command, the walk, the world
  void maybe_push();                       // this cycle's push, if the draw gives one
  double turn_penalty(const scenario::GroundTruth& now);  // records the yaw; |omega - omega_c| (0 early on)
  bool ended() const;                      // the episode's Terminal condition holds now

  const robot::RobotModel& model_;
  walk::WalkEngineConfig config_;
  StabilityEnvParams params_;
  std::unique_ptr<scenario::EmbeddedWorld> world_;  // a fresh world per episode, as the scenario does
  std::optional<policy::Mlp> net_;
  std::unique_ptr<walk::WalkEngine> engine_;
  std::optional<control::JointServo> servo_;  // the walk's targets to hinge speeds, afresh each episode
  scenario::StabilityCourse course_;
  double step_period_s_;          // the walk's, for the steering's commands and their velocity
  scenario::RandomSteering steering_;
  bool steered_ = false;         // this episode follows steering_, not course_
  planning::WalkCommand command_;  // this cycle's
  double course_time_s_ = 0.0;   // since the start, the warm-up included
  policy::Action exploration_ = policy::Action::Zero();
  double elapsed_s_ = 0.0;
  std::mt19937_64 push_rng_;  // the pushes' times, sizes and directions, from the episode's seed
  int pushes_ = 0;
  // The torso's unwrapped yaw over the last kYawHistory cycles (a ring), for the turn term.
  static constexpr std::size_t kYawHistory = 32;
  std::array<double, kYawHistory> yaw_history_{};
  std::size_t yaw_count_ = 0;       // cycles recorded this episode
  std::size_t yaw_window_ = 1;      // cycles in two step periods, at most kYawHistory - 1
  double turn_error_rad_s_ = 0.0;  // the last step()'s
};

}  // namespace strider::train
