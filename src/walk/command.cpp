#include "strider/walk/command.hpp"

#include <algorithm>
#include <cmath>
#include <span>
#include <stdexcept>

#include "strider/planning/walk_params.hpp"

namespace strider::walk {

CommandFilter::CommandFilter(double time_constant_s, double reversing_time_constant_s)
    : time_constant_s_(time_constant_s), reversing_time_constant_s_(reversing_time_constant_s) {
  const auto ok = [](double tau) { return tau >= 0.0 && std::isfinite(tau); };
  if (!ok(time_constant_s_) || !ok(reversing_time_constant_s_))
    throw std::invalid_argument("CommandFilter: time constants must be finite and >= 0 s");
}

const WalkCommand& CommandFilter::step(const WalkCommand& target, double dt_s) {
  // Exact zero-order-hold discretisation of tau dy/dt = u - y, tau by whether the component reverses.
  const auto keep_for = [dt_s](double tau) { return tau > 0.0 ? std::exp(-dt_s / tau) : 0.0; };
  const double keep = keep_for(time_constant_s_), keep_reverse = keep_for(reversing_time_constant_s_);
  const auto lag = [&](double y, double u) {
    return u + (y - u) * (u * y < 0.0 ? keep_reverse : keep);
  };
  value_.step_length_m = lag(value_.step_length_m, target.step_length_m);
  value_.step_width_m = lag(value_.step_width_m, target.step_width_m);
  value_.step_angle_rad = lag(value_.step_angle_rad, target.step_angle_rad);
  return value_;
}

namespace {
// The fraction whose speed is `speed` on a rising curve of speeds at the fractions first, first +
// 1/4, ...: the curve inverted piecewise linearly, the ends beyond it.
double fraction_for_speed(double speed, std::span<const double> curve, double first) {
  const std::size_t last = curve.size() - 1;
  if (speed <= curve.front()) return first;
  if (speed >= curve[last]) return first + 0.25 * static_cast<double>(last);
  std::size_t k = 0;
  while (k + 1 < last && speed > curve[k + 1]) ++k;
  return first + 0.25 * (static_cast<double>(k) + (speed - curve[k]) / (curve[k + 1] - curve[k]));
}

bool strictly_rising(std::span<const double> curve) {
  for (std::size_t k = 0; k + 1 < curve.size(); ++k)
    if (!(curve[k] < curve[k + 1])) return false;
  return true;
}
}  // namespace

double step_fraction_for_vx(double vx, const std::array<double, 9>& curve) {
  // The speed asked: VX of the fastest speed that way; the curve is at the fractions -1, -3/4, ..., 1.
  const double v = std::clamp(vx, -1.0, 1.0);
  return fraction_for_speed(v < 0.0 ? -v * curve.front() : v * curve.back(), curve, -1.0);
}

double step_fraction_for_vy(double vy, const std::array<double, 4>& curve) {
  // Either way alike, through (0, 0) and the curve at 1/4, ..., 1.
  const std::array<double, 5> through_zero{0.0, curve[0], curve[1], curve[2], curve[3]};
  const double v = std::clamp(std::abs(vy), 0.0, 1.0);
  return std::copysign(fraction_for_speed(v * curve[3], through_zero, 0.0), vy);
}

double speed_reach(double turn_rate_rad_s, const std::array<double, 2>& envelope_rad_s) {
  const double turn = std::abs(turn_rate_rad_s), full = envelope_rad_s[0], half = envelope_rad_s[1];
  if (turn <= full) return 1.0;
  return std::max(0.5, 1.0 - 0.5 * (turn - full) / (half - full));
}

bool speed_curve_rises(const std::array<double, 9>& curve) {
  return curve.front() < 0.0 && curve.back() > 0.0 && strictly_rising(curve);
}

bool speed_curve_rises(const std::array<double, 4>& curve) { return curve.front() > 0.0 && strictly_rising(curve); }

namespace {
// k of command_from_steering: (VX, VY) beyond the speed envelope (the unit circle, smaller at
// fast turns) keeps its direction on it.
double envelope_scale(const SteeringMessage& message, const planning::FootstepParams& limits) {
  const double reach = speed_reach(message.turn_rate_rad_s, limits.speed_envelope_turn_rad_s);
  const double length = std::hypot(message.vx_fraction, message.vy_fraction);
  return length > reach ? reach / length : 1.0;
}
}  // namespace

AskedVelocity asked_velocity(const SteeringMessage& message, const planning::FootstepParams& limits) {
  if (message.verb == SteeringVerb::Stop) return {};
  const double scale = envelope_scale(message, limits);
  const double vx = std::clamp(scale * message.vx_fraction, -1.0, 1.0);
  const double vy = std::clamp(scale * message.vy_fraction, -1.0, 1.0);
  const auto& forward = limits.forward_speed_curve_m_s;
  return {vx < 0.0 ? -vx * forward.front() : vx * forward.back(), vy * limits.sideways_speed_curve_m_s.back(),
          message.turn_rate_rad_s};
}

WalkCommand command_from_steering(const SteeringMessage& message, const planning::FootstepParams& limits,
                                  double step_period_s) {
  if (message.verb == SteeringVerb::Stop) return {};
  WalkCommand c;
  const double scale = envelope_scale(message, limits);
  // VX is a fraction of the fastest speed that way, through the walk's measured speed curve.
  const double f = step_fraction_for_vx(scale * message.vx_fraction, limits.forward_speed_curve_m_s);
  c.step_length_m = f * (f < 0.0 ? limits.max_backward_step_length_m : limits.max_step_length_m);
  c.step_width_m = step_fraction_for_vy(scale * message.vy_fraction, limits.sideways_speed_curve_m_s) * limits.max_step_width_m;
  c.step_angle_rad = std::clamp(planning::step_angle_for_turn_rate(message.turn_rate_rad_s, step_period_s),
                                -limits.max_step_angle_rad, limits.max_step_angle_rad);
  return c;
}

}  // namespace strider::walk
