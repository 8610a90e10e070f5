#include "strider/motion/head_control.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace strider::motion {

HeadTarget head_target(const world::WorldState& s, double time_s, const HeadParams& p) {
  HeadTarget t;
  const double phase = std::fmod(std::max(0.0, time_s), p.scan_every_s);
  const bool near = s.ball_known && (s.ball_p_m - Eigen::Vector2d(s.pose.x_m, s.pose.y_m)).norm() < p.near_ball_m;
  const bool sweep_now = phase < p.scan_period_s && !near;
  const bool sure = s.localised && s.position_sd_m() < p.unsure_sd_m;
  if (s.ball_known && sure && !sweep_now) {
    const Eigen::Vector2d d = s.ball_p_m - Eigen::Vector2d(s.pose.x_m, s.pose.y_m);
    const double bearing = std::remainder(std::atan2(d.y(), d.x()) - s.pose.theta_rad, 2.0 * std::numbers::pi);
    t.yaw_rad = std::clamp(bearing, -p.max_yaw_rad, p.max_yaw_rad);
    t.pitch_rad = -std::atan2(p.camera_height_m, std::max(0.3, d.norm()));
    t.tracking = true;
    return t;
  }
  t.yaw_rad = p.scan_amplitude_rad * std::sin(2.0 * std::numbers::pi * time_s / p.scan_period_s);
  t.pitch_rad = p.scan_pitch_rad;
  return t;
}

}  // namespace strider::motion
