#include "strider/planning/sinusoid_planner.hpp"

#include <cmath>

namespace strider::planning {

SinusoidSample sample(const Sinusoid& s, double t_s, double step_period_s, Side swing) {
  const double period_s = step_period_s * static_cast<double>(s.period_steps);
  const double w = 2.0 * kPi / period_s;
  // A two-step sinusoid is in the second half of its gait cycle when the right foot swings.
  const double t_cycle_s = (s.period_steps == 2 && swing == Side::Right) ? t_s + step_period_s : t_s;
  const double arg = w * t_cycle_s + s.phase_rad;
  const double c = std::cos(arg);
  return SinusoidSample{s.offset + s.amplitude * c, -s.amplitude * w * std::sin(arg),
                        -s.amplitude * w * w * c};
}

SinusoidOutput plan_sinusoids(const SinusoidInput& in, const SinusoidParams& p) {
  SinusoidOutput out;
  const double period_s = p.com.step_period_s;
  out.com_height_m = p.com.sample(in.t_s);  // eq. (3)
  out.com_height_m.value += in.com_height_offset_m;
  out.torso_lean_x_rad = sample(p.torso_lean_x_rad, in.t_s, period_s, in.swing);
  out.torso_lean_y_rad = sample(p.torso_lean_y_rad, in.t_s, period_s, in.swing);
  const SinusoidSample arm = sample(p.arm_swing_rad, in.t_s, period_s, in.swing);
  out.left_arm_swing_rad = arm.value;
  out.right_arm_swing_rad = 2.0 * p.arm_swing_rad.offset - arm.value;  // opposite oscillation
  return out;
}

}  // namespace strider::planning
