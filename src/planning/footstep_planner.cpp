#include "strider/planning/footstep_planner.hpp"

#include <algorithm>
#include <cmath>

#include "strider/common/units.hpp"

namespace strider::planning {
namespace {
// The in-place turn's share fades between these fractions of the largest step.
constexpr double kMidpointFull = 0.05, kMidpointNone = 0.15;
}  // namespace

StepAction step_action(const WalkCommand& command, Side swing, const FootstepParams& p, const FootPose& swing_in_support) {
  const double side = swing == Side::Left ? 1.0 : -1.0;  // +y for a left swing foot
  const double y = std::clamp(command.step_width_m, -p.max_step_width_m, p.max_step_width_m);
  const double a =
      std::clamp(command.step_angle_rad, -p.max_step_angle_rad, p.max_step_angle_rad);
  // A turning walk steps shorter, on both steps of the pair.
  const double shortening =
      p.turn_shortening_angle_rad > 0.0 ? std::max(0.0, 1.0 - std::abs(a) / p.turn_shortening_angle_rad) : 1.0;
  const double x_asked = std::clamp(command.step_length_m, -p.max_backward_step_length_m, p.max_step_length_m);
  const double x = x_asked * shortening;
  StepAction s;
  // Turn: open towards the swing side, close to parallel otherwise.
  s.dtheta_rad = (side * a > 0.0) ? a : 0.0;
  // Lateral: open by Y on the side the step goes to, close back to d_0 on the other; wide
  // enough for the turned sole to clear the support sole.
  double lateral = p.nominal_foot_distance_m + std::max(0.0, side * y);
  if (p.sole_length_m > 0.0 && p.sole_width_m > 0.0) {
    const double clear = 0.5 * p.sole_width_m * (1.0 + std::cos(s.dtheta_rad)) +
                         0.5 * p.sole_length_m * std::abs(std::sin(s.dtheta_rad)) + p.sole_clearance_m;
    lateral = std::max(lateral, clear);
  }
  // In place the feet turn about their midpoint (footstep_planner.hpp); walking, about the swing
  // foot, as the walks were tuned. The midpoint's share: all below kMidpointFull of the largest
  // step (either way, forward or sideways), none above kMidpointNone.
  const double reach = x_asked >= 0.0 ? p.max_step_length_m : p.max_backward_step_length_m;
  const double step_fraction = std::max(reach > 0.0 ? std::abs(x_asked) / reach : 0.0,
                                        p.max_step_width_m > 0.0 ? std::abs(y) / p.max_step_width_m : 0.0);
  const double midpoint_share = std::clamp((kMidpointNone - step_fraction) / (kMidpointNone - kMidpointFull), 0.0, 1.0);
  const double beta = wrap_angle(swing_in_support.theta_rad);  // the support foot turned against the swing foot
  if (s.dtheta_rad == 0.0 && beta != 0.0 && midpoint_share > 0.0) {
    // The closing step: 2 L / (1 + cos beta) from the turned foot, L the opening step's width
    // (the support foot's lateral offset in the swing foot's frame).
    const double opened = std::abs(std::sin(beta) * swing_in_support.x_m - std::cos(beta) * swing_in_support.y_m);
    lateral += midpoint_share * std::max(0.0, 2.0 * opened / (1.0 + std::cos(beta)) - lateral);
  }
  s.dy_m = side * std::clamp(lateral, p.min_foot_distance_m, p.max_foot_distance_m);
  // The opening step: (D / 2) sin(dtheta) back, D the feet's present distance.
  const double pivot = midpoint_share * 0.5 * std::abs(swing_in_support.y_m) * std::sin(std::abs(s.dtheta_rad));
  // Forward: shortened so that the feet stay within max_foot_distance_m.
  const double max_dx = std::sqrt(std::max(
      0.0, p.max_foot_distance_m * p.max_foot_distance_m - s.dy_m * s.dy_m));
  s.dx_m = std::clamp(x - pivot, -max_dx, max_dx);
  return s;
}

FootPose compose(const FootPose& support, const StepAction& rel) {
  const double c = std::cos(support.theta_rad);
  const double s = std::sin(support.theta_rad);
  return FootPose{support.x_m + c * rel.dx_m - s * rel.dy_m,
                  support.y_m + s * rel.dx_m + c * rel.dy_m, support.theta_rad + rel.dtheta_rad};
}

FootPose relative(const FootPose& origin, const FootPose& f) {
  const double c = std::cos(origin.theta_rad), s = std::sin(origin.theta_rad);
  const double dx = f.x_m - origin.x_m, dy = f.y_m - origin.y_m;
  return {c * dx + s * dy, -s * dx + c * dy, wrap_angle(f.theta_rad - origin.theta_rad)};
}

FootstepOutput plan_footstep(const FootstepInput& in, const FootstepParams& p) {
  const Side swing = in.feet.swing_side();
  const FootState& support = in.feet.foot(other(swing));
  FootstepOutput out;
  out.action = step_action(in.command, swing, p, relative(support.pose, in.feet.foot(swing).pose));
  out.support = support.pose;
  out.target = compose(support.pose, out.action);
  // s' = t(s, a): the swing foot has landed; roles toggle.
  out.next = in.feet;
  out.next.foot(swing) = FootState{out.target, FootRole::Support};
  out.next.foot(other(swing)).role = FootRole::Swing;
  return out;
}

}  // namespace strider::planning
