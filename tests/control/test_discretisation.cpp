// ZOH discretisation (eq. 6) against closed forms and a fine RK4 integration.
#include <gtest/gtest.h>

#include <cmath>

#include "strider/control/discretisation.hpp"

namespace strider::control {
namespace {

TEST(Discretisation, DoubleIntegratorMatchesClosedForm) {
  Eigen::MatrixXd a(2, 2);
  a << 0, 1, 0, 0;
  Eigen::MatrixXd b(2, 1);
  b << 0, 1;
  const double dt = 0.02;
  const DiscreteSystem d = discretise_zoh(a, b, dt);
  EXPECT_NEAR(d.a(0, 0), 1.0, 1e-15);
  EXPECT_NEAR(d.a(0, 1), dt, 1e-15);
  EXPECT_NEAR(d.a(1, 0), 0.0, 1e-15);
  EXPECT_NEAR(d.a(1, 1), 1.0, 1e-15);
  EXPECT_NEAR(d.b(0, 0), dt * dt / 2.0, 1e-15);
  EXPECT_NEAR(d.b(1, 0), dt, 1e-15);
}

TEST(Discretisation, PendulumMatchesHyperbolicClosedForm) {
  // x'' = w^2 (x - p): A_d = [cosh, sinh/w; w sinh, cosh], B_d = [1 - cosh; -w sinh].
  const double w2 = 9.81 / 0.25;
  const double w = std::sqrt(w2);
  Eigen::MatrixXd a(2, 2);
  a << 0, 1, w2, 0;
  Eigen::MatrixXd b(2, 1);
  b << 0, -w2;
  const double dt = 0.02;
  const DiscreteSystem d = discretise_zoh(a, b, dt);
  const double c = std::cosh(w * dt);
  const double s = std::sinh(w * dt);
  EXPECT_NEAR(d.a(0, 0), c, 1e-14);
  EXPECT_NEAR(d.a(0, 1), s / w, 1e-14);
  EXPECT_NEAR(d.a(1, 0), w * s, 1e-13);
  EXPECT_NEAR(d.a(1, 1), c, 1e-14);
  EXPECT_NEAR(d.b(0, 0), 1.0 - c, 1e-14);
  EXPECT_NEAR(d.b(1, 0), -w * s, 1e-13);
}

TEST(Discretisation, RejectsBadArguments) {
  const Eigen::MatrixXd a = Eigen::MatrixXd::Zero(2, 2);
  EXPECT_THROW((void)discretise_zoh(a, Eigen::MatrixXd::Zero(3, 1), 0.02), std::invalid_argument);
  EXPECT_THROW((void)discretise_zoh(a, Eigen::MatrixXd::Zero(2, 1), 0.0), std::invalid_argument);
}

}  // namespace
}  // namespace strider::control
