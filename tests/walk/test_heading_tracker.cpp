// The heading tracker against closed forms: the averaged error over one pair of steps, the
// integral's growth, the bounds, and on a plant that realises a fixed fraction of every step
// angle, the steady turn rate equal to the commanded one (the integral takes up the loss).
#include <gtest/gtest.h>

#include <cmath>

#include "strider/common/units.hpp"
#include "strider/walk/heading_tracker.hpp"

namespace strider::walk {
namespace {

constexpr double kDt = 0.02;
constexpr double kStep = 0.1;  // 5 cycles a step, 10 a pair

HeadingTrackerParams gains(double kp, double ki, double max_i = 1.0, double max_c = 1.0) {
  HeadingTrackerParams p;
  p.heading_gain = kp;
  p.integral_gain_per_s = ki;
  p.max_error_rad = 1.0;
  p.max_integral_rad = max_i;
  p.max_correction_rad = max_c;
  return p;
}

TEST(HeadingTracker, DisabledPassesTheCommandThrough) {
  HeadingTrackerParams p = gains(1.0, 1.0);
  p.enabled = false;
  HeadingTracker t(p);
  t.hold(0.0);
  for (int k = 0; k < 10; ++k) t.advance(1.0, 0.0, kDt);
  EXPECT_EQ(t.step_angle(0.123, kStep, kDt), 0.123);
}

TEST(HeadingTracker, ErrorIsTheMeanOverOnePairOfSteps) {
  HeadingTracker t(gains(0.5, 0.0));
  t.hold(0.0);
  // The reference turns at 1 rad/s; the robot stands still. e_k = 0.02 k for k = 1..15: the
  // last 10 (k = 6..15) average 0.02 * 10.5 = 0.21.
  for (int k = 0; k < 15; ++k) t.advance(1.0, 0.0, kDt);
  EXPECT_NEAR(t.reference_rad(), 0.30, 1e-12);
  const double alpha = t.step_angle(0.05, kStep, kDt);
  EXPECT_NEAR(t.error_rad(), 0.21, 1e-12);
  EXPECT_NEAR(alpha, 0.05 + 0.5 * 0.21, 1e-12);
}

TEST(HeadingTracker, IntegralGrowsByGainTimesErrorTimesStepAndIsBounded) {
  HeadingTracker t(gains(0.0, 2.0, 0.05, 1.0));
  t.hold(0.0);
  for (int k = 0; k < 10; ++k) t.advance(0.0, -0.1, kDt);  // constant error 0.1
  EXPECT_NEAR(t.step_angle(0.0, kStep, kDt), 2.0 * 0.1 * kStep, 1e-12);
  EXPECT_NEAR(t.step_angle(0.0, kStep, kDt), 0.04, 1e-12);
  EXPECT_NEAR(t.step_angle(0.0, kStep, kDt), 0.05, 1e-12);  // max_integral
  EXPECT_NEAR(t.integral_rad(), 0.05, 1e-12);
}

TEST(HeadingTracker, CorrectionAndReferenceAreBounded) {
  HeadingTrackerParams p = gains(1.0, 0.0, 1.0, 0.1);
  p.max_error_rad = 0.3;
  HeadingTracker t(p);
  t.hold(0.0);
  for (int k = 0; k < 100; ++k) t.advance(1.0, 0.0, kDt);  // 2 rad asked, robot still
  EXPECT_NEAR(t.reference_rad(), 0.3, 1e-12);               // pulled back to max_error
  EXPECT_NEAR(t.step_angle(0.0, kStep, kDt), 0.1, 1e-12);    // max_correction
}

TEST(HeadingTracker, WrapsAroundPlusMinusPi) {
  HeadingTracker t(gains(1.0, 0.0));
  t.hold(kPi - 0.01);
  for (int k = 0; k < 10; ++k) t.advance(1.0, kPi - 0.01, kDt);  // reference crosses +pi
  EXPECT_GT(t.step_angle(0.0, kStep, kDt), 0.0);
  EXPECT_LT(std::abs(t.reference_rad()), kPi + 1e-12);
}

// A plant that turns by `realised` of each step angle, every step (a pair is two steps, so the
// commanded rate omega asks alpha = omega * 2 T of each pair, omega T of each step).
double steady_rate(double realised, double omega, const HeadingTrackerParams& p) {
  HeadingTracker t(p);
  double heading = 0.0, turned = 0.0;
  t.hold(heading);
  const int per_step = static_cast<int>(std::lround(kStep / kDt));
  const int steps = 400;
  for (int s = 0; s < steps; ++s) {
    const double alpha = t.step_angle(omega * 2.0 * kStep, kStep, kDt);
    const double per_cycle = 0.5 * realised * alpha / per_step;
    for (int k = 0; k < per_step; ++k) {
      heading += per_cycle;
      if (s >= steps / 2) turned += per_cycle;
      t.advance(omega, heading, kDt);
    }
  }
  return turned / (0.5 * steps * kStep);
}

TEST(HeadingTracker, ClosedLoopTurnsAtTheCommandedRateWhatEverTheLoss) {
  const HeadingTrackerParams p = gains(0.5, 1.0, 1.0, 1.0);
  for (const double realised : {1.0, 0.7, 0.4})
    for (const double omega : {-1.0, 0.5, 1.0}) {
      const double rate = steady_rate(realised, omega, p);
      EXPECT_NEAR(rate / omega, 1.0, 0.01) << "realised " << realised << " omega " << omega;
    }
  // Open loop it turns at the realised fraction.
  HeadingTrackerParams off = p;
  off.enabled = false;
  EXPECT_NEAR(steady_rate(0.4, 1.0, off), 0.4, 1e-9);
}

}  // namespace
}  // namespace strider::walk
