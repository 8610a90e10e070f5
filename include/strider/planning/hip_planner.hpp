#pragma once
// The hip planner (paper, section 5, fifth planner): eq. (4) solved as a boundary-value
// problem over one step, eq. (9), per axis.
//
// With g(t) = r_zmp - a theta(t) + (b / mu) theta''(t) (a = alpha l/(1+alpha),
// b = alpha beta l/(1+alpha beta)), eq. (4) reads x'' = mu (x - g(t)). For a constant g this is
// solved by eq. (9):
//   x(t) = g + [(g - x_f) sinh(sqrt(mu)(t - t0)) + (x_0 - g) sinh(sqrt(mu)(t - t_f))]
//              / sinh(sqrt(mu)(t_0 - t_f)).
// The torso angle of the two-mass model is a sinusoid (sinusoid planner), so g is not constant;
// we keep eq. (9) exact by splitting g = g_0 + (g - g_0) with g_0 = r_zmp - a theta_0 (theta_0
// the sinusoid's offset): the oscillating part has the closed-form particular solution
//   x_p(t) = kappa (theta(t) - theta_0),  kappa = -(mu a + b w^2) / (mu + w^2),
// (w the sinusoid's angular frequency), and eq. (9) is applied to x - x_p with the constant g_0
// and the boundary values shifted by x_p(t_0), x_p(t_f). With a constant torso (or the LIPM
// variants, a = b = 0) this is eq. (9) verbatim.
//
// Boundary values: t_0 = 0, t_f = T (the step period), x_0 = the COM at the start of the step
// (the previous step's x_f, so the COM is continuous across steps), and x_f midway between the
// current and the next support foot (paper, section 5): x_f = (f_i + f_{i+1}) / 2 - a theta(t_f).
// For the LIPM variants (a = 0) that is the paper's rule verbatim; for the two-mass model it puts
// the total COM, x_c + a theta_to (the ZMP-neutral point of eq. (4)), midway, so that a leaning
// torso shifts the hips back instead of dragging the whole COM off the feet.
// Velocity at step boundaries: eq. (9) fixes positions only. In a steady gait (constant command
// with Y = alpha = 0) the velocity is continuous as well when every torso sinusoid crosses its
// offset at the step boundaries (cosine phase +-pi/2); otherwise the reference velocity jumps
// and the LQG absorbs the jump.
// mu: constant over the step. For the vertical-COM models mu(t) varies; the planner uses its
// step average (DynamicsModel::step_mean_mu); the LQG works on the per-cycle mu.
// Double support: eq. (9) assumes a constant ZMP over the step (T_ds = 0, the paper's setting);
// with T_ds > 0 the planner keeps the single-support ZMP over the whole step and the
// difference is left to the LQG.

#include "strider/planning/dynamics_model.hpp"
#include "strider/planning/sinusoid_planner.hpp"

namespace strider::planning {

struct HipModel {
  double mu_1_s2 = 0.0;             // constant mu used by eq. (9)
  double theta_gain_m = 0.0;        // a
  double theta_accel_gain_m = 0.0;  // b
  double step_period_s = 0.0;       // t_f - t_0
  bool has_torso = false;           // two-mass model: the torso states are part of X
  double cycle_s = kCycle_s;        // control cycle of the LQG that consumes reference_input
};

[[nodiscard]] HipModel hip_model(const DynamicsModel& model);

struct HipAxisInput {
  double t_s = 0.0;            // time in the step, t - t_0
  double x0_m = 0.0;           // COM at the start of the step
  double support_m = 0.0;      // f_i (this axis)
  double next_support_m = 0.0; // f_{i+1}
  double zmp_m = 0.0;          // r_zmp in single support (eq. (7); f_i with T_ds = 0)
  Sinusoid torso_rad;          // this axis's torso lean (ignored by the LIPM variants)
  Side swing = Side::Left;     // swing foot of the step (phase of two-step sinusoids)
};

struct HipAxisOutput {
  double com_m = 0.0;
  double com_velocity_m_s = 0.0;
  double com_accel_m_s2 = 0.0;
  SinusoidSample torso_rad;    // theta_to, theta_to', theta_to'' (zero for the LIPM variants)
  double g_m = 0.0;            // g(t) of eq. (9)
  double xf_m = 0.0;           // the boundary value at t_f
  StateVector reference;       // X_r = [x_c, x_c' (, theta, theta')]
  // u_r = [r_zmp (, theta'' averaged over the coming cycle)]: the torso acceleration held by
  // the zero-order hold over [t, t + dt] is (theta'(t + dt) - theta'(t)) / dt, so that the
  // discrete model reproduces the planned torso velocity at the end of the cycle.
  InputVector reference_input;
};

// eq. (9). Pure, allocation-free.
[[nodiscard]] HipAxisOutput plan_hip_axis(const HipAxisInput& in, const HipModel& m);

}  // namespace strider::planning
