// The moving-point filter against closed forms: the prediction's decaying velocity, a point moving
// at constant velocity (its velocity is found), a still point's estimate (the mean of its
// sightings), and the restart of a track unseen for longer than forget_s or seen far from where it
// was expected.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "strider/world/moving_point.hpp"

namespace strider::world {
namespace {

TEST(MovingPoint, PredictionDecaysTheVelocityAsTheClosedForm) {
  MovingPoint m({.friction_per_s = 1.6, .accel_noise_m_s2 = 1.0, .initial_speed_sd_m_s = 1.0, .forget_s = 10.0});
  m.observe({0.0, 0.0}, Eigen::Matrix2d::Identity() * 1e-12);
  // A sighting of (v t) 0.02 s later with a tiny noise sets the velocity; then no more.
  m.predict(0.02);
  m.observe({0.02, -0.01}, Eigen::Matrix2d::Identity() * 1e-12);
  const Eigen::Vector2d v0 = m.velocity_m_s(), p0 = m.position_m();
  const double t = 1.0;
  for (int i = 0; i < 50; ++i) m.predict(0.02);
  // Discretised x' = v, v' = -k v with v decaying per step: x(t) = x0 + v0 sum_i dt e^{-k i dt}.
  double travel = 0.0;
  for (int i = 0; i < 50; ++i) travel += 0.02 * std::exp(-1.6 * 0.02 * i);
  EXPECT_NEAR((m.velocity_m_s() - v0 * std::exp(-1.6 * t)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((m.position_m() - (p0 + v0 * travel)).norm(), 0.0, 1e-12);
  EXPECT_NEAR(m.age_s(), 1.0, 1e-12);
}

TEST(MovingPoint, FindsTheVelocityOfAPointMovingSteadily) {
  MovingPoint m({.friction_per_s = 0.0, .accel_noise_m_s2 = 0.5, .initial_speed_sd_m_s = 1.0, .forget_s = 3.0});
  std::mt19937 rng(3);
  std::normal_distribution<double> noise(0.0, 0.05);
  const Eigen::Vector2d v(0.4, -0.25);
  for (int i = 0; i <= 300; ++i) {  // 6 s, a sighting every third cycle
    if (i > 0) m.predict(0.02);
    if (i % 3 == 0) {
      const Eigen::Vector2d truth = Eigen::Vector2d(1.0, 2.0) + v * (0.02 * i);
      m.observe(truth + Eigen::Vector2d(noise(rng), noise(rng)), Eigen::Matrix2d::Identity() * 0.0025);
    }
  }
  EXPECT_LT((m.velocity_m_s() - v).norm(), 0.08);
  EXPECT_LT((m.position_m() - (Eigen::Vector2d(1.0, 2.0) + v * 6.0)).norm(), 0.05);
}

TEST(MovingPoint, AStillPointIsTheMeanOfItsSightingsAndAnOldTrackRestarts) {
  MovingPoint m({.friction_per_s = 0.0, .accel_noise_m_s2 = 0.0, .initial_speed_sd_m_s = 0.0, .forget_s = 1.0});
  EXPECT_FALSE(m.known());
  // No process noise and no velocity uncertainty: the Kalman filter is a running mean.
  const double z[] = {1.0, 1.2, 0.8, 1.4};
  for (const double x : z) m.observe({x, -x}, Eigen::Matrix2d::Identity() * 0.01);
  EXPECT_NEAR(m.position_m().x(), 1.1, 1e-12);
  EXPECT_NEAR(m.position_m().y(), -1.1, 1e-12);
  EXPECT_TRUE(m.known());
  for (int i = 0; i < 60; ++i) m.predict(0.02);  // 1.2 s unseen
  EXPECT_FALSE(m.known());
  m.observe({5.0, 5.0}, Eigen::Matrix2d::Identity() * 0.01);  // a new track, not a blend
  EXPECT_NEAR((m.position_m() - Eigen::Vector2d(5.0, 5.0)).norm(), 0.0, 1e-12);
  EXPECT_TRUE(m.known());
}

TEST(MovingPoint, ASightingFarOutsideThePredictionRestartsTheTrackAtRest) {
  MovingPoint m({.friction_per_s = 1.6, .accel_noise_m_s2 = 6.0, .initial_speed_sd_m_s = 1.0, .forget_s = 3.0});
  for (int i = 0; i <= 30; ++i) {  // a still ball, seen every third cycle
    if (i > 0) m.predict(0.02);
    if (i % 3 == 0) m.observe({1.0, 1.0}, Eigen::Matrix2d::Identity() * 0.0025);
  }
  m.predict(0.02);
  m.observe({4.0, -1.0}, Eigen::Matrix2d::Identity() * 0.0025);  // the referee put it elsewhere
  EXPECT_NEAR((m.position_m() - Eigen::Vector2d(4.0, -1.0)).norm(), 0.0, 1e-12);
  EXPECT_NEAR(m.velocity_m_s().norm(), 0.0, 1e-12);
  // A sighting near the prediction is blended, not a restart.
  m.predict(0.02);
  m.observe({4.05, -1.0}, Eigen::Matrix2d::Identity() * 0.0025);
  EXPECT_GT(m.position_m().x(), 4.0);
  EXPECT_LT(m.position_m().x(), 4.05);
}

}  // namespace
}  // namespace strider::world
