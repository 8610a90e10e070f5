#pragma once
// The footstep planner (paper, section 5, first planner).
//
// State: s = (x_l, y_l, theta_l, phi_l, x_r, y_r, theta_r, phi_r): each foot's pose on the
// ground (world/odometry frame: x, y in m, theta = yaw in rad, counter-clockwise positive) and
// its role. The paper's phi = +1 (swing) / -1 (support) is the FootRole enum here.
//
// Step action from the walk command (X, Y, alpha) = (step length, step width, step angle), all
// per step and in the frame of the current support foot (x forward, y left, yaw
// counter-clockwise positive). The swing foot lands, relative to the support foot, at
//   dx = X,
//   dy = +-(d_0 + max(0, +-Y))   (+ for a left swing foot, - for a right one; d_0 the nominal
//                                 foot distance): a sidestep opens on the side it goes to and the
//                                 next step closes back to d_0, so the feet move by Y per two steps,
//   dtheta = alpha if the turn opens towards the swing side (alpha > 0 for a left swing foot,
//            alpha < 0 for a right one), else 0 (the closing step brings the foot parallel):
//            the robot turns by alpha every two steps.
// The paper's polar form a = (R, sigma) is R = |(dx, dy)|, sigma = atan2(dy, dx).
// Limits (FootstepParams), applied in this order:
//   -max_backward_step_length_m <= X <= max_step_length_m, |Y| <= max_step_width_m,
//   |alpha| <= max_step_angle_rad;
//   X scaled by max(0, 1 - |alpha| / turn_shortening_angle_rad) (when that is > 0): a walk that
//   is stable straight ahead at full length falls when it also turns hard, so it steps shorter
//   the more it turns, on both steps of the pair (docs/walk_tracking.md);
//   the soles do not overlap: a step that turns the swing foot by dtheta relative to the support
//   foot needs the lateral distance |dy| >= W/2 + (W/2) cos(dtheta) + (L/2) |sin(dtheta)| +
//   sole_clearance_m (L, W the sole's length and width: the rotated sole's half extent across,
//   whatever dx); SimSpark freezes a robot's joints for 1 s when two of its boxes overlap;
//   the lateral distance |dy| in [min_foot_distance_m, max_foot_distance_m] on the swing foot's
//   own side of the support foot (the feet never cross);
//   the Euclidean distance |(dx, dy)| <= max_foot_distance_m (dx is shortened to fit).
// Turning in place (|X| and |Y| below 0.05 of their largest; blended out by 0.15) the feet turn about
// their midpoint, not about the opening (swing) foot, which would carry the robot round a circle
// of d_0 / 2 and more: the opening step lands (D / 2) sin(dtheta) further back (D the feet's
// distance before it), and the closing step 2 L / (1 + cos beta) from the turned foot (L the
// opening step's width, beta its turn), the stance that keeps a pair's widening for clearance from
// carrying the midpoint towards the turn. Walking turns keep the swing foot's pivot (the walks were
// tuned on it). docs/walk_tracking.md, "Turning in place about the feet's midpoint".
// Afterwards the step is recorded: the landed foot becomes the next support foot and the roles
// toggle (phi_l, phi_r swap sign).

#include <array>

#include "strider/planning/sinusoid_planner.hpp"

namespace strider::planning {

enum class FootRole { Support, Swing };

struct FootPose {
  double x_m = 0.0;
  double y_m = 0.0;
  double theta_rad = 0.0;  // yaw
};

struct FootState {
  FootPose pose;
  FootRole role = FootRole::Support;
};

// s of section 5.
struct FeetState {
  FootState left;
  FootState right{{0.0, 0.0, 0.0}, FootRole::Swing};

  [[nodiscard]] Side swing_side() const {
    return left.role == FootRole::Swing ? Side::Left : Side::Right;
  }
  [[nodiscard]] const FootState& foot(Side s) const { return s == Side::Left ? left : right; }
  [[nodiscard]] FootState& foot(Side s) { return s == Side::Left ? left : right; }
};

struct WalkCommand {
  double step_length_m = 0.0;  // X
  double step_width_m = 0.0;   // Y
  double step_angle_rad = 0.0; // alpha, counter-clockwise positive
};

struct FootstepParams {
  double nominal_foot_distance_m = 0.10;  // d_0: lateral distance of the feet in place
  double max_step_length_m = 0.10;
  double max_backward_step_length_m = 0.10;  // a walk falls stepping back as far as forward
  double max_step_width_m = 0.05;
  double max_step_angle_rad = 0.35;
  double min_foot_distance_m = 0.08;
  double max_foot_distance_m = 0.20;
  double turn_shortening_angle_rad = 0.0;  // X scaled by 1 - |alpha| / this; 0: never
  // The forward speed walked (m/s, measured with the steps held) at the step fractions -1, -3/4,
  // ..., 3/4, 1 (of max_backward_step_length_m back, of max_step_length_m forward), rising; the
  // steering's VX is a fraction of the speed at 1 forward and at -1 back, so that VX 0.5 walks
  // half of VX 1's speed and VX 0 none where the step in place drifts (walk::command_from_steering).
  std::array<double, 9> forward_speed_curve_m_s{-1.0, -0.75, -0.5, -0.25, 0.0, 0.25, 0.5, 0.75, 1.0};
  // The sideways speed walked (m/s, measured likewise) at 1/4, 1/2, 3/4 and 1 of max_step_width_m,
  // either way, rising; the steering's VY is a fraction of the speed at 1.
  std::array<double, 4> sideways_speed_curve_m_s{0.25, 0.5, 0.75, 1.0};
  // The steering's speed envelope: |(VX, VY)| up to 1 while turning up to the first rate, held
  // to 1/2 from the second on, linearly between (rad/s).
  std::array<double, 2> speed_envelope_turn_rad_s{deg_to_rad(60.0), deg_to_rad(90.0)};
  double sole_clearance_m = 0.02;  // least planned gap between the soles of a turning step
                                   // (0.01 let the feet meet in 62 of 100 stability episodes of
                                   // the GA two-mass walk, 0.02 in none)
  // The sole (the foot's box) as the robot has it; 0 disables the sole-overlap rule. Set by the
  // walk from the robot model, not a parameter-file key.
  double sole_length_m = 0.0;
  double sole_width_m = 0.0;
};

// The step relative to the support foot, after the limits.
struct StepAction {
  double dx_m = 0.0;
  double dy_m = 0.0;
  double dtheta_rad = 0.0;
};

struct FootstepInput {
  FeetState feet;       // s at the start of the step (exactly one foot swings)
  WalkCommand command;
};

struct FootstepOutput {
  StepAction action;        // what was applied (limits included)
  FootPose support;         // f_i: the support foot of this step
  FootPose target;          // f_{i+1}: where the swing foot lands (next support foot)
  FeetState next;           // s' = t(s, a), roles toggled
};

// Pure, allocation-free. Throws nothing; an input with both or neither foot swinging is read
// as swing = the left foot's role decides (see FeetState::swing_side).
[[nodiscard]] FootstepOutput plan_footstep(const FootstepInput& in, const FootstepParams& p);

// Applies the limits and the rules above to a command for the given swing side; the swing
// foot's pose in the support foot's frame sets the turn about the midpoint (above; the default,
// feet together and parallel, turns about the swing foot).
[[nodiscard]] StepAction step_action(const WalkCommand& command, Side swing, const FootstepParams& p,
                                     const FootPose& swing_in_support = {});

// support (+) relative pose: the pose `rel` expressed in `support`'s frame, to world.
[[nodiscard]] FootPose compose(const FootPose& support, const StepAction& rel);
// The inverse: the pose `f` expressed in `origin`'s frame (its yaw wrapped to [-pi, pi]).
[[nodiscard]] FootPose relative(const FootPose& origin, const FootPose& f);

}  // namespace strider::planning
