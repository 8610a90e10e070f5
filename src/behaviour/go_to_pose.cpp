#include "strider/behaviour/go_to_pose.hpp"
#include "strider/common/units.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace strider::behaviour {

double walk_vx(double vx, double backward_vx_scale) {
  return std::clamp(vx < 0.0 ? vx * backward_vx_scale : vx, -1.0, 1.0);
}

GoToPose PoseFollower::step(const world::WorldState& s, const world::Pose2& target) {
  double facing = target.theta_rad;
  if (s.ball_known) facing = std::atan2(s.ball_p_m.y() - s.pose.y_m, s.ball_p_m.x() - s.pose.x_m);
  return step(s, target, facing);
}

double PoseFollower::avoiding_bearing(const world::WorldState& s, double bearing, double dist) const {
  const Eigen::Vector2d p(s.pose.x_m, s.pose.y_m);
  const Eigen::Vector2d u(std::cos(bearing), std::sin(bearing));
  const double reach = std::min(dist, p_.avoid_ahead_m);
  // The nearest player that stands in the way, along the path.
  double best_along = reach;
  double best_side = 0.0;
  for (const world::TrackedPlayer& o : s.players) {
    if (!o.known) continue;
    const Eigen::Vector2d r = o.p_m - p;
    const double along = r.dot(u);
    const double side = u.x() * r.y() - u.y() * r.x();  // + : the player is left of the path
    if (along <= 0.0 || along >= best_along || std::abs(side) >= p_.avoid_m) continue;
    best_along = along;
    best_side = side;
  }
  if (best_along >= reach) return bearing;
  // Aim past it: a point avoid_m to the other side of the player.
  const double pass = best_side >= 0.0 ? -p_.avoid_m : p_.avoid_m;
  return bearing + std::atan2(best_side + pass, best_along);
}

GoToPose PoseFollower::step(const world::WorldState& s, const world::Pose2& target, double facing) {
  GoToPose out;
  out.message.verb = walk::SteeringVerb::Stop;
  if (!s.localised || s.position_sd_m() > p_.max_sd_m) return out;
  const double dx = target.x_m - s.pose.x_m, dy = target.y_m - s.pose.y_m;
  const double dist = std::hypot(dx, dy);
  const double th = s.pose.theta_rad;
  const double ex = std::cos(th) * dx + std::sin(th) * dy, ey = -std::sin(th) * dx + std::cos(th) * dy;
  on_spot_ = on_spot_ ? dist < p_.leave_m : dist < p_.arrive_m;
  const auto turn_to = [&](double heading) {
    return std::clamp(p_.turn_gain_per_s * wrap_angle(heading - th), -p_.max_turn_rad_s, p_.max_turn_rad_s);
  };
  if (on_spot_) {
    const double err = wrap_angle(facing - th);
    if (std::abs(err) < p_.face_tol_rad) {
      out.arrived = true;
      return out;
    }
    out.message.verb = walk::SteeringVerb::Walk;
    out.message.turn_rate_rad_s = turn_to(facing);
    return out;
  }
  out.message.verb = walk::SteeringVerb::Walk;
  if (dist > p_.near_m) {
    const double bearing = avoiding_bearing(s, std::atan2(dy, dx), dist);
    const double off = wrap_angle(bearing - th);
    out.message.vx_fraction = std::clamp(std::cos(off), 0.0, 1.0) * (std::abs(off) < 0.8 ? 1.0 : 0.0);
    out.message.turn_rate_rad_s = turn_to(bearing);
    return out;
  }
  out.message.vx_fraction = walk_vx(p_.forward_gain_per_m * ex, p_.backward_vx_scale);
  out.message.vy_fraction = std::clamp(p_.side_gain_per_m * ey, -p_.max_side, p_.max_side);
  out.message.turn_rate_rad_s = turn_to(facing);
  return out;
}

}  // namespace strider::behaviour
