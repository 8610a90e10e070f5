#pragma once
// The support polygon: the convex hull of the soles in contact, and the signed distance of a
// point (the COM's ground projection) from it, the emergency trigger of state_machine.hpp.

#include <span>

#include <Eigen/Core>

namespace strider::walk {

// A sole on the ground, world frame (x, y in m; yaw counter-clockwise in rad). The rectangle is
// length_m along the foot's x axis and width_m along its y axis, centred on center_m.
struct SoleRect {
  Eigen::Vector2d center_m = Eigen::Vector2d::Zero();
  double yaw_rad = 0.0;
  double length_m = 0.0;
  double width_m = 0.0;
};

// Signed distance of p from the convex hull of the given soles (at most 4): > 0 outside (the
// distance to the hull), <= 0 inside (minus the distance to the nearest edge). No allocation.
// Throws std::invalid_argument for no sole or more than 4.
double distance_outside_support(const Eigen::Vector2d& p, std::span<const SoleRect> soles);

}  // namespace strider::walk
