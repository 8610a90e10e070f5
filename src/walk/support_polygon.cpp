#include "strider/walk/support_polygon.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace strider::walk {

namespace {

constexpr std::size_t kMaxSoles = 4;
constexpr std::size_t kMaxPoints = 4 * kMaxSoles;

double cross(const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

double segment_distance(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (a + t * ab - p).norm();
}

}  // namespace

double distance_outside_support(const Eigen::Vector2d& p, std::span<const SoleRect> soles) {
  if (soles.empty() || soles.size() > kMaxSoles)
    throw std::invalid_argument("distance_outside_support: needs 1 to 4 soles");

  std::array<Eigen::Vector2d, kMaxPoints> pts;
  std::size_t n = 0;
  for (const SoleRect& s : soles) {
    const Eigen::Vector2d ax(std::cos(s.yaw_rad), std::sin(s.yaw_rad));
    const Eigen::Vector2d ay(-ax.y(), ax.x());
    for (const double sx : {-0.5, 0.5})
      for (const double sy : {-0.5, 0.5}) pts[n++] = s.center_m + sx * s.length_m * ax + sy * s.width_m * ay;
  }
  std::sort(pts.begin(), pts.begin() + static_cast<std::ptrdiff_t>(n), [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });

  // Andrew's monotone chain: counter-clockwise hull.
  std::array<Eigen::Vector2d, 2 * kMaxPoints> hull;
  std::size_t k = 0;
  for (std::size_t i = 0; i < n; ++i) {
    while (k >= 2 && cross(hull[k - 2], hull[k - 1], pts[i]) <= 0.0) --k;
    hull[k++] = pts[i];
  }
  for (std::size_t i = n - 1, lower = k + 1; i-- > 0;) {
    while (k >= lower && cross(hull[k - 2], hull[k - 1], pts[i]) <= 0.0) --k;
    hull[k++] = pts[i];
  }
  const std::size_t m = k - 1;  // the last point repeats the first

  double nearest = std::numeric_limits<double>::infinity();
  bool inside = m >= 3;
  for (std::size_t i = 0; i < m; ++i) {
    const Eigen::Vector2d& a = hull[i];
    const Eigen::Vector2d& b = hull[(i + 1) % m];
    nearest = std::min(nearest, segment_distance(p, a, b));
    if (cross(a, b, p) < 0.0) inside = false;
  }
  return inside ? -nearest : nearest;
}

}  // namespace strider::walk
