#include "strider/planning/swing_planner.hpp"

#include <algorithm>

namespace strider::planning {
namespace {

// Cubic Hermite piece on [0, h] with end values/slopes.
SplineSample hermite(double p0, double m0, double p1, double m1, double h, double t) {
  const double s = t / h;
  const double s2 = s * s;
  const double s3 = s2 * s;
  const double h00 = 2 * s3 - 3 * s2 + 1;
  const double h10 = s3 - 2 * s2 + s;
  const double h01 = -2 * s3 + 3 * s2;
  const double h11 = s3 - s2;
  const double d00 = (6 * s2 - 6 * s) / h;
  const double d10 = 3 * s2 - 4 * s + 1;
  const double d01 = (-6 * s2 + 6 * s) / h;
  const double d11 = 3 * s2 - 2 * s;
  return SplineSample{h00 * p0 + h10 * h * m0 + h01 * p1 + h11 * h * m1,
                      d00 * p0 + d10 * m0 + d01 * p1 + d11 * m1};
}

// The rising half of swing_progress: s in [0, 1/2].
SplineSample rising_progress(double s, double r, double v) {
  if (s >= r) return SplineSample{v * (2.0 * r / 3.0 + (s - r)), v};
  const double a = 1.0 - s / r;  // velocity v (1 - a^2), integrated from 0
  return SplineSample{v * r * (2.0 / 3.0 - a + a * a * a / 3.0), v * (1.0 - a * a)};
}

}  // namespace

SplineSample swing_progress(double s, double ramp_fraction) {
  const double r = std::clamp(ramp_fraction, 1e-3, 0.5);
  const double v = 1.0 / (1.0 - 2.0 * r / 3.0);
  const double sc = std::clamp(s, 0.0, 1.0);
  if (sc <= 0.5) return rising_progress(sc, r, v);
  const SplineSample mirrored = rising_progress(1.0 - sc, r, v);
  return SplineSample{1.0 - mirrored.value, mirrored.rate};
}

SplineSample clamped_spline3(double p0, double p1, double p2, double h, double t) {
  // C2 at the middle knot with zero end slopes: m1 = 3 (p2 - p0) / (4 h).
  const double m1 = 3.0 * (p2 - p0) / (4.0 * h);
  const double tc = std::clamp(t, 0.0, 2.0 * h);
  if (tc <= h) return hermite(p0, 0.0, p1, m1, h, tc);
  return hermite(p1, m1, p2, 0.0, h, tc - h);
}

SwingOutput plan_swing(const SwingInput& in, const SwingParams& p) {
  const double h = 0.5 * p.single_support_s;
  const double t = std::min(in.t_s, p.single_support_s);
  // x, y and yaw share one time law (with r = 1/2 the spline through the halfway apex).
  const SplineSample sigma = swing_progress(t / p.single_support_s, p.ramp_fraction);
  const auto along = [&](double from, double to) {
    return SplineSample{from + (to - from) * sigma.value,
                        (to - from) * sigma.rate / p.single_support_s};
  };
  const SplineSample x = along(in.start.x_m, in.target.x_m);
  const SplineSample y = along(in.start.y_m, in.target.y_m);
  const SplineSample th = along(in.start.theta_rad, in.target.theta_rad);
  const SplineSample z = clamped_spline3(in.start_z_m, p.swing_height_m, in.target_z_m, h, t);
  const bool resting = in.t_s >= p.single_support_s;
  SwingOutput out;
  out.pose = FootPose{x.value, y.value, th.value};
  out.z_m = z.value;
  out.vx_m_s = resting ? 0.0 : x.rate;
  out.vy_m_s = resting ? 0.0 : y.rate;
  out.vz_m_s = resting ? 0.0 : z.rate;
  out.vtheta_rad_s = resting ? 0.0 : th.rate;
  return out;
}

}  // namespace strider::planning
