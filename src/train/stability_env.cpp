#include "strider/train/stability_env.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "strider/common/units.hpp"
#include "strider/planning/walk_params.hpp"
#include "strider/policy/residual_policy.hpp"
#include "strider/scenario/metrics.hpp"

namespace strider::train {

namespace {
constexpr double kHalfSquare_m = 1.0;  // the 2 m square around the field's centre
constexpr double kSettle_s = 1.0;      // standing after placement, before the episode
constexpr double kFacing_rad = 15.0 * std::numbers::pi / 180.0;
}  // namespace

double stability_reward(double dx_m, double dy_m, double yaw_rad) {
  // eq. (11): r = max(v . o, 0) + k
  return std::max(dx_m * std::cos(yaw_rad) + dy_m * std::sin(yaw_rad), 0.0) + kAliveBonus;
}

ActionSpec stability_action_spec(const StabilityEnvParams& p) {
  ActionSpec s;
  s.scale = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(policy::kActionSize));
  for (std::size_t i = 0; i < policy::kArmResidualCount; ++i)
    s.scale[static_cast<Eigen::Index>(i)] = p.arm_residual_scale_rad;
  s.scale[static_cast<Eigen::Index>(policy::index(policy::ActionSlot::ComHeightOffset))] =
      p.stage == TrainStage::ArmsComHeight ? p.com_height_scale_m : 0.0;
  return s;
}

StabilityEnvironment::StabilityEnvironment(const robot::RobotModel& model, const walk::WalkEngineConfig& config,
                                           const StabilityEnvParams& params)
    : model_(model), config_(config), params_(params) {
  full_step_m_ = config_.walk.planners.footsteps.max_step_length_m;
  max_alpha_rad_ = config_.walk.planners.footsteps.max_step_angle_rad;
  step_period_s_ = planning::step_period_s(config_.walk.planners);
}

void StabilityEnvironment::set_policy(const policy::Mlp& net) {
  net_.emplace(net);
  if (engine_) engine_->policy() = policy::ResidualPolicy(*net_);
}

double StabilityEnvironment::step_duration_s() const { return kCycle_s; }

void StabilityEnvironment::reset(std::uint64_t seed) {
  rng_.seed(seed);
  std::uniform_real_distribution<double> u(-kHalfSquare_m, kHalfSquare_m), heading(-std::numbers::pi, std::numbers::pi);
  const double x = u(rng_), y = u(rng_), yaw = heading(rng_);
  engine_ = std::make_unique<walk::WalkEngine>(model_, config_,
                                               net_ ? policy::ResidualPolicy(*net_) : policy::ResidualPolicy());
  world_ = std::make_unique<scenario::EmbeddedWorld>(model_, seed, false);
  world_->place(x, y, yaw);
  world_->set_play_mode(protocol::PlayMode::PlayOn);
  engine_->set_command({}, false);
  engine_->policy().set_exploration(policy::Action::Zero());
  const int n = static_cast<int>(std::lround(kSettle_s / kCycle_s));
  for (int i = 0; i < n; ++i) world_->step(engine_->tick(world_->perception()));
  elapsed_s_ = 0.0;
  turning_ = false;
  alpha_rad_ = 0.0;
}

StepResult StabilityEnvironment::step(const Eigen::VectorXd& exploration, Eigen::Ref<Eigen::VectorXd> observation,
                                      Eigen::Ref<Eigen::VectorXd> action) {
  // The stability scenario's command (scenario.cpp, run_stability).
  const scenario::GroundTruth& g = world_->truth();
  const double px = g.world_p_torso_m.x(), py = g.world_p_torso_m.y();
  const bool outside = std::abs(px) > kHalfSquare_m || std::abs(py) > kHalfSquare_m;
  const bool facing = std::abs(scenario::angle_difference(std::atan2(-py, -px), g.yaw_rad())) < kFacing_rad;
  if (!turning_ && outside && !facing) {
    std::uniform_real_distribution<double> rate(deg_to_rad(30.0), deg_to_rad(60.0));
    std::bernoulli_distribution sign(0.5);
    turning_ = true;
    // alpha per two steps for the turn rate (footstep_planner.hpp)
    alpha_rad_ = std::clamp(rate(rng_) * 2.0 * step_period_s_, 0.0, max_alpha_rad_) * (sign(rng_) ? 1.0 : -1.0);
  }
  if (turning_ && (facing || !outside)) turning_ = false;
  engine_->set_command({full_step_m_, 0.0, turning_ ? alpha_rad_ : 0.0}, true);

  exploration_ = exploration;
  engine_->policy().set_exploration(exploration_);
  world_->step(engine_->tick(world_->perception()));
  observation = engine_->policy().last_observation();
  action = engine_->policy().last_action();

  const scenario::GroundTruth& now = world_->truth();
  const double dx = now.world_p_torso_m.x() - px, dy = now.world_p_torso_m.y() - py;
  StepResult r;
  r.reward = stability_reward(dx, dy, now.yaw_rad());
  r.forward_m = r.reward - kAliveBonus;
  elapsed_s_ += kCycle_s;
  if (now.world_p_torso_m.z() < kEpisodeEndHeight_m || engine_->telemetry().phase.state == walk::WalkState::Emergency)
    r.end = StepEnd::Terminal;
  else if (elapsed_s_ >= params_.episode_cap_s - 1e-9)
    r.end = StepEnd::Truncated;
  return r;
}

}  // namespace strider::train
