#include "strider/train/gae.hpp"

#include <stdexcept>

namespace strider::train {

void compute_gae(std::span<const double> rewards, std::span<const double> values, std::span<const StepEnd> ends,
                 double bootstrap_value, double gamma, double lambda, std::span<double> advantages,
                 std::span<double> returns) {
  const std::size_t n = rewards.size();
  if (values.size() != n || ends.size() != n || advantages.size() != n || returns.size() != n)
    throw std::invalid_argument("compute_gae: rewards, values, ends, advantages and returns must have the same size");
  double next_advantage = 0.0;
  double next_value = bootstrap_value;
  for (std::size_t k = n; k-- > 0;) {
    double v_next = next_value;
    double a_next = next_advantage;
    if (ends[k] == StepEnd::Terminal) {
      v_next = 0.0;
      a_next = 0.0;
    } else if (ends[k] == StepEnd::Truncated) {
      v_next = values[k];
      a_next = 0.0;
    }
    const double delta = rewards[k] + gamma * v_next - values[k];
    advantages[k] = delta + gamma * lambda * a_next;
    returns[k] = advantages[k] + values[k];
    next_advantage = advantages[k];
    next_value = values[k];
  }
}

}  // namespace strider::train
