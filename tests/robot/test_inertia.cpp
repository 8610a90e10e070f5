// uniform_inertia_diag (ODE's dMassSet*Total formulas) against a direct numerical integration of
// a uniform-density solid over a fine grid.
#include "strider/robot/robot_model.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace strider::robot {
namespace {

// Midpoint-rule integration of the inertia about the centre of a uniform solid of mass m.
Eigen::Vector3d integrate(const Shape& shape, double m, int n) {
  Eigen::Vector3d half;
  if (const auto* b = std::get_if<BoxShape>(&shape)) {
    half = 0.5 * b->size_m;
  } else if (const auto* s = std::get_if<SphereShape>(&shape)) {
    half.setConstant(s->radius_m);
  } else {
    const auto& c = std::get<CapsuleShape>(shape);
    half = Eigen::Vector3d(c.radius_m, c.radius_m, c.radius_m + 0.5 * c.length_m);
  }
  // Plain doubles in the loop (the Debug build is slow with Eigen temporaries).
  const bool box = std::holds_alternative<BoxShape>(shape);
  const bool sphere = std::holds_alternative<SphereShape>(shape);
  const double r = box ? 0.0 : sphere ? std::get<SphereShape>(shape).radius_m : std::get<CapsuleShape>(shape).radius_m;
  const double half_l = box || sphere ? 0.0 : 0.5 * std::get<CapsuleShape>(shape).length_m;
  double sx = 0.0, sy = 0.0, sz = 0.0;
  long count = 0;
  for (int i = 0; i < n; ++i) {
    const double x = (2.0 * (i + 0.5) / n - 1.0) * half.x();
    for (int j = 0; j < n; ++j) {
      const double y = (2.0 * (j + 0.5) / n - 1.0) * half.y();
      for (int k = 0; k < n; ++k) {
        const double z = (2.0 * (k + 0.5) / n - 1.0) * half.z();
        if (!box) {
          const double dz = z - std::clamp(z, -half_l, half_l);  // from the nearest axis point
          if (x * x + y * y + dz * dz > r * r) continue;
        }
        ++count;
        sx += y * y + z * z;
        sy += x * x + z * z;
        sz += x * x + y * y;
      }
    }
  }
  const Eigen::Vector3d sum(sx, sy, sz);
  return m * sum / static_cast<double>(count);
}

TEST(UniformInertia, MatchesNumericalIntegration) {
  const std::vector<Shape> shapes = {BoxShape{Eigen::Vector3d(0.16, 0.08, 0.02)}, BoxShape{Eigen::Vector3d(0.1, 0.1, 0.18)},
                                     SphereShape{0.065}, CapsuleShape{0.015, 0.08}, CapsuleShape{0.05, 0.02}};
  for (const Shape& s : shapes) {
    const Eigen::Vector3d formula = uniform_inertia_diag(s, 0.35);
    const Eigen::Vector3d numeric = integrate(s, 0.35, 100);
    for (int a = 0; a < 3; ++a) EXPECT_NEAR(formula[a], numeric[a], 5e-3 * formula[a]) << "shape " << s.index() << " axis " << a;
  }
}

}  // namespace
}  // namespace strider::robot
