// Each dynamics model's discretisation (eq. 6 on eq. 5) against its continuous dynamics
// integrated by a fine RK4.
#include <gtest/gtest.h>

#include <cmath>

#include "../planning/model_fixtures.hpp"
#include "strider/control/discretisation.hpp"
#include "strider/control/lqg.hpp"

namespace strider::control {
namespace {

using planning::DynamicsModel;
using planning::DynamicsModelKind;
using testing::kind_name;

class ModelDiscretisation : public ::testing::TestWithParam<DynamicsModelKind> {};

// ZOH of the model at the cycle-averaged mu of every phase bin equals the RK4 flow of the same
// continuous system (u held over the cycle): exact up to RK4's O(h^4) error.
TEST_P(ModelDiscretisation, ZohMatchesRk4OfTheContinuousModel) {
  const DynamicsModel model(GetParam(), testing::nao_like_split(), testing::walk_com_motion());
  const LqgController lqg(model, LqgParams{});
  const int n = model.state_dim();
  const int m = model.input_dim();
  for (int j = 0; j < lqg.bin_count(); ++j) {
    const LqgBin& bin = lqg.bin(j);
    for (int trial = 0; trial < 3; ++trial) {
      planning::StateVector x = planning::StateVector::Zero(n);
      planning::InputVector u = planning::InputVector::Zero(m);
      for (int i = 0; i < n; ++i) x(i) = 0.01 * (i + 1) * (trial + 1) * (i % 2 ? -1.0 : 1.0);
      for (int i = 0; i < m; ++i) u(i) = 0.02 * (trial - 1) + 0.5 * i;
      const planning::StateVector zoh = bin.a * x + bin.b * u;
      const planning::StateVector ref =
          testing::rk4(model, j * kCycle_s, kCycle_s, x, u, 2000, bin.mu_1_s2);
      EXPECT_LT((zoh - ref).cwiseAbs().maxCoeff(), 1e-12)
          << kind_name(GetParam()) << " bin " << j << " trial " << trial;
    }
  }
}

// Against the exact time-varying dynamics (mu(t) of eq. 3 inside the cycle) the cycle-averaged
// discretisation differs by the second Magnus term, |Omega_2| <= max|dmu/dt| dt^3 / 12 for a
// unit state; we allow twice that (higher Magnus terms are O(dt^4)). For the time-invariant
// models the two agree to RK4 accuracy.
TEST_P(ModelDiscretisation, CycleAveragedMuIsSecondOrderCloseToTheTimeVaryingFlow) {
  const DynamicsModel model(GetParam(), testing::nao_like_split(), testing::walk_com_motion());
  const LqgController lqg(model, LqgParams{});
  const int n = model.state_dim();
  const int m = model.input_dim();
  const double period = model.com_motion().step_period_s;
  double max_mu_rate = 0.0;
  for (int i = 0; i < 4000; ++i) {
    const double t = period * i / 4000.0;
    max_mu_rate = std::max(max_mu_rate, std::abs(model.mu(t + 1e-6) - model.mu(t - 1e-6)) / 2e-6);
  }
  const double dt = kCycle_s;
  const double bound = model.time_varying() ? 2.0 * max_mu_rate * dt * dt * dt / 12.0 : 1e-12;
  if (model.time_varying()) {
    EXPECT_GT(max_mu_rate, 10.0);  // the vertical motion really changes mu within a step
  }
  const int steps = static_cast<int>(std::lround(period / dt));
  for (int j = 0; j < steps; ++j) {
    const LqgBin& bin = lqg.bin(lqg.bin_index(j * dt));
    for (int col = 0; col < n + m; ++col) {
      planning::StateVector x = planning::StateVector::Zero(n);
      planning::InputVector u = planning::InputVector::Zero(m);
      if (col < n) x(col) = 1.0; else u(col - n) = 1.0;
      const planning::StateVector zoh = bin.a * x + bin.b * u;
      const planning::StateVector exact = testing::rk4(model, j * dt, dt, x, u, 4000);
      EXPECT_LT((zoh - exact).cwiseAbs().maxCoeff(), bound)
          << kind_name(GetParam()) << " cycle " << j << " column " << col;
    }
  }
}

TEST_P(ModelDiscretisation, ContinuousStateSpaceIsEq5) {
  const DynamicsModel model(GetParam(), testing::nao_like_split(), testing::walk_com_motion());
  const double mu = model.step_mean_mu();
  const planning::ContinuousStateSpace ss = model.continuous(mu);
  if (GetParam() == DynamicsModelKind::TwoMass) {
    const double alpha = 2.0 / 2.9;
    const double beta = 0.36 / 0.26;
    const double l = 0.10;
    ASSERT_EQ(ss.a.rows(), 4);
    EXPECT_NEAR(ss.a(1, 0), mu, 1e-12);
    EXPECT_NEAR(ss.a(1, 2), mu * alpha * l / (1 + alpha), 1e-12);
    EXPECT_NEAR(ss.b(1, 0), -mu, 1e-12);
    EXPECT_NEAR(ss.b(1, 1), -alpha * beta * l / (1 + alpha * beta), 1e-12);
    EXPECT_EQ(ss.a(0, 1), 1.0);
    EXPECT_EQ(ss.a(2, 3), 1.0);
    EXPECT_EQ(ss.b(3, 1), 1.0);
    // mu = (1 + alpha)/(1 + alpha beta) omega^2 with the constant-height omega^2 = g / z_0 when
    // the vertical motion is switched off.
    const DynamicsModel flat(GetParam(), testing::nao_like_split(),
                             planning::VerticalComMotion{0.24, 0.0, 0.0, 0.2});
    EXPECT_NEAR(flat.mu(0.1), (1 + alpha) / (1 + alpha * beta) * kGravity_m_s2 / 0.24, 1e-12);
  } else {
    ASSERT_EQ(ss.a.rows(), 2);
    EXPECT_EQ(ss.b.cols(), 1);
    EXPECT_NEAR(ss.a(1, 0), mu, 1e-12);
    EXPECT_NEAR(ss.b(1, 0), -mu, 1e-12);
  }
  EXPECT_TRUE(ss.c.isIdentity());
}

// omega^2(t) = (g + z'') / z from eq. (1) for the vertical motion of eq. (3).
TEST(VerticalCom, MuFollowsTheComAcceleration) {
  const planning::VerticalComMotion com = testing::walk_com_motion();
  const DynamicsModel model(DynamicsModelKind::LipmVerticalCom, testing::nao_like_split(), com);
  const double w = 2 * kPi / com.step_period_s;
  for (double t : {0.0, 0.03, 0.1, 0.17}) {
    const double z = com.height_m + com.amplitude_m * std::cos(w * t);
    const double zdd = -com.amplitude_m * w * w * std::cos(w * t);
    EXPECT_NEAR(model.mu(t), (kGravity_m_s2 + zdd) / z, 1e-12) << t;
  }
  const DynamicsModel lipm(DynamicsModelKind::Lipm, testing::nao_like_split(), com);
  EXPECT_FALSE(lipm.time_varying());
  EXPECT_NEAR(lipm.mu(0.05), kGravity_m_s2 / com.height_m, 1e-12);
}

TEST(VerticalCom, RejectsAComMotionThatCancelsGravity) {
  // |A_z| w^2 = 0.01 (2 pi / 0.1)^2 = 39.5 m/s^2 > g: mu(t) < 0 around the top of the motion.
  EXPECT_THROW(DynamicsModel(DynamicsModelKind::LipmVerticalCom, testing::nao_like_split(),
                             planning::VerticalComMotion{0.24, 0.01, 0.0, 0.1}),
               std::invalid_argument);
  // The paper's best set (9.73 m/s^2) is accepted.
  EXPECT_NO_THROW(DynamicsModel(DynamicsModelKind::TwoMass, testing::nao_like_split(),
                                testing::paper_best_com_motion()));
  EXPECT_THROW(DynamicsModel(DynamicsModelKind::TwoMass, planning::TwoMassSplit{},
                             testing::walk_com_motion()),
               std::invalid_argument);
}

INSTANTIATE_TEST_SUITE_P(AllModels, ModelDiscretisation,
                         ::testing::Values(DynamicsModelKind::Lipm,
                                           DynamicsModelKind::LipmVerticalCom,
                                           DynamicsModelKind::TwoMass),
                         [](const auto& param_info) { return testing::kind_name(param_info.param); });

}  // namespace
}  // namespace strider::control
