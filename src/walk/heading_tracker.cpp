#include "strider/walk/heading_tracker.hpp"

#include <algorithm>
#include <cmath>

#include "strider/common/units.hpp"

namespace strider::walk {

namespace {
}  // namespace

void declare_block(params::Block& block, HeadingTrackerParams& p) {
  using namespace strider::params;
  block.boolean("enabled", p.enabled,
                {.def = true, .doc = "Correct the step angle from the IMU's heading; false: the command's alpha as it is (open loop)."});
  block.real("heading_gain", p.heading_gain,
             {.def = 0.5, .min = 0, .max = 2,
              .doc = "Step angle added per rad of heading error (1 corrects the whole error in one pair of steps)."});
  block.real("integral_gain_per_s", p.integral_gain_per_s,
             {.unit = kPerSecond, .def = 1.0, .min = 0, .max = 20,
              .doc = "Step angle added per rad of heading error and second of stepping (takes up the walk's steady turn loss)."});
  block.real("max_error_deg", p.max_error_rad,
             {.unit = kDegrees, .def = 20, .min = 0, .max = 90,
              .doc = "The heading reference is held at most this far from the measured heading."});
  block.real("max_integral_deg", p.max_integral_rad,
             {.unit = kDegrees, .def = 16, .min = 0, .max = 45,
              .doc = "Bound on the integral's share of the step angle."});
  block.real("max_correction_deg", p.max_correction_rad,
             {.unit = kDegrees, .def = 16, .min = 0, .max = 45,
              .doc = "Bound on the whole correction of the step angle (proportional and integral)."});
}

void HeadingTracker::hold(double measured_heading_rad, bool clear_integral) {
  reference_rad_ = measured_heading_rad;
  error_rad_ = 0.0;
  filled_ = 0;
  if (clear_integral) integral_rad_ = 0.0;
}

void HeadingTracker::advance(double turn_rate_rad_s, double measured_heading_rad, double dt_s) {
  reference_rad_ = wrap_angle(reference_rad_ + turn_rate_rad_s * dt_s);
  double e = wrap_angle(reference_rad_ - measured_heading_rad);
  const double bound = params_.max_error_rad;
  if (std::abs(e) > bound) {
    e = std::clamp(e, -bound, bound);
    reference_rad_ = wrap_angle(measured_heading_rad + e);
  }
  errors_[next_] = e;
  next_ = (next_ + 1) % kWindow;
  filled_ = std::min(filled_ + 1, kWindow);
}

double HeadingTracker::step_angle(double commanded_alpha_rad, double step_s, double dt_s) {
  if (!params_.enabled) return commanded_alpha_rad;
  const auto pair = static_cast<std::size_t>(std::lround(2.0 * step_s / dt_s));
  const std::size_t n = std::min({filled_, pair, kWindow});
  double sum = 0.0;
  for (std::size_t k = 1; k <= n; ++k) sum += errors_[(next_ + kWindow - k) % kWindow];
  const double e = n > 0 ? sum / static_cast<double>(n) : 0.0;
  error_rad_ = e;
  integral_rad_ = std::clamp(integral_rad_ + params_.integral_gain_per_s * e * step_s, -params_.max_integral_rad,
                             params_.max_integral_rad);
  const double bound = params_.max_correction_rad;
  return commanded_alpha_rad + std::clamp(params_.heading_gain * e + integral_rad_, -bound, bound);
}

}  // namespace strider::walk
