#pragma once
// What the behaviour tests share: a sure world state at a pose, and the walk as a unicycle with a
// sideways part that follows a steering message for one cycle.
#include <cmath>

#include "strider/walk/steering.hpp"
#include "strider/world/world_model.hpp"

namespace strider::behaviour::testing {

inline world::WorldState at(double x, double y, double theta) {
  world::WorldState s;
  s.localised = true;
  s.pose = {x, y, theta};
  s.covariance = Eigen::Matrix3d::Identity() * 0.01;
  return s;
}

// One 20 ms cycle of the walk at `forward_m_s` for VX 1 and `side_m_s` for VY 1 (standing unless
// the message walks). Returns the forward speed walked.
inline double advance(world::WorldState& s, const walk::SteeringMessage& m, double forward_m_s, double side_m_s) {
  if (m.verb != walk::SteeringVerb::Walk) return 0.0;
  const double th = s.pose.theta_rad;
  const double vx = forward_m_s * m.vx_fraction, vy = side_m_s * m.vy_fraction;
  s.pose.x_m += 0.02 * (std::cos(th) * vx - std::sin(th) * vy);
  s.pose.y_m += 0.02 * (std::sin(th) * vx + std::cos(th) * vy);
  s.pose.theta_rad += 0.02 * m.turn_rate_rad_s;
  return vx;
}

}  // namespace strider::behaviour::testing
