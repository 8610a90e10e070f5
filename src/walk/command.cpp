#include "strider/walk/command.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "strider/planning/walk_params.hpp"

namespace strider::walk {

CommandFilter::CommandFilter(double time_constant_s) : time_constant_s_(time_constant_s) {
  if (!(time_constant_s >= 0.0) || !std::isfinite(time_constant_s))
    throw std::invalid_argument("CommandFilter: time constant must be finite and >= 0 s");
}

const WalkCommand& CommandFilter::step(const WalkCommand& target, double dt_s) {
  // Exact zero-order-hold discretisation of tau dy/dt = u - y.
  const double keep = time_constant_s_ > 0.0 ? std::exp(-dt_s / time_constant_s_) : 0.0;
  const auto lag = [keep](double y, double u) { return u + (y - u) * keep; };
  value_.step_length_m = lag(value_.step_length_m, target.step_length_m);
  value_.step_width_m = lag(value_.step_width_m, target.step_width_m);
  value_.step_angle_rad = lag(value_.step_angle_rad, target.step_angle_rad);
  return value_;
}

WalkCommand command_from_steering(const SteeringMessage& message, const planning::FootstepParams& limits,
                                  double step_period_s) {
  if (message.verb == SteeringVerb::Stop) return {};
  WalkCommand c;
  c.step_length_m = message.vx_fraction * limits.max_step_length_m;
  c.step_width_m = message.vy_fraction * limits.max_step_width_m;
  c.step_angle_rad = std::clamp(planning::step_angle_for_turn_rate(message.turn_rate_rad_s, step_period_s),
                                -limits.max_step_angle_rad, limits.max_step_angle_rad);
  return c;
}

}  // namespace strider::walk
