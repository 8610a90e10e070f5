// The DARE solver against a closed form and the Riccati residual, and every model's LQG design:
// residual below 1e-9 and stable closed loops, recomputed here independently of the solver.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include <Eigen/Eigenvalues>

#include "../planning/model_fixtures.hpp"
#include "strider/control/dare.hpp"
#include "strider/control/lqg.hpp"

namespace strider::control {
namespace {

using planning::DynamicsModel;
using planning::DynamicsModelKind;

TEST(Dare, ScalarMatchesClosedForm) {
  // X = a^2 X - a^2 X^2 / (r + X) + q  <=>  X^2 + (r - a^2 r - q) X - q r = 0.
  for (double a : {0.5, 1.0, 1.2, 3.0}) {
    const double q = 2.0;
    const double r = 0.7;
    const double p = r - a * a * r - q;
    const double expected = 0.5 * (-p + std::sqrt(p * p + 4 * q * r));
    const DareSolution s = solve_dare(Eigen::MatrixXd::Constant(1, 1, a),
                                      Eigen::MatrixXd::Constant(1, 1, 1.0),
                                      Eigen::MatrixXd::Constant(1, 1, q),
                                      Eigen::MatrixXd::Constant(1, 1, r), "scalar");
    EXPECT_NEAR(s.x(0, 0), expected, 1e-12 * expected) << a;
    EXPECT_NEAR(s.k(0, 0), expected * a / (r + expected), 1e-12) << a;
  }
}

// Joseph form of the same equation: X = (A - BK)' X (A - BK) + K' R K + Q; an identity that holds
// at the solution with K = (R + B'XB)^{-1} B'XA and is computed differently from the solver's
// own residual.
double joseph_residual(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b, const Eigen::MatrixXd& q,
                       const Eigen::MatrixXd& r, const Eigen::MatrixXd& x) {
  const Eigen::MatrixXd k = (r + b.transpose() * x * b).inverse() * b.transpose() * x * a;
  const Eigen::MatrixXd acl = a - b * k;
  const Eigen::MatrixXd rhs = acl.transpose() * x * acl + k.transpose() * r * k + q;
  return (x - rhs).norm() / std::max(1.0, x.norm());
}

TEST(Dare, RandomUnstableSystemsSolveToTightResidual) {
  std::mt19937 rng(42);
  std::normal_distribution<double> n01(0.0, 1.0);
  for (int trial = 0; trial < 20; ++trial) {
    const int n = 2 + trial % 5;
    const int m = 1 + trial % 3;
    Eigen::MatrixXd a(n, n), b(n, m), g(n, n);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) a(i, j) = 0.8 * n01(rng), g(i, j) = n01(rng);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < m; ++j) b(i, j) = n01(rng);
    const Eigen::MatrixXd q = g * g.transpose() + 0.1 * Eigen::MatrixXd::Identity(n, n);
    const Eigen::MatrixXd r = Eigen::MatrixXd::Identity(m, m) * (0.5 + trial * 0.1);
    const DareSolution s = solve_dare(a, b, q, r, "random");
    EXPECT_LT(joseph_residual(a, b, q, r, s.x), 1e-9) << trial;
    EXPECT_LT(spectral_radius(a - b * s.k), 1.0) << trial;
    EXPECT_GT(s.x.selfadjointView<Eigen::Lower>().eigenvalues().minCoeff(), 0.0) << trial;
  }
}

TEST(Dare, UnstabilisableSystemIsAClearStartupError) {
  // An unstable mode (2) that no input reaches.
  Eigen::MatrixXd a(2, 2);
  a << 2.0, 0.0, 0.0, 0.5;
  Eigen::MatrixXd b(2, 1);
  b << 0.0, 1.0;
  try {
    (void)solve_dare(a, b, Eigen::MatrixXd::Identity(2, 2), Eigen::MatrixXd::Identity(1, 1),
                     "unreachable mode");
    FAIL() << "expected DareError";
  } catch (const DareError& e) {
    EXPECT_NE(std::string(e.what()).find("unreachable mode"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("stabilisable"), std::string::npos) << e.what();
  }
  EXPECT_THROW((void)solve_dare(a, b, Eigen::MatrixXd::Identity(2, 2),
                                -Eigen::MatrixXd::Identity(1, 1), "R negative"),
               DareError);
}

struct ModelCase {
  DynamicsModelKind kind;
  planning::VerticalComMotion com;
  const char* name;
};

class LqgDesign : public ::testing::TestWithParam<ModelCase> {};

// Every phase bin of every model: both Riccati equations solved to a relative residual below
// 1e-9 (recomputed with the Joseph form) and both loops stable.
TEST_P(LqgDesign, RiccatiResidualsAndSpectralRadii) {
  const ModelCase& c = GetParam();
  const DynamicsModel model(c.kind, testing::nao_like_split(), c.com);
  const LqgController lqg(model, LqgParams{});
  const int n = lqg.state_dim();
  const int m = lqg.input_dim();
  const int na = n + m;
  const LqgParams p;
  Eigen::MatrixXd q = Eigen::MatrixXd::Zero(na, na), r = Eigen::MatrixXd::Zero(m, m);
  Eigen::MatrixXd w = Eigen::MatrixXd::Zero(n, n), v = Eigen::MatrixXd::Zero(n, n);
  for (int i = 0; i < n; ++i) {
    q(i, i) = p.state_weight[static_cast<std::size_t>(i)];
    w(i, i) = p.process_noise_variance[static_cast<std::size_t>(i)];
    v(i, i) = p.measurement_noise_variance[static_cast<std::size_t>(i)];
  }
  for (int i = 0; i < m; ++i) {
    q(n + i, n + i) = p.integral_weight[static_cast<std::size_t>(i)];
    r(i, i) = p.input_weight[static_cast<std::size_t>(i)];
  }
  double worst_lqr = 0, worst_kf = 0, worst_cl = 0, worst_est = 0;
  for (int j = 0; j < lqg.bin_count(); ++j) {
    const LqgBin& bin = lqg.bin(j);
    Eigen::MatrixXd az = Eigen::MatrixXd::Zero(na, na), bz = Eigen::MatrixXd::Zero(na, m);
    az.topLeftCorner(n, n) = Eigen::MatrixXd(bin.a);
    bz.topRows(n) = Eigen::MatrixXd(bin.b);
    for (int i = 0; i < m; ++i) {
      az(n + i, 2 * i) = kCycle_s;
      az(n + i, n + i) = 1.0;
    }
    const double lqr_res = joseph_residual(az, bz, q, r, bin.lqr_x);
    const Eigen::MatrixXd at = Eigen::MatrixXd(bin.a).transpose();
    const double kf_res =
        joseph_residual(at, Eigen::MatrixXd::Identity(n, n), w, v, bin.kalman_p);
    const Eigen::MatrixXd k = bin.k;
    const double cl = (az - bz * k).eigenvalues().cwiseAbs().maxCoeff();
    const Eigen::MatrixXd l = bin.l;
    const double est =
        ((Eigen::MatrixXd::Identity(n, n) - l) * Eigen::MatrixXd(bin.a)).eigenvalues().cwiseAbs().maxCoeff();
    EXPECT_LT(lqr_res, 1e-9) << c.name << " bin " << j;
    EXPECT_LT(kf_res, 1e-9) << c.name << " bin " << j;
    EXPECT_LT(cl, 1.0) << c.name << " bin " << j;
    EXPECT_LT(est, 1.0) << c.name << " bin " << j;
    EXPECT_NEAR(cl, bin.closed_loop_radius, 1e-9);
    // The posterior Kalman gain: L = P (P + V)^{-1}.
    EXPECT_LT((l - bin.kalman_p * (bin.kalman_p + v).inverse()).norm(), 1e-12);
    worst_lqr = std::max(worst_lqr, lqr_res);
    worst_kf = std::max(worst_kf, kf_res);
    worst_cl = std::max(worst_cl, cl);
    worst_est = std::max(worst_est, est);
  }
  std::printf("[ figures  ] %s: %d bins, LQR residual %.2e, Kalman residual %.2e, "
              "closed-loop radius %.6f, estimator radius %.6f\n",
              c.name, lqg.bin_count(), worst_lqr, worst_kf, worst_cl, worst_est);
}

INSTANTIATE_TEST_SUITE_P(
    AllModels, LqgDesign,
    ::testing::Values(
        ModelCase{DynamicsModelKind::Lipm, testing::walk_com_motion(), "Lipm"},
        ModelCase{DynamicsModelKind::LipmVerticalCom, testing::walk_com_motion(), "LipmVerticalCom"},
        ModelCase{DynamicsModelKind::TwoMass, testing::walk_com_motion(), "TwoMass"},
        ModelCase{DynamicsModelKind::LipmVerticalCom, testing::paper_best_com_motion(),
                  "LipmVerticalComPaperBest"},
        ModelCase{DynamicsModelKind::TwoMass, testing::paper_best_com_motion(), "TwoMassPaperBest"}),
    [](const auto& param_info) { return std::string(param_info.param.name); });

TEST(LqgDesign, RejectsNonPositiveWeights) {
  const DynamicsModel model(DynamicsModelKind::Lipm, testing::nao_like_split(),
                            testing::walk_com_motion());
  LqgParams p;
  p.input_weight[0] = 0.0;
  try {
    const LqgController lqg(model, p);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("input_weight[0]"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace strider::control
