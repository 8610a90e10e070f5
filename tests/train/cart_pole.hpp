#pragma once
// A cart-pole for the trainer's tests (Barto, Sutton and Anderson 1983, the classic constants):
// a pole hinged on a cart on a track; the action pushes the cart with F = 10 N * clamp(a, -1, 1).
// Explicit Euler at 0.02 s. Reward 1 per step; the episode ends (Terminal) when the pole leans
// more than 12 deg or the cart leaves |x| <= 2.4 m, and is truncated after max_steps.
// The policy (the agent's Mlp, as in the walk environment) runs inside.

#include <cmath>
#include <memory>
#include <numbers>
#include <optional>
#include <random>

#include "strider/common/params.hpp"
#include "strider/policy/mlp.hpp"
#include "strider/train/ppo.hpp"

namespace strider::train::testing {

class CartPole final : public Environment {
 public:
  explicit CartPole(int max_steps = 200) : max_steps_(max_steps) {}

  void set_policy(const policy::Mlp& net) override {
    net_.emplace(net);
    ws_ = policy::MlpWorkspace(*net_);
  }
  void reset(std::uint64_t seed) override {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(-0.05, 0.05);
    for (double& v : s_) v = u(rng);
    steps_ = 0;
  }
  StepResult step(const Eigen::VectorXd& exploration, Eigen::Ref<Eigen::VectorXd> observation,
                  Eigen::Ref<Eigen::VectorXd> action) override {
    Eigen::VectorXd obs(4);
    for (int i = 0; i < 4; ++i) obs[i] = s_[static_cast<std::size_t>(i)];
    Eigen::VectorXd y(1);
    policy::forward(*net_, obs, ws_, y);
    y += exploration;
    observation = obs;
    action = y;
    advance(10.0 * std::clamp(y[0], -1.0, 1.0));
    ++steps_;
    StepResult r;
    r.reward = 1.0;
    if (std::abs(s_[2]) > 12.0 * std::numbers::pi / 180.0 || std::abs(s_[0]) > 2.4)
      r.end = StepEnd::Terminal;
    else if (steps_ >= max_steps_)
      r.end = StepEnd::Truncated;
    return r;
  }
  double step_duration_s() const override { return kDt_s; }

 private:
  static constexpr double kDt_s = 0.02, kGravity = 9.8, kCartMass = 1.0, kPoleMass = 0.1, kHalfLength = 0.5;

  void advance(double force) {
    const double x_dot = s_[1], theta = s_[2], theta_dot = s_[3];
    const double total = kCartMass + kPoleMass, pml = kPoleMass * kHalfLength;
    const double c = std::cos(theta), s = std::sin(theta);
    const double temp = (force + pml * theta_dot * theta_dot * s) / total;
    const double theta_acc = (kGravity * s - c * temp) / (kHalfLength * (4.0 / 3.0 - kPoleMass * c * c / total));
    const double x_acc = temp - pml * theta_acc * c / total;
    s_[0] += kDt_s * x_dot;
    s_[1] += kDt_s * x_acc;
    s_[2] += kDt_s * theta_dot;
    s_[3] += kDt_s * theta_acc;
  }

  int max_steps_;
  int steps_ = 0;
  std::array<double, 4> s_{};  // x, x_dot, theta, theta_dot
  std::optional<policy::Mlp> net_;
  policy::MlpWorkspace ws_;
};

// The paper's settings, but for a small task: 4 environments, a larger step size.
inline TrainConfig cart_pole_config(int steps_per_update, int environments, int threads) {
  TrainConfig c = params::defaults<TrainConfig>();
  c.ppo.steps_per_update = steps_per_update;
  c.ppo.learning_rate = 1e-3;
  c.ppo.init_log_std = 0.0;
  c.run.environments = environments;
  c.run.threads = threads;
  c.run.seed = 5;
  c.run.checkpoint_every_updates = 4;
  return c;
}

inline ActionSpec cart_pole_action() { return {Eigen::VectorXd::Ones(1)}; }

inline EnvironmentFactory cart_poles() {
  return [](std::size_t) { return std::make_unique<CartPole>(200); };
}

}  // namespace strider::train::testing
