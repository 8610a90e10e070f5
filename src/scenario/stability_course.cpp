#include "strider/scenario/stability_course.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "strider/scenario/metrics.hpp"

namespace strider::scenario {

StabilityCourseParams stability_course_params(const planning::WalkPlannerParams& planners) {
  StabilityCourseParams p;
  p.forward = planning::forward_command(planners);
  p.max_step_angle_rad = planners.footsteps.max_step_angle_rad;
  p.step_period_s = planning::step_period_s(planners);
  return p;
}

StabilityCourse::StabilityCourse(const StabilityCourseParams& params) : params_(params) {
  if (!(params_.half_side_m > 0.0) || !(params_.step_period_s > 0.0) ||
      !(params_.min_turn_rate_rad_s >= 0.0 && params_.min_turn_rate_rad_s <= params_.max_turn_rate_rad_s))
    throw std::invalid_argument("StabilityCourse: half_side_m and step_period_s must be > 0 and 0 <= min turn rate <= max");
}

CourseStart StabilityCourse::reset(std::uint64_t seed) {
  rng_.seed(seed);
  std::uniform_real_distribution<double> u(-params_.half_side_m, params_.half_side_m),
      heading(-std::numbers::pi, std::numbers::pi);
  CourseStart s;
  s.x_m = u(rng_);
  s.y_m = u(rng_);
  s.yaw_rad = heading(rng_);
  turning_ = false;
  alpha_rad_ = 0.0;
  return s;
}

bool StabilityCourse::outside(double x_m, double y_m) const {
  return std::abs(x_m) > params_.half_side_m || std::abs(y_m) > params_.half_side_m;
}

bool StabilityCourse::facing_centre(double x_m, double y_m, double yaw_rad) const {
  return std::abs(angle_difference(std::atan2(-y_m, -x_m), yaw_rad)) < params_.facing_tolerance_rad;
}

planning::WalkCommand StabilityCourse::command(const GroundTruth& truth) {
  const double x = truth.world_p_torso_m.x(), y = truth.world_p_torso_m.y();
  const bool out = outside(x, y);
  const bool facing = facing_centre(x, y, truth.yaw_rad());
  if (!turning_ && out && !facing) {
    std::uniform_real_distribution<double> rate(params_.min_turn_rate_rad_s, params_.max_turn_rate_rad_s);
    std::bernoulli_distribution counter_clockwise(0.5);
    // Clamped with the forward alpha below.
    const double magnitude = planning::step_angle_for_turn_rate(rate(rng_), params_.step_period_s);
    alpha_rad_ = counter_clockwise(rng_) ? magnitude : -magnitude;
    turning_ = true;
  } else if (turning_ && (facing || !out)) {
    turning_ = false;
  }
  return turning_ ? planning::with_turn(params_.forward, alpha_rad_, params_.max_step_angle_rad) : params_.forward;
}

}  // namespace strider::scenario
