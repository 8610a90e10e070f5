#pragma once
// First-order lag (low-pass) filter, tau * dy/dt + y = x, discretised by backward Euler:
//   y(k) = y(k-1) + alpha * (x(k) - y(k-1)),   alpha = dt / (tau + dt).
// Its unit-step response is y(k) = 1 - (1 - alpha)^k (exact for the discrete filter; it tends to
// the continuous 1 - exp(-t / tau) as dt / tau -> 0). tau = 0 passes the input through.
// Used for the COM velocity (paper, section 4.1: "its velocity can be obtained from its
// position's derivative, followed by a first-order lag filter").

#include <Eigen/Core>

namespace strider::estimation {

constexpr double lag_alpha(double time_constant_s, double dt_s) {
  return dt_s / (time_constant_s + dt_s);
}

template <int N>
struct LagFilter {
  Eigen::Matrix<double, N, 1> value = Eigen::Matrix<double, N, 1>::Zero();
  bool initialised = false;

  // One sample. The first sample initialises the output to the input (no start-up transient).
  const Eigen::Matrix<double, N, 1>& step(const Eigen::Matrix<double, N, 1>& input, double alpha) {
    if (!initialised) {
      value = input;
      initialised = true;
    } else {
      value += alpha * (input - value);
    }
    return value;
  }
  void reset() {
    value.setZero();
    initialised = false;
  }
};

}  // namespace strider::estimation
