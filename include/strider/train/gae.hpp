#pragma once
// Generalized Advantage Estimation (Schulman et al., "High-dimensional continuous control using
// generalized advantage estimation"; paper, section 6: gamma 0.99, lambda 0.95) over one
// environment's rollout, in plain C++ (no libtorch), so it can be checked by hand.
//
//   delta_t = r_t + gamma * V_next(t) - V(s_t)
//   A_t     = delta_t + gamma * lambda * A_{t+1}   (A_{t+1} = 0 where the episode ended at t)
//   R_t     = A_t + V(s_t)                          (the value target)
// with V_next(t) = 0 where the episode ended at t by a terminal state (the robot fell), V(s_t)
// where it was truncated (time cap, restart at a checkpoint: the observation after the cut is
// never seen, so the value of the last one stands in for it), and bootstrap_value after the last
// step of a rollout that did not end an episode.

#include <cstdint>
#include <span>

namespace strider::train {

enum class StepEnd : std::uint8_t {
  Continue,   // the episode goes on
  Terminal,   // the episode ended in a terminal state (value 0 after it)
  Truncated,  // the episode was cut (time cap): bootstrapped from the last value
};

// advantages and returns must have rewards.size() elements; values and ends too.
void compute_gae(std::span<const double> rewards, std::span<const double> values, std::span<const StepEnd> ends,
                 double bootstrap_value, double gamma, double lambda, std::span<double> advantages,
                 std::span<double> returns);

}  // namespace strider::train
