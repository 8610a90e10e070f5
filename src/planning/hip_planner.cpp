#include "strider/planning/hip_planner.hpp"

#include <cmath>

namespace strider::planning {

HipModel hip_model(const DynamicsModel& model) {
  HipModel h;
  const ModelCoefficients c = model.coefficients(model.step_mean_mu());
  h.mu_1_s2 = c.mu_1_s2;
  h.theta_gain_m = c.theta_gain_m;
  h.theta_accel_gain_m = c.theta_accel_gain_m;
  h.step_period_s = model.com_motion().step_period_s;
  h.has_torso = model.kind() == DynamicsModelKind::TwoMass;
  return h;
}

HipAxisOutput plan_hip_axis(const HipAxisInput& in, const HipModel& m) {
  const double mu = m.mu_1_s2;
  const double sq = std::sqrt(mu);
  const double tf = m.step_period_s;
  HipAxisOutput out;

  // Torso sinusoid and the particular solution of its oscillating part.
  double kappa = 0.0;
  SinusoidSample th_t{};
  SinusoidSample th_0{};
  SinusoidSample th_f{};
  double theta0 = 0.0;
  if (m.has_torso) {
    theta0 = in.torso_rad.offset;
    const double w = 2.0 * kPi / (tf * static_cast<double>(in.torso_rad.period_steps));
    kappa = -(mu * m.theta_gain_m + m.theta_accel_gain_m * w * w) / (mu + w * w);
    th_t = sample(in.torso_rad, in.t_s, tf, in.swing);
    th_0 = sample(in.torso_rad, 0.0, tf, in.swing);
    th_f = sample(in.torso_rad, tf, tf, in.swing);
  }
  // x_f: the total COM x_c + a theta_to midway between the support feet (see the header).
  out.xf_m = 0.5 * (in.support_m + in.next_support_m) - m.theta_gain_m * th_f.value;
  const double g0 = in.zmp_m - m.theta_gain_m * theta0;
  const double xp_t = kappa * (th_t.value - theta0);
  const double xp_0 = kappa * (th_0.value - theta0);
  const double xp_f = kappa * (th_f.value - theta0);

  // eq. (9) for x - x_p with the constant g0 and t_0 = 0, written in h = x - x_p - g0:
  //   h(t) = [-h_f sinh(sqrt(mu) t) + h_0 sinh(sqrt(mu)(t - t_f))] / sinh(sqrt(mu)(0 - t_f)).
  const double h0 = in.x0_m - xp_0 - g0;
  const double hf = out.xf_m - xp_f - g0;
  const double den = std::sinh(sq * (0.0 - tf));
  const double s1 = std::sinh(sq * in.t_s);
  const double s2 = std::sinh(sq * (in.t_s - tf));
  const double c1 = std::cosh(sq * in.t_s);
  const double c2 = std::cosh(sq * (in.t_s - tf));
  const double h = (-hf * s1 + h0 * s2) / den;
  const double hd = sq * (-hf * c1 + h0 * c2) / den;

  out.com_m = g0 + xp_t + h;
  out.com_velocity_m_s = kappa * th_t.rate + hd;
  out.com_accel_m_s2 = kappa * th_t.accel + mu * h;
  out.torso_rad = th_t;
  out.g_m = in.zmp_m - m.theta_gain_m * th_t.value + m.theta_accel_gain_m / mu * th_t.accel;

  if (m.has_torso) {
    out.reference = StateVector(4);
    out.reference << out.com_m, out.com_velocity_m_s, th_t.value, th_t.rate;
    const double rate_next = sample(in.torso_rad, in.t_s + m.cycle_s, tf, in.swing).rate;
    out.reference_input = InputVector(2);
    out.reference_input << in.zmp_m, (rate_next - th_t.rate) / m.cycle_s;
  } else {
    out.reference = StateVector(2);
    out.reference << out.com_m, out.com_velocity_m_s;
    out.reference_input = InputVector(1);
    out.reference_input << in.zmp_m;
  }
  return out;
}

}  // namespace strider::planning
