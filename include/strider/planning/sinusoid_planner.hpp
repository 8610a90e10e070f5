#pragma once
// The global sinusoid planner (paper, section 5, fourth planner): COM height (eq. (3)), torso
// angles and arm swing as sinusoids of the time in the step.
//
// Time and phase: t_s is the time since the start of the current step, in [0, T) with
// T = step period (single + double support). A sinusoid with period_steps = 1 repeats every
// step (COM height, sagittal torso motion); one with period_steps = 2 spans a full gait cycle
// (left step + right step: frontal torso sway, arm swing) and takes the swing side into
// account: a step with the right foot swinging is the second half of the cycle. That makes the
// planner mirror-symmetric: swapping the swing side negates every two-step sinusoid's
// oscillation (offset kept), which is what swapping the robot's left and right does.
//
// Sign conventions (robot frame x forward, y left, z up). The torso angle of each axis is a
// lean: the torso COM sits at x_to = x_c + l theta_to (eq. (4)), so theta_to is positive when the
// torso leans towards +axis. Sagittal: torso_lean_x_rad = torso pitch (rotation about +y).
// Frontal: torso_lean_y_rad = lean to the left = minus the torso roll (rotation about +x).
// Arm swing is the left shoulder pitch offset, positive moving the left arm forward; the right
// arm gets the opposite oscillation about the same offset.

#include "strider/common/joints.hpp"
#include "strider/common/units.hpp"

namespace strider::planning {

// The planners' sides are the robot's (strider::Side, common/joints.hpp).
using strider::other;
using strider::Side;

// value(t) = offset + amplitude * cos(2 pi t / (period_steps T) + phase), with derivatives.
struct Sinusoid {
  double offset = 0.0;
  double amplitude = 0.0;
  double phase_rad = 0.0;
  int period_steps = 1;  // 1: one step, 2: a gait cycle (left + right step)
};

struct SinusoidSample {
  double value = 0.0;
  double rate = 0.0;   // d/dt, unit per second
  double accel = 0.0;  // d2/dt2, unit per second^2
};

// Samples s at the time t_s in a step of period step_period_s, the step's swing foot being
// `swing` (only used by two-step sinusoids).
[[nodiscard]] SinusoidSample sample(const Sinusoid& s, double t_s, double step_period_s,
                                    Side swing);

// eq. (3): z_c = z_0 + A_z cos(2 pi t / StepTime + phi). The same expression serves the COM
// height planner and the vertical-motion dynamics models (one implementation).
struct VerticalComMotion {
  double height_m = 0.26;      // z_0, mean COM height while walking
  double amplitude_m = 0.0;    // A_z
  double phase_rad = 0.0;      // phi
  double step_period_s = 0.2;  // StepTime (single + double support)

  [[nodiscard]] SinusoidSample sample(double t_s) const {
    return planning::sample(Sinusoid{height_m, amplitude_m, phase_rad, 1}, t_s, step_period_s,
                            Side::Left);
  }
};

struct SinusoidParams {
  VerticalComMotion com;     // eq. (3); step_period_s is the step period for every sinusoid
  Sinusoid torso_lean_x_rad;  // sagittal lean = pitch (offset = torso inclination TI_to)
  Sinusoid torso_lean_y_rad;  // frontal lean to the left (usually period_steps = 2, offset 0)
  Sinusoid arm_swing_rad;    // left shoulder pitch offset (usually period_steps = 2)
};

struct SinusoidInput {
  double t_s = 0.0;                   // time since the start of the step
  Side swing = Side::Left;            // swing foot of the current step
  double com_height_offset_m = 0.0;   // the residual policy's COM-height output (last cycle)
};

struct SinusoidOutput {
  SinusoidSample com_height_m;
  SinusoidSample torso_lean_x_rad;
  SinusoidSample torso_lean_y_rad;
  double left_arm_swing_rad = 0.0;
  double right_arm_swing_rad = 0.0;
};

// Pure function of its inputs, allocation-free.
[[nodiscard]] SinusoidOutput plan_sinusoids(const SinusoidInput& in, const SinusoidParams& p);

}  // namespace strider::planning
