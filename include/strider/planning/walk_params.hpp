#pragma once
// The planners' parameters (block `walk` of params/walk.yaml; the LQG's weights are the
// sub-block `walk.lqg`, declared in control/walk_params.hpp). Declared once with unit, default,
// bounds and meaning in src/planning/walk_params.cpp; converted to the planners' own structs by
// the functions below (start-up only).

#include "strider/common/params.hpp"
#include "strider/planning/dynamics_model.hpp"
#include "strider/planning/footstep_planner.hpp"
#include "strider/planning/sinusoid_planner.hpp"
#include "strider/planning/swing_planner.hpp"
#include "strider/planning/zmp_planner.hpp"

namespace strider::planning {

// How the step period T_ss + T_ds meets the 20 ms control cycle. The walk samples its plan once
// a cycle; a period off the cycle's multiples moves those samples through the step from one step
// to the next, and a fast walk's speed and balance depend on where they fall
// (docs/walk_tracking.md). WholeCycles rounds the period to whole cycles, T_ss taking the
// difference, so every step is sampled at the same times.
enum class StepTiming { AsGiven, WholeCycles };

struct WalkPlannerParams {
  DynamicsModelKind model = DynamicsModelKind::TwoMass;
  StepTiming step_timing = StepTiming::AsGiven;
  double single_support_s = 0.2;   // T_ss as written; the planners take single_support_s(p)
  double double_support_s = 0.0;   // T_ds
  FootstepParams footsteps;
  double swing_height_m = 0.03;    // Z_swing
  double swing_ramp_fraction = 0.5;  // the swing's horizontal time law (swing_planner.hpp)
  double com_height_m = 0.24;      // z_0 of eq. (3)
  double com_amplitude_m = 0.0;    // A_z
  double com_phase_rad = 0.0;      // phi
  double torso_inclination_rad = 0.0;  // TI_to: sagittal lean offset
  double torso_amplitude_rad = 0.0;    // A_to: sagittal lean amplitude (one step period)
  double torso_phase_rad = kPi / 2;
  double torso_sway_amplitude_rad = 0.0;  // frontal lean amplitude (two-step period)
  double torso_sway_phase_rad = kPi / 2;
  double arm_swing_offset_rad = 0.0;
  double arm_swing_amplitude_rad = 0.0;   // two-step period
  double arm_swing_phase_rad = 0.0;
  WalkCommand default_command;            // (X, Y, alpha) when the caller gives none
};

// Declares the planner keys inside an already opened block (`walk`).
void declare_block(params::Block& walk, WalkPlannerParams& p);

// T_ss as the planners and the state machine use it: as written, or (WholeCycles) the period
// rounded to whole cycles (at least one) less T_ds, never below half a cycle.
[[nodiscard]] double single_support_s(const WalkPlannerParams& p);
[[nodiscard]] double step_period_s(const WalkPlannerParams& p);
// The footstep planner turns by the step angle alpha every two steps (footstep_planner.hpp), so a
// turn rate omega is alpha = omega * 2 * step period, and back.
[[nodiscard]] constexpr double step_angle_for_turn_rate(double rate_rad_s, double step_period_s) {
  return rate_rad_s * 2.0 * step_period_s;
}
[[nodiscard]] constexpr double turn_rate_for_step_angle(double alpha_rad, double step_period_s) {
  return alpha_rad / (2.0 * step_period_s);
}
// The walk's forward command: its own (default_command) when that has a step length (a tuned
// file's X, Y and alpha, the GA's straight walk of eq. (10)), else the largest step straight
// ahead (footsteps.max_step_length_m, 0, 0). The max-speed, straight and stability scenarios walk
// with it, the last two adding their turns to its alpha.
[[nodiscard]] WalkCommand forward_command(const WalkPlannerParams& p);
// `forward` turning by `turn_rad` more per step angle: alpha = forward's + turn_rad, clamped to
// +-max_step_angle_rad (the footstep planner's bound).
[[nodiscard]] WalkCommand with_turn(const WalkCommand& forward, double turn_rad, double max_step_angle_rad);
[[nodiscard]] VerticalComMotion com_motion(const WalkPlannerParams& p);
[[nodiscard]] SinusoidParams sinusoid_params(const WalkPlannerParams& p);
[[nodiscard]] ZmpParams zmp_params(const WalkPlannerParams& p);
[[nodiscard]] SwingParams swing_params(const WalkPlannerParams& p);

}  // namespace strider::planning
