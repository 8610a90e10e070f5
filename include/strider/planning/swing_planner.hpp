#pragma once
// The swing-leg planner (paper, section 5, third planner): a cubic spline through three control
// points, the swing foot's pose at the start of the step, an apex halfway (in time and in x, y,
// yaw) at height Z_swing above the ground, and the next footstep.
//
// Spline: two cubic pieces over [0, T_ss/2] and [T_ss/2, T_ss], C2 at the apex, clamped ends
// (zero velocity at lift-off and touch-down in every coordinate; a 3-knot clamped spline always
// allows it). With h = T_ss / 2 and end slopes 0, C2 at the apex fixes the apex slope
//   m_1 = 3 (p_2 - p_0) / (4 h).
// Consequences: for x, y and yaw the two pieces merge into p_0 + (p_2 - p_0)(3 s^2 - 2 s^3),
// s = t / T_ss; for z with start and target on the ground (z = 0) the apex slope is 0, each half
// is Z_swing (3 s^2 - 2 s^3) (s the time fraction in the half) and z stays in [0, Z_swing],
// reaching Z_swing exactly at the apex. During double support (t >= T_ss) the foot rests at
// the target.
//
// The horizontal coordinates (x, y, yaw) may instead follow a flatter time law of the same
// family: sigma(s) with a parabolic velocity ramp over the first and last fraction r of T_ss
// and a constant velocity between, V = 1 / (1 - 2 r / 3). At r = 1/2 it is the spline's
// 3 s^2 - 2 s^3; smaller r lowers the peak speed the legs' joints are asked for (1.5 x the mean
// at r = 1/2, 1.07 x at r = 0.1), at a steeper start and stop. z keeps the spline.

#include "strider/planning/footstep_planner.hpp"

namespace strider::planning {

struct SwingParams {
  double single_support_s = 0.2;  // T_ss
  double swing_height_m = 0.03;    // Z_swing, above the ground
  double ramp_fraction = 0.5;      // r of the horizontal time law; 0.5: the cubic spline
};

struct SwingInput {
  double t_s = 0.0;      // time in the step
  FootPose start;        // swing foot at lift-off
  FootPose target;       // f_{i+1}
  double start_z_m = 0.0;   // ground height under the foot at lift-off
  double target_z_m = 0.0;  // ground height at the target
};

struct SwingOutput {
  FootPose pose;
  double z_m = 0.0;
  double vx_m_s = 0.0;
  double vy_m_s = 0.0;
  double vz_m_s = 0.0;
  double vtheta_rad_s = 0.0;
};

// A 3-knot clamped cubic spline (p0 at 0, p1 at h, p2 at 2h, zero end slopes) at t in [0, 2h].
struct SplineSample {
  double value = 0.0;
  double rate = 0.0;
};
[[nodiscard]] SplineSample clamped_spline3(double p0, double p1, double p2, double h, double t);

// The horizontal time law: sigma(s) in [0, 1] and its rate d sigma / ds at s in [0, 1] (clamped
// outside), ramp fraction r in (0, 1/2].
[[nodiscard]] SplineSample swing_progress(double s, double ramp_fraction);

// Pure, allocation-free.
[[nodiscard]] SwingOutput plan_swing(const SwingInput& in, const SwingParams& p);

}  // namespace strider::planning
