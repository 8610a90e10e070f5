#include "strider/train/stability_env.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

#include "strider/policy/residual_policy.hpp"
#include "strider/scenario/metrics.hpp"
#include "strider/walk/command.hpp"

namespace strider::train {

namespace {
// Standing after placement, before the episode: 1 s, or with command episodes on (the agent's
// start) a time drawn from [1, 3] s, as a robot stands between its beam and the kick-off.
constexpr double kSettle_s = 1.0, kSettleMax_s = 3.0;
constexpr std::uint64_t kWarmUpSalt = 0x3A7B11C0FFEEULL;  // the warm-up's length from the episode seed
constexpr std::uint64_t kSteeringSalt = 0x51EE41A6ULL;     // the course or steering choice, and the steering
constexpr std::uint64_t kPushSalt = 0x9D5E7A11ULL;         // the pushes
constexpr double kSegmentMin_s = 2.0, kSegmentMax_s = 5.0;  // as the command-tracking scenario's
}  // namespace

double stability_reward(double dx_m, double dy_m, double yaw_rad) {
  // eq. (11): r = max(v . o, 0) + k
  return std::max(dx_m * std::cos(yaw_rad) + dy_m * std::sin(yaw_rad), 0.0) + kAliveBonus;
}

double command_reward(double dx_m, double dy_m, double yaw_rad, double forward, double lateral) {
  const double n = std::hypot(forward, lateral);
  if (!(n > 1e-9)) return kAliveBonus;
  return stability_reward(dx_m, dy_m, yaw_rad + std::atan2(lateral, forward));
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
    : model_(model), config_(config), params_(params), course_(config_.walk.planners),
      step_period_s_(planning::step_period_s(config_.walk.planners)), steering_(kSegmentMin_s, kSegmentMax_s),
      yaw_window_(std::clamp<std::size_t>(static_cast<std::size_t>(std::lround(2.0 * step_period_s_ / kCycle_s)), 1,
                                          kYawHistory - 1)) {
  config_.machine.emergency.limits.enabled = config_.machine.emergency.limits.enabled && params_.walk_emergency;
}

void StabilityEnvironment::set_policy(const policy::Mlp& net) {
  net_.emplace(net);
  if (engine_) engine_->policy() = policy::ResidualPolicy(*net_);
}

double StabilityEnvironment::step_duration_s() const { return kCycle_s; }

void StabilityEnvironment::reset(std::uint64_t seed) {
  start_episode(seed);
  if (!(params_.warm_up_max_s > 0.0)) return;
  // Walk the course for a while with the mean action (exploration is zero after the start), so
  // that training also meets the states of later in an episode; an end on the way starts over
  // without it.
  std::mt19937_64 rng(seed ^ kWarmUpSalt);
  const double warm_up_s = std::uniform_real_distribution<double>(0.0, params_.warm_up_max_s)(rng);
  const long n = std::lround(warm_up_s / kCycle_s);
  for (long i = 0; i < n; ++i) {
    cycle();
    if (ended()) {
      start_episode(seed);
      return;
    }
  }
}

void StabilityEnvironment::reset_for_evaluation(std::uint64_t seed) { start_episode(seed); }

void StabilityEnvironment::cycle() {
  bool walking = true;
  if (steered_) {
    const walk::SteeringMessage& m = steering_.at(course_time_s_ + 1e-9);
    command_ = walk::command_from_steering(m, config_.walk.planners.footsteps, step_period_s_);
    walking = m.verb == walk::SteeringVerb::Walk;
  } else {
    command_ = course_.command(world_->truth());
  }
  engine_->set_command(command_, walking);
  world_->step(walk::tick_alone(*engine_, *servo_, world_->perception()));
  course_time_s_ += kCycle_s;
}

void StabilityEnvironment::maybe_push() {
  if (!(params_.push_rate_per_s > 0.0)) return;
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  if (unit(push_rng_) >= params_.push_rate_per_s * kCycle_s) return;
  const double size_n_s = params_.push_max_n_s * unit(push_rng_);
  const double direction_rad = 2.0 * std::numbers::pi * unit(push_rng_);
  world_->push_torso(size_n_s * Eigen::Vector3d(std::cos(direction_rad), std::sin(direction_rad), 0.0));
  ++pushes_;
}

double StabilityEnvironment::turn_penalty(const scenario::GroundTruth& now) {
  // Unwrapped: the last entry plus the wrapped change from it.
  const double prev = yaw_count_ == 0 ? now.yaw_rad() : yaw_history_[(yaw_count_ - 1) % kYawHistory];
  const double yaw = prev + scenario::angle_difference(now.yaw_rad(), prev);
  yaw_history_[yaw_count_ % kYawHistory] = yaw;
  ++yaw_count_;
  if (yaw_count_ <= yaw_window_) return 0.0;  // less than two steps recorded yet
  const double then = yaw_history_[(yaw_count_ - 1 - yaw_window_) % kYawHistory];
  const double rate = (yaw - then) / (static_cast<double>(yaw_window_) * kCycle_s);
  const double commanded = scenario::commanded_velocity(command_.step_length_m, command_.step_width_m,
                                                        command_.step_angle_rad, step_period_s_).yaw_rate_rad_s;
  return std::abs(rate - commanded);
}

bool StabilityEnvironment::ended() const {
  const scenario::GroundTruth& now = world_->truth();
  return scenario::stability_fell(now) || scenario::stability_frozen(now) ||
         engine_->telemetry().phase.state == walk::WalkState::Emergency;
}

void StabilityEnvironment::start_episode(std::uint64_t seed) {
  const scenario::CourseStart start = course_.reset(seed);
  std::mt19937_64 pick(seed ^ kSteeringSalt);
  steered_ = std::bernoulli_distribution(params_.command_fraction)(pick);
  push_rng_.seed(seed ^ kPushSalt);
  pushes_ = 0;
  yaw_count_ = 0;
  const std::uint64_t steering_seed = pick();
  // Of the steered episodes, corner_fraction jump between the range's corners (the command-changes scenario's draw).
  const bool corners = params_.corner_fraction > 0.0 && std::bernoulli_distribution(params_.corner_fraction)(pick);
  steering_.reset(steering_seed, corners ? scenario::corner_steering_message : scenario::random_steering_message);
  course_time_s_ = 0.0;
  command_ = {};
  engine_ = std::make_unique<walk::WalkEngine>(model_, config_,
                                               net_ ? policy::ResidualPolicy(*net_) : policy::ResidualPolicy());
  servo_.emplace(control::servo_limits(model_), config_.machine.servo);
  world_ = std::make_unique<scenario::EmbeddedWorld>(
      model_, seed, params_.noise, params_.wire_perception ? scenario::PerceptionPath::Wire : scenario::PerceptionPath::Exact);
  world_->place(start.x_m, start.y_m, start.yaw_rad);
  world_->set_play_mode(protocol::PlayMode::PlayOn);
  engine_->set_command({}, false);
  engine_->policy().set_exploration(policy::Action::Zero());
  const double settle_s =
      params_.command_fraction > 0.0 ? std::uniform_real_distribution<double>(kSettle_s, kSettleMax_s)(pick) : kSettle_s;
  const int n = static_cast<int>(std::lround(settle_s / kCycle_s));
  for (int i = 0; i < n; ++i) world_->step(walk::tick_alone(*engine_, *servo_, world_->perception()));
  elapsed_s_ = 0.0;
}

StepResult StabilityEnvironment::step(const Eigen::VectorXd& exploration, Eigen::Ref<Eigen::VectorXd> observation,
                                      Eigen::Ref<Eigen::VectorXd> action) {
  const scenario::GroundTruth& g = world_->truth();
  const double px = g.world_p_torso_m.x(), py = g.world_p_torso_m.y();
  exploration_ = exploration;
  engine_->policy().set_exploration(exploration_);
  maybe_push();
  cycle();
  observation = engine_->policy().last_observation();
  action = engine_->policy().last_action();

  const scenario::GroundTruth& now = world_->truth();
  const double dx = now.world_p_torso_m.x() - px, dy = now.world_p_torso_m.y() - py;
  StepResult r;
  if (steered_) {
    const scenario::Velocity c =
        scenario::commanded_velocity(command_.step_length_m, command_.step_width_m, command_.step_angle_rad, step_period_s_);
    r.reward = command_reward(dx, dy, now.yaw_rad(), c.forward_m_s, c.lateral_m_s);
  } else {
    r.reward = stability_reward(dx, dy, now.yaw_rad());
  }
  r.forward_m = r.reward - kAliveBonus;
  turn_error_rad_s_ = turn_penalty(now);
  r.reward -= params_.turn_error_weight * turn_error_rad_s_ * kCycle_s;
  elapsed_s_ += kCycle_s;
  if (ended())
    r.end = StepEnd::Terminal;
  else if (elapsed_s_ >= params_.episode_cap_s - 1e-9)
    r.end = StepEnd::Truncated;
  return r;
}

}  // namespace strider::train
