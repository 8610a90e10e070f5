// The first-order lag against its closed forms.
#include <gtest/gtest.h>

#include "strider/common/units.hpp"
#include "strider/estimation/lag_filter.hpp"

#include <cmath>

namespace strider::estimation {
namespace {

TEST(LagFilter, StepResponseIsTheDiscreteClosedForm) {
  const double tau = 0.05;
  const double alpha = lag_alpha(tau, kCycle_s);
  LagFilter<1> f;
  f.step(Eigen::Matrix<double, 1, 1>(0.0), alpha);
  for (int k = 1; k <= 50; ++k) {
    const double y = f.step(Eigen::Matrix<double, 1, 1>(1.0), alpha)(0);
    EXPECT_NEAR(y, 1.0 - std::pow(1.0 - alpha, k), 1e-14);
  }
}

TEST(LagFilter, ApproachesTheContinuousStepResponseForSmallSteps) {
  const double tau = 0.5, dt = 1e-4;
  LagFilter<1> f;
  f.step(Eigen::Matrix<double, 1, 1>(0.0), lag_alpha(tau, dt));
  double y = 0.0;
  for (int k = 1; k <= 5000; ++k) y = f.step(Eigen::Matrix<double, 1, 1>(1.0), lag_alpha(tau, dt))(0);
  EXPECT_NEAR(y, 1.0 - std::exp(-0.5 / tau), 1e-4);
}

// Ramp input: the backward-Euler lag follows it exactly tau seconds late.
TEST(LagFilter, RampLagsByTheTimeConstant) {
  const double tau = 0.03;
  LagFilter<3> f;
  const Eigen::Vector3d slope(1.0, -2.0, 0.5);
  Eigen::Vector3d y = Eigen::Vector3d::Zero();
  for (int k = 0; k < 400; ++k) y = f.step(slope * (k * kCycle_s), lag_alpha(tau, kCycle_s));
  EXPECT_TRUE(y.isApprox(slope * (399 * kCycle_s - tau), 1e-12));
}

TEST(LagFilter, ZeroTimeConstantPassesThrough) {
  LagFilter<1> f;
  f.step(Eigen::Matrix<double, 1, 1>(3.0), lag_alpha(0.0, kCycle_s));
  EXPECT_DOUBLE_EQ(f.step(Eigen::Matrix<double, 1, 1>(-7.0), lag_alpha(0.0, kCycle_s))(0), -7.0);
}

}  // namespace
}  // namespace strider::estimation
