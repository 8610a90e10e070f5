#pragma once
// Shared test fixtures: a representative NAO two-mass split and walk settings, the three
// models, and an RK4 integrator of a model's exact continuous dynamics.
//
// The split (m_c, m_to, l, z_c, z_to) is a test fixture in the range of the simulated NAO
// (total mass about 4.9 kg, torso + head + arms about 2 kg); the walk engine takes the robot
// stage's computed values.

#include <string>

#include "strider/planning/dynamics_model.hpp"

namespace strider::testing {

inline planning::TwoMassSplit nao_like_split() {
  planning::TwoMassSplit s;
  s.lower_body_mass_kg = 2.9;
  s.torso_mass_kg = 2.0;
  s.torso_length_m = 0.10;
  s.com_height_m = 0.26;
  s.torso_height_m = 0.36;
  return s;
}

// Omnidirectional-walk setting of the paper (step time 0.2 s) with a visible COM motion.
inline planning::VerticalComMotion walk_com_motion() {
  return planning::VerticalComMotion{0.24, 0.004, 0.0, 0.2};
}

// The paper's best parameter set (table "The best parameters"): T_ss = 0.1274 s,
// A_z = -0.004 m; A_z w^2 = 9.73 m/s^2 almost cancels gravity at the COM's lowest point.
inline planning::VerticalComMotion paper_best_com_motion() {
  return planning::VerticalComMotion{0.24, -0.004, 0.0, 0.1274};
}

inline std::string kind_name(planning::DynamicsModelKind k) { return std::string(planning::dynamics_model_name(k)); }

// Fine RK4 of dX/dt = A(mu(t)) X + B(mu(t)) u (u held) over [t0, t0 + dt]. With
// `frozen_mu` > 0, mu is held at that value instead (the cycle-averaged model).
inline planning::StateVector rk4(const planning::DynamicsModel& model, double t0, double dt,
                                 planning::StateVector x, const planning::InputVector& u,
                                 int substeps, double frozen_mu = 0.0) {
  const double h = dt / substeps;
  auto f = [&](double t, const planning::StateVector& s) -> planning::StateVector {
    if (frozen_mu > 0.0) {
      const planning::ContinuousStateSpace ss = model.continuous(frozen_mu);
      return ss.a * s + ss.b * u;
    }
    return model.derivative(t, s, u);
  };
  for (int i = 0; i < substeps; ++i) {
    const double t = t0 + i * h;
    const planning::StateVector k1 = f(t, x);
    const planning::StateVector k2 = f(t + 0.5 * h, x + 0.5 * h * k1);
    const planning::StateVector k3 = f(t + 0.5 * h, x + 0.5 * h * k2);
    const planning::StateVector k4 = f(t + h, x + h * k3);
    x += (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
  }
  return x;
}

}  // namespace strider::testing
