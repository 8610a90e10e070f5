#pragma once
// The three dynamics models of the paper (section 3) behind one interface, per axis: the
// sagittal (x) and frontal (y) planes use the same equations (paper, section 3.2).
//
//   Lipm            eq. (2):  x_c'' = omega^2 (x_c - p),  omega^2 = g / z_0 (constant).
//   LipmVerticalCom eq. (2) with eq. (3): the COM moves vertically, z_c(t) = z_0 + A_z cos(..).
//                   Eq. (1) for one mass gives x_c'' = omega^2(t) (x_c - p) with
//                   omega^2(t) = (g + z_c''(t)) / z_c(t): omega^2 is not constant over a step.
//   TwoMass         eq. (4): x_c'' = mu (x_c + alpha l/(1+alpha) theta_to - p)
//                                    - alpha beta l/(1+alpha beta) theta_to'',
//                   mu = (1+alpha)/(1+alpha beta) omega^2(t); with the vertical COM motion of
//                   eq. (3) as in the paper's model (c) ("LIPM + vertical motion + torso");
//                   A_z = 0 gives eq. (4) with constant omega^2 = g / z_0.
//
// Derivation of the time-varying mu (two masses, eq. (1)): with the torso moving vertically
// with the COM (z_to'' = z_c''), x_to = x_c + l theta_to and beta = z_to / z_c held at the
// robot's value, eq. (1) gives exactly eq. (4) with omega^2 = (g + z_c'') / z_c. For alpha = 0
// it reduces to the single-mass case.
//
// Linearisation of the time variation (documented choice): within one control cycle
// [t, t + dt] mu is replaced by its average over the cycle, mu_bar = (1/dt) int mu dt. The
// discrete transition exp([A(mu_bar) B(mu_bar); 0 0] dt) is then the first Magnus term of the
// exact time-varying flow (the augmented matrix is affine in mu); the error is the second Magnus
// term, O(dt^3 dmu/dt), quantified in tests/control/test_models.cpp. mu(t) repeats every step,
// so the controller holds one discrete model (and one pair of gains) per cycle of the step
// ("phase bin"); a time-invariant model has one bin. The hip planner (eq. (9)) needs a constant
// mu; it uses the step average of mu (model.step_mean_mu()).
//
// State space, eq. (5), per axis:
//   TwoMass: X = [x_c, x_c', theta_to, theta_to'], u = [p, theta_to''], y = C X with C = I.
//   Lipm, LipmVerticalCom: the torso states drop out, X = [x_c, x_c'], u = [p], C = I.
// The masses and lengths come from the robot stage (TwoMassSplit), never typed in here.

#include <array>
#include <optional>
#include <string_view>

#include <Eigen/Core>

#include "strider/planning/sinusoid_planner.hpp"

namespace strider::planning {

inline constexpr int kMaxStates = 4;
inline constexpr int kMaxInputs = 2;

// Fixed-capacity, runtime-sized matrices: no heap allocation ever, whatever the model.
using StateVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxStates, 1>;
using InputVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxInputs, 1>;
using StateMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxStates, kMaxStates>;
using InputMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxStates, kMaxInputs>;

enum class DynamicsModelKind { Lipm, LipmVerticalCom, TwoMass };

// The models' names, one spelling for the parameter files, the flags and the scenarios' tables.
struct DynamicsModelName {
  DynamicsModelKind kind;
  std::string_view name;
};
inline constexpr std::array<DynamicsModelName, 3> kDynamicsModelNames{{
    {DynamicsModelKind::Lipm, "lipm"},
    {DynamicsModelKind::LipmVerticalCom, "lipm_vertical_com"},
    {DynamicsModelKind::TwoMass, "two_mass"},
}};
std::string_view dynamics_model_name(DynamicsModelKind kind);
std::optional<DynamicsModelKind> dynamics_model_kind(std::string_view name);  // nullopt: no such model

// The robot's two-mass split (computed by the robot stage from its mass data).
struct TwoMassSplit {
  double lower_body_mass_kg = 0.0;  // m_c
  double torso_mass_kg = 0.0;       // m_to
  double torso_length_m = 0.0;      // l: hip to torso COM
  double com_height_m = 0.0;        // z_c at the robot's reference posture
  double torso_height_m = 0.0;      // z_to at the same posture
};

// Continuous state space of eq. (5) at one value of mu.
struct ContinuousStateSpace {
  StateMatrix a;
  InputMatrix b;
  StateMatrix c;
};

// Coefficients of eq. (4), in the form x_c'' = mu (x_c + a_theta theta - p) - b_theta theta''.
struct ModelCoefficients {
  double mu_1_s2 = 0.0;        // mu (omega^2 for the LIPM variants)
  double theta_gain_m = 0.0;   // alpha l / (1 + alpha); 0 for the LIPM variants
  double theta_accel_gain_m = 0.0;  // alpha beta l / (1 + alpha beta); 0 for the LIPM variants
};

class DynamicsModel {
 public:
  // Throws std::invalid_argument naming the offending value: non-positive masses or heights,
  // a step period <= 0, |A_z| >= z_0, or a vertical motion whose peak downward acceleration
  // |A_z| (2 pi / T)^2 reaches g (mu(t) would turn negative: the feet would leave the ground).
  DynamicsModel(DynamicsModelKind kind, const TwoMassSplit& robot, const VerticalComMotion& com);

  [[nodiscard]] DynamicsModelKind kind() const { return kind_; }
  [[nodiscard]] int state_dim() const { return kind_ == DynamicsModelKind::TwoMass ? 4 : 2; }
  [[nodiscard]] int input_dim() const { return kind_ == DynamicsModelKind::TwoMass ? 2 : 1; }
  [[nodiscard]] bool time_varying() const;
  [[nodiscard]] const VerticalComMotion& com_motion() const { return com_; }
  [[nodiscard]] double alpha() const { return alpha_; }
  [[nodiscard]] double beta() const { return beta_; }
  [[nodiscard]] double torso_length_m() const { return torso_length_m_; }

  // mu at time t_s in the step (constant for Lipm and for A_z = 0).
  [[nodiscard]] double mu(double t_s) const;
  // Average of mu over [t0_s, t1_s] (closed form of the integral of (g + z'')/z is not
  // elementary; 8-point Gauss-Legendre per cycle, exact to ~1e-15 for these smooth functions).
  [[nodiscard]] double mean_mu(double t0_s, double t1_s) const;
  // Average of mu over one step (used by the hip planner, eq. (9)).
  [[nodiscard]] double step_mean_mu() const { return step_mean_mu_; }

  [[nodiscard]] ModelCoefficients coefficients(double mu_1_s2) const;
  // eq. (5) with the given mu.
  [[nodiscard]] ContinuousStateSpace continuous(double mu_1_s2) const;
  // The right-hand side dX/dt = A(mu(t)) X + B(mu(t)) u of the exact (time-varying) model.
  [[nodiscard]] StateVector derivative(double t_s, const StateVector& x, const InputVector& u) const;

 private:
  DynamicsModelKind kind_;
  VerticalComMotion com_;
  double alpha_ = 0.0;
  double beta_ = 1.0;
  double torso_length_m_ = 0.0;
  double step_mean_mu_ = 0.0;
};

}  // namespace strider::planning
