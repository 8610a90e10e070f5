// The support polygon's signed distance against hand-computed geometry.
#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include "strider/walk/support_polygon.hpp"

namespace strider::walk {
namespace {

TEST(SupportPolygon, OneSole) {
  const std::array<SoleRect, 1> sole{{{{0.0, 0.05}, 0.0, 0.16, 0.08}}};
  EXPECT_NEAR(distance_outside_support({0.0, 0.05}, sole), -0.04, 1e-15);   // centre: half width
  EXPECT_NEAR(distance_outside_support({0.09, 0.05}, sole), 0.01, 1e-15);   // 1 cm past the toe
  EXPECT_NEAR(distance_outside_support({0.0, 0.0}, sole), 0.01, 1e-15);     // 1 cm right of it
  EXPECT_NEAR(distance_outside_support({0.11, 0.12}, sole), std::hypot(0.03, 0.03), 1e-15);  // corner
  EXPECT_NEAR(distance_outside_support({0.07, 0.05}, sole), -0.01, 1e-15);
}

TEST(SupportPolygon, RotatedSole) {
  // Turned 90 deg: its length now runs along y.
  const std::array<SoleRect, 1> sole{{{{1.0, 2.0}, std::acos(0.0), 0.16, 0.08}}};
  EXPECT_NEAR(distance_outside_support({1.0, 2.09}, sole), 0.01, 1e-12);
  EXPECT_NEAR(distance_outside_support({1.05, 2.0}, sole), 0.01, 1e-12);
}

TEST(SupportPolygon, TwoSolesSpanTheGapBetweenThem) {
  const std::array<SoleRect, 2> feet{{{{0.0, 0.055}, 0.0, 0.16, 0.08}, {{0.0, -0.055}, 0.0, 0.16, 0.08}}};
  // Midway between the feet: inside the hull, 8 cm from the toe and heel edges.
  EXPECT_NEAR(distance_outside_support({0.0, 0.0}, feet), -0.08, 1e-15);
  EXPECT_NEAR(distance_outside_support({0.0, -0.105}, feet), 0.01, 1e-15);
  // One foot ahead: the hull's slanted edge between the toes and heels.
  const std::array<SoleRect, 2> staggered{{{{0.1, 0.05}, 0.0, 0.1, 0.1}, {{0.0, -0.05}, 0.0, 0.1, 0.1}}};
  // Hull corners (0.05, 0.1), (-0.05, 0) ... the point (-0.05, 0.1) lies beyond the edge from
  // (-0.05, 0.0) to (0.05, 0.1) at distance 0.1 / sqrt(2).
  EXPECT_NEAR(distance_outside_support({-0.05, 0.1}, staggered), 0.1 / std::sqrt(2.0), 1e-12);
  EXPECT_THROW(distance_outside_support({0, 0}, std::span<const SoleRect>{}), std::invalid_argument);
}

}  // namespace
}  // namespace strider::walk
