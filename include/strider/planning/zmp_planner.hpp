#pragma once
// The ZMP planner (paper, section 5, second planner), eq. (7):
//   r_zmp(t) = f_i                                  for 0 <= t < T_ss,
//   r_zmp(t) = f_i + L_s (t - T_ss) / T_ds          for T_ss <= t < T_ss + T_ds,
// with L_s = f_{i+1} - f_i (step length and width, (L_sx, L_sy)) and t the time in the step.
// T_ds = 0 (the paper's setting, the default) makes the ZMP jump to f_{i+1} at the end of the
// step. Positions are in the same frame as the footsteps (world/odometry).

namespace strider::planning {

struct ZmpParams {
  double single_support_s = 0.2;  // T_ss
  double double_support_s = 0.0;  // T_ds

  [[nodiscard]] double step_period_s() const { return single_support_s + double_support_s; }
};

struct Point2 {
  double x_m = 0.0;
  double y_m = 0.0;
};

struct ZmpInput {
  double t_s = 0.0;   // time in the step
  Point2 support;     // f_i
  Point2 next;        // f_{i+1}
};

// eq. (7). Pure, allocation-free.
[[nodiscard]] Point2 plan_zmp(const ZmpInput& in, const ZmpParams& p);

}  // namespace strider::planning
