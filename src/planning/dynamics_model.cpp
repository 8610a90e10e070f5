#include "strider/planning/dynamics_model.hpp"

#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

#include "strider/common/units.hpp"

namespace strider::planning {

std::string_view dynamics_model_name(DynamicsModelKind kind) {
  for (const DynamicsModelName& n : kDynamicsModelNames)
    if (n.kind == kind) return n.name;
  return "unknown";
}

std::optional<DynamicsModelKind> dynamics_model_kind(std::string_view name) {
  for (const DynamicsModelName& n : kDynamicsModelNames)
    if (n.name == name) return n.kind;
  return std::nullopt;
}
namespace {

void require_positive(double v, const char* what) {
  if (!(v > 0.0)) {
    throw std::invalid_argument(std::string("DynamicsModel: ") + what + " = " +
                                std::to_string(v) + " (expected > 0)");
  }
}

// 8-point Gauss-Legendre nodes and weights on [-1, 1].
constexpr std::array<double, 8> kGlNodes{-0.9602898564975363, -0.7966664774136267,
                                         -0.5255324099163290, -0.1834346424956498,
                                         0.1834346424956498,  0.5255324099163290,
                                         0.7966664774136267,  0.9602898564975363};
constexpr std::array<double, 8> kGlWeights{0.1012285362903763, 0.2223810344533745,
                                           0.3137066458778873, 0.3626837833783620,
                                           0.3626837833783620, 0.3137066458778873,
                                           0.2223810344533745, 0.1012285362903763};

}  // namespace

DynamicsModel::DynamicsModel(DynamicsModelKind kind, const TwoMassSplit& robot,
                             const VerticalComMotion& com)
    : kind_(kind), com_(com) {
  require_positive(com.height_m, "COM height z_0 (m)");
  require_positive(com.step_period_s, "step period (s)");
  if (kind_ != DynamicsModelKind::Lipm && !(std::abs(com.amplitude_m) < com.height_m)) {
    throw std::invalid_argument("DynamicsModel: COM amplitude A_z = " +
                                std::to_string(com.amplitude_m) +
                                " m must be smaller than the COM height " +
                                std::to_string(com.height_m) + " m");
  }
  if (kind_ == DynamicsModelKind::TwoMass) {
    require_positive(robot.lower_body_mass_kg, "lower-body mass m_c (kg)");
    require_positive(robot.torso_mass_kg, "torso mass m_to (kg)");
    require_positive(robot.torso_length_m, "torso length l (m)");
    require_positive(robot.com_height_m, "reference COM height z_c (m)");
    require_positive(robot.torso_height_m, "reference torso height z_to (m)");
    alpha_ = robot.torso_mass_kg / robot.lower_body_mass_kg;  // eq. (4): alpha = m_to / m_c
    beta_ = robot.torso_height_m / robot.com_height_m;        // eq. (4): beta = z_to / z_c
    torso_length_m_ = robot.torso_length_m;
  }
  if (time_varying()) {
    // g + z'' must stay positive: otherwise the COM would fall faster than gravity and the feet
    // leave the ground (no contact force, mu < 0).
    const double w = 2.0 * kPi / com_.step_period_s;
    const double peak_accel = std::abs(com_.amplitude_m) * w * w;
    if (!(peak_accel < kGravity_m_s2)) {
      throw std::invalid_argument(
          "DynamicsModel: the vertical COM motion (eq. 3) peaks at |A_z| (2 pi / T)^2 = " +
          std::to_string(peak_accel) + " m/s^2 with A_z = " + std::to_string(com_.amplitude_m) +
          " m, T = " + std::to_string(com_.step_period_s) + " s (expected < g = " +
          std::to_string(kGravity_m_s2) + " m/s^2)");
    }
  }
  step_mean_mu_ = mean_mu(0.0, com_.step_period_s);
}

bool DynamicsModel::time_varying() const {
  return kind_ != DynamicsModelKind::Lipm && com_.amplitude_m != 0.0;
}

double DynamicsModel::mu(double t_s) const {
  double omega2 = kGravity_m_s2 / com_.height_m;  // eq. (2)
  if (time_varying()) {
    const SinusoidSample z = com_.sample(t_s);  // eq. (3)
    omega2 = (kGravity_m_s2 + z.accel) / z.value;
  }
  return (1.0 + alpha_) / (1.0 + alpha_ * beta_) * omega2;  // eq. (4): mu
}

double DynamicsModel::mean_mu(double t0_s, double t1_s) const {
  if (!time_varying() || t1_s == t0_s) return mu(t0_s);
  const double half = 0.5 * (t1_s - t0_s);
  const double mid = 0.5 * (t1_s + t0_s);
  double sum = 0.0;
  for (std::size_t i = 0; i < kGlNodes.size(); ++i) sum += kGlWeights[i] * mu(mid + half * kGlNodes[i]);
  return 0.5 * sum;
}

ModelCoefficients DynamicsModel::coefficients(double mu_1_s2) const {
  ModelCoefficients c;
  c.mu_1_s2 = mu_1_s2;
  c.theta_gain_m = alpha_ * torso_length_m_ / (1.0 + alpha_);
  c.theta_accel_gain_m = alpha_ * beta_ * torso_length_m_ / (1.0 + alpha_ * beta_);
  return c;
}

ContinuousStateSpace DynamicsModel::continuous(double mu_1_s2) const {
  const int n = state_dim();
  const int m = input_dim();
  ContinuousStateSpace ss;
  ss.a = StateMatrix::Zero(n, n);
  ss.b = InputMatrix::Zero(n, m);
  ss.c = StateMatrix::Identity(n, n);
  const ModelCoefficients k = coefficients(mu_1_s2);
  // eq. (5)
  ss.a(0, 1) = 1.0;
  ss.a(1, 0) = k.mu_1_s2;
  ss.b(1, 0) = -k.mu_1_s2;
  if (kind_ == DynamicsModelKind::TwoMass) {
    ss.a(1, 2) = k.mu_1_s2 * k.theta_gain_m;
    ss.a(2, 3) = 1.0;
    ss.b(1, 1) = -k.theta_accel_gain_m;
    ss.b(3, 1) = 1.0;
  }
  return ss;
}

StateVector DynamicsModel::derivative(double t_s, const StateVector& x,
                                      const InputVector& u) const {
  const ContinuousStateSpace ss = continuous(mu(t_s));
  return ss.a * x + ss.b * u;
}

}  // namespace strider::planning
