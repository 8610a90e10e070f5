#include "strider/planning/walk_params.hpp"

#include <algorithm>

#include "strider/common/units.hpp"

namespace strider::planning {

void declare_block(params::Block& walk, WalkPlannerParams& p) {
  using namespace strider::params;
  std::array<Choice<DynamicsModelKind>, kDynamicsModelNames.size()> models;
  std::transform(kDynamicsModelNames.begin(), kDynamicsModelNames.end(), models.begin(),
                 [](const DynamicsModelName& n) { return Choice<DynamicsModelKind>{n.name, n.kind}; });
  walk.choice<DynamicsModelKind>(
      "model", p.model, std::span<const Choice<DynamicsModelKind>>(models), DynamicsModelKind::TwoMass,
      "Dynamics model: lipm (eq. 2), lipm_vertical_com (eq. 2 + eq. 3), two_mass (eq. 4 + eq. 3).");
  walk.choice<StepTiming>(
      "step_timing", p.step_timing, {{"as_given", StepTiming::AsGiven}, {"whole_cycles", StepTiming::WholeCycles}},
      StepTiming::AsGiven,
      "as_given: T_ss and T_ds as written; whole_cycles: the step period rounded to whole 20 ms cycles, T_ss taking the difference.");
  walk.real("single_support_s", p.single_support_s,
            {.unit = kSeconds, .def = 0.2, .min = 0.06, .max = 1.0,
             .doc = "T_ss: single-support time of a step (the paper's step time)."});
  walk.real("double_support_s", p.double_support_s,
            {.unit = kSeconds, .def = 0.0, .min = 0.0, .max = 0.5,
             .doc = "T_ds: double-support time of eq. (7); 0 as in the paper."});

  Block f = walk.block("footstep", "Footstep planner limits (per step, support-foot frame).");
  FootstepParams& fp = p.footsteps;
  f.real("nominal_foot_distance_m", fp.nominal_foot_distance_m,
         {.unit = kMeters, .def = 0.10, .min = 0.04, .max = 0.3,
          .doc = "Lateral distance of the feet when walking in place."});
  f.real("max_step_length_m", fp.max_step_length_m,
         {.unit = kMeters, .def = 0.10, .min = 0.0, .max = 0.3, .doc = "Limit on X forward."});
  f.real("max_backward_step_length_m", fp.max_backward_step_length_m,
         {.unit = kMeters, .def = 0.10, .min = 0.0, .max = 0.3, .doc = "Limit on X backward (-X)."});
  f.real("max_step_width_m", fp.max_step_width_m,
         {.unit = kMeters, .def = 0.05, .min = 0.0, .max = 0.2, .doc = "Limit on |Y|."});
  f.real("max_step_angle_deg", fp.max_step_angle_rad,
         {.unit = kDegrees, .def = 20.0, .min = 0.0, .max = 60.0, .doc = "Limit on |alpha|."});
  f.real("turn_shortening_angle_deg", fp.turn_shortening_angle_rad,
         {.unit = kDegrees, .def = 0.0, .min = 0.0, .max = 180.0,
          .doc = "The step length is scaled by 1 - |alpha| / this (not below 0): a turning walk steps shorter. 0: never."});
  f.reals("forward_speed_curve_m_s", fp.forward_speed_curve_m_s,
          {.unit = kMetersPerSecond, .def = {-1.0, -0.75, -0.5, -0.25, 0.0, 0.25, 0.5, 0.75, 1.0}, .min = -5.0, .max = 5.0,
           .doc = "The forward speed walked with the step held at -1, -3/4, ..., 3/4, 1 of the largest (backward, forward), "
                  "rising from below 0 to above it (measured: steer_on_server.py hold on a linear curve); VX of the steering "
                  "is a fraction of the speed at 1 forward, of that at -1 back. -1 -0.75 ... 1: the speed in proportion to "
                  "the step."});
  f.reals("sideways_speed_curve_m_s", fp.sideways_speed_curve_m_s,
          {.unit = kMetersPerSecond, .def = {0.25, 0.5, 0.75, 1.0}, .min = 0.001, .max = 5.0,
           .doc = "The sideways speed walked with the step held at 1/4, 1/2, 3/4 and 1 of the widest, rising (measured as "
                  "the forward curve); VY of the steering is a fraction of the speed at 1. 0.25 0.5 0.75 1: in proportion."});
  f.reals("speed_envelope_turn_deg_s", fp.speed_envelope_turn_rad_s,
          {.unit = kDegPerSecond, .def = {60.0, 90.0}, .min = 1.0, .max = 1000.0,
           .doc = "The steering's speed envelope: |(VX, VY)| up to 1 at turn rates up to the first (deg/s), held to 1/2 from "
                  "the second on, linearly between; the second above the first."});
  f.real("min_foot_distance_m", fp.min_foot_distance_m,
         {.unit = kMeters, .def = 0.08, .min = 0.02, .max = 0.3,
          .doc = "Least lateral distance of the swing foot from the support foot (no crossing)."});
  f.real("max_foot_distance_m", fp.max_foot_distance_m,
         {.unit = kMeters, .def = 0.20, .min = 0.05, .max = 0.5,
          .doc = "Largest distance of the swing foot from the support foot."});
  f.real("sole_clearance_m", fp.sole_clearance_m,
         {.unit = kMeters, .def = 0.02, .min = 0.0, .max = 0.1,
          .doc = "Least gap between the soles when a step turns the swing foot (the server freezes overlapping feet)."});

  Block s = walk.block("swing", "Swing-leg planner.");
  s.real("height_m", p.swing_height_m,
         {.unit = kMeters, .def = 0.03, .min = 0.0, .max = 0.12,
          .doc = "Z_swing: swing foot height at the apex, mid-step."});
  s.real("ramp_fraction", p.swing_ramp_fraction,
         {.unit = kUnitless, .def = 0.5, .min = 0.05, .max = 0.5,
          .doc = "Fraction of T_ss over which the swing foot speeds up (and slows down) horizontally; 0.5: the paper's cubic spline, less: a flatter, lower-peak speed."});

  Block c = walk.block("com", "COM height sinusoid, eq. (3).");
  c.real("height_m", p.com_height_m,
         {.unit = kMeters, .def = 0.24, .min = 0.1, .max = 0.45, .doc = "z_0: mean COM height."});
  c.real("amplitude_m", p.com_amplitude_m,
         {.unit = kMeters, .def = 0.0, .min = -0.03, .max = 0.03,
          .doc = "A_z: amplitude (|A_z| (2 pi / T)^2 must stay below g)."});
  c.real("phase_deg", p.com_phase_rad,
         {.unit = kDegrees, .def = 0.0, .min = -180.0, .max = 180.0, .doc = "phi: phase shift."});

  Block t = walk.block("torso", "Torso lean sinusoids (sagittal per step, frontal per gait cycle).");
  t.real("inclination_deg", p.torso_inclination_rad,
         {.unit = kDegrees, .def = 0.0, .min = -20.0, .max = 20.0,
          .doc = "TI_to: forward lean offset of the torso."});
  t.real("amplitude_deg", p.torso_amplitude_rad,
         {.unit = kDegrees, .def = 0.0, .min = -10.0, .max = 10.0,
          .doc = "A_to: sagittal lean amplitude, one period per step."});
  t.real("phase_deg", p.torso_phase_rad,
         {.unit = kDegrees, .def = 90.0, .min = -180.0, .max = 180.0,
          .doc = "Sagittal phase; +-90 crosses the offset at step boundaries (continuous velocity)."});
  t.real("sway_amplitude_deg", p.torso_sway_amplitude_rad,
         {.unit = kDegrees, .def = 0.0, .min = -10.0, .max = 10.0,
          .doc = "Frontal lean amplitude, one period per two steps."});
  t.real("sway_phase_deg", p.torso_sway_phase_rad,
         {.unit = kDegrees, .def = 90.0, .min = -180.0, .max = 180.0,
          .doc = "Frontal phase; 90 leans farthest over the support foot mid-step."});

  Block a = walk.block("arms", "Arm swing sinusoid (left shoulder pitch; right opposite).");
  a.real("offset_deg", p.arm_swing_offset_rad,
         {.unit = kDegrees, .def = 0.0, .min = -45.0, .max = 45.0, .doc = "Shoulder pitch offset."});
  a.real("amplitude_deg", p.arm_swing_amplitude_rad,
         {.unit = kDegrees, .def = 0.0, .min = -45.0, .max = 45.0,
          .doc = "Swing amplitude, one period per two steps."});
  a.real("phase_deg", p.arm_swing_phase_rad,
         {.unit = kDegrees, .def = 0.0, .min = -180.0, .max = 180.0, .doc = "Swing phase."});

  Block d = walk.block("command", "Walk command (per step) used when the caller gives none.");
  d.real("step_length_m", p.default_command.step_length_m,
         {.unit = kMeters, .def = 0.0, .min = -0.3, .max = 0.3, .doc = "X: step length."});
  d.real("step_width_m", p.default_command.step_width_m,
         {.unit = kMeters, .def = 0.0, .min = -0.2, .max = 0.2, .doc = "Y: step width (left +)."});
  d.real("step_angle_deg", p.default_command.step_angle_rad,
         {.unit = kDegrees, .def = 0.0, .min = -60.0, .max = 60.0,
          .doc = "alpha: step angle (counter-clockwise +)."});
}

double single_support_s(const WalkPlannerParams& p) {
  if (p.step_timing == StepTiming::AsGiven) return p.single_support_s;
  // Rounding moves T_ss by at most half a cycle, so one more cycle always lifts it to half a cycle.
  const double t_ss = whole_cycles_s(p.single_support_s + p.double_support_s) - p.double_support_s;
  return t_ss < 0.5 * kCycle_s ? t_ss + kCycle_s : t_ss;
}

double step_period_s(const WalkPlannerParams& p) { return single_support_s(p) + p.double_support_s; }

WalkCommand forward_command(const WalkPlannerParams& p) {
  if (p.default_command.step_length_m > 0.0) return p.default_command;
  return WalkCommand{p.footsteps.max_step_length_m, 0.0, 0.0};
}

WalkCommand with_turn(const WalkCommand& forward, double turn_rad, double max_step_angle_rad) {
  return {forward.step_length_m, forward.step_width_m,
          std::clamp(forward.step_angle_rad + turn_rad, -max_step_angle_rad, max_step_angle_rad)};
}

VerticalComMotion com_motion(const WalkPlannerParams& p) {
  return VerticalComMotion{p.com_height_m, p.com_amplitude_m, p.com_phase_rad, step_period_s(p)};
}

SinusoidParams sinusoid_params(const WalkPlannerParams& p) {
  SinusoidParams s;
  s.com = com_motion(p);
  s.torso_lean_x_rad = Sinusoid{p.torso_inclination_rad, p.torso_amplitude_rad, p.torso_phase_rad, 1};
  s.torso_lean_y_rad = Sinusoid{0.0, p.torso_sway_amplitude_rad, p.torso_sway_phase_rad, 2};
  s.arm_swing_rad = Sinusoid{p.arm_swing_offset_rad, p.arm_swing_amplitude_rad, p.arm_swing_phase_rad, 2};
  return s;
}

ZmpParams zmp_params(const WalkPlannerParams& p) {
  return ZmpParams{single_support_s(p), p.double_support_s};
}

SwingParams swing_params(const WalkPlannerParams& p) {
  return SwingParams{single_support_s(p), p.swing_height_m, p.swing_ramp_fraction};
}

}  // namespace strider::planning
