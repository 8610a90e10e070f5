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

}  // namespace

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
  const SplineSample x = clamped_spline3(in.start.x_m, 0.5 * (in.start.x_m + in.target.x_m),
                                         in.target.x_m, h, t);
  const SplineSample y = clamped_spline3(in.start.y_m, 0.5 * (in.start.y_m + in.target.y_m),
                                         in.target.y_m, h, t);
  const SplineSample th = clamped_spline3(
      in.start.theta_rad, 0.5 * (in.start.theta_rad + in.target.theta_rad), in.target.theta_rad,
      h, t);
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
