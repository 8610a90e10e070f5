// The command filter against the closed-form step response of a first-order lag, and the
// steering-to-command conversion.
#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include "strider/common/units.hpp"
#include "strider/walk/command.hpp"

namespace strider::walk {
namespace {

TEST(CommandFilter, StepResponseIsTheClosedForm) {
  const double tau = 0.3, dt = 0.02;
  CommandFilter f(tau);
  f.reset({0.01, -0.02, 0.1});
  const WalkCommand u{0.05, 0.04, -0.2};
  for (int k = 1; k <= 200; ++k) {
    const WalkCommand& y = f.step(u, dt);
    const double t = k * dt;
    const double e = std::exp(-t / tau);  // y(t) = u + (y0 - u) e^{-t/tau}
    ASSERT_NEAR(y.step_length_m, 0.05 + (0.01 - 0.05) * e, 1e-14) << "t=" << t;
    ASSERT_NEAR(y.step_width_m, 0.04 + (-0.02 - 0.04) * e, 1e-14) << "t=" << t;
    ASSERT_NEAR(y.step_angle_rad, -0.2 + (0.1 + 0.2) * e, 1e-14) << "t=" << t;
  }
  // One time constant reaches 1 - 1/e of the way (sample at t = 15 * 0.02 = 0.3 s).
  CommandFilter g(tau);
  WalkCommand y{};
  for (int k = 0; k < 15; ++k) y = g.step({1.0, 0.0, 0.0}, dt);
  EXPECT_NEAR(y.step_length_m, 1.0 - std::exp(-1.0), 1e-12);
}

TEST(CommandFilter, ZeroTimeConstantPassesThrough) {
  CommandFilter f(0.0);
  const WalkCommand u{0.05, -0.04, 0.17};
  const WalkCommand y = f.step(u, 0.02);
  EXPECT_EQ(y.step_length_m, u.step_length_m);
  EXPECT_EQ(y.step_width_m, u.step_width_m);
  EXPECT_EQ(y.step_angle_rad, u.step_angle_rad);
  EXPECT_THROW(CommandFilter(-0.1), std::invalid_argument);
}

TEST(CommandFilter, AReversalLagsByItsOwnTimeConstantUntilItCrossesZero) {
  const double tau = 0.3, tau_reverse = 0.8, dt = 0.02;
  CommandFilter f(tau, tau_reverse);
  const double y0 = 0.1, u = -0.05;
  f.reset({y0, 0.0, 0.0});
  const double crossing_s = tau_reverse * std::log((y0 - u) / -u);  // y(t) = u + (y0 - u) e^{-t/tau_r} = 0
  int k = 1;
  for (; k * dt < crossing_s; ++k) {
    const double y = f.step({u, 0.0, 0.0}, dt).step_length_m;
    ASSERT_NEAR(y, u + (y0 - u) * std::exp(-k * dt / tau_reverse), 1e-14) << "k=" << k;
  }
  // The cycle that crosses zero ends on the reversal's curve too; from there on the lag is tau.
  double y = f.step({u, 0.0, 0.0}, dt).step_length_m;
  ASSERT_NEAR(y, u + (y0 - u) * std::exp(-k * dt / tau_reverse), 1e-14);
  ASSERT_LT(y, 0.0);
  for (int j = 1; j <= 50; ++j) {
    const double next = f.step({u, 0.0, 0.0}, dt).step_length_m;
    ASSERT_NEAR(next, u + (y - u) * std::exp(-dt / tau), 1e-14) << "j=" << j;
    y = next;
  }
  // Speeding up and slowing down on one side of zero (a stop included) take tau.
  CommandFilter g(tau, tau_reverse);
  g.reset({0.0, 0.04, -0.2});
  const WalkCommand& z = g.step({0.0, 0.0, -0.3}, dt);
  EXPECT_NEAR(z.step_width_m, 0.04 * std::exp(-dt / tau), 1e-15);
  EXPECT_NEAR(z.step_angle_rad, -0.3 + 0.1 * std::exp(-dt / tau), 1e-15);
  EXPECT_THROW(CommandFilter(0.3, -0.1), std::invalid_argument);
  EXPECT_THROW(CommandFilter(0.3, std::nan("")), std::invalid_argument);
}

TEST(CommandFilter, IsIndependentOfTheCycleSplit) {
  // Exact discretisation: two cycles of 0.01 s equal one of 0.02 s.
  CommandFilter a(0.2), b(0.2);
  const WalkCommand u{1.0, 2.0, 3.0};
  a.step(u, 0.02);
  b.step(u, 0.01);
  b.step(u, 0.01);
  EXPECT_NEAR(a.value().step_length_m, b.value().step_length_m, 1e-15);
  EXPECT_NEAR(a.value().step_angle_rad, b.value().step_angle_rad, 1e-15);
}

// The default walk's measured curve: the speed at the step fractions -1, -3/4, ..., 1 (m/s).
constexpr std::array<double, 9> kCurve{-0.372, -0.286, -0.207, -0.117, -0.027, 0.209, 0.437, 0.696, 0.809};
constexpr std::array<double, 9> kLinear{-1.0, -0.75, -0.5, -0.25, 0.0, 0.25, 0.5, 0.75, 1.0};

TEST(SteeringToCommand, TheSpeedCurveInvertsToTheStepThatWalksTheSpeed) {
  // Each measured point comes back as its step (VX: its speed over the fastest that way); between
  // them the inverse is linear; beyond [-1, 1] the ends.
  for (std::size_t k = 0; k < kCurve.size(); ++k) {
    const double vx = kCurve[k] < 0.0 ? -kCurve[k] / kCurve.front() : kCurve[k] / kCurve.back();
    EXPECT_NEAR(step_fraction_for_vx(vx, kCurve), -1.0 + 0.25 * static_cast<double>(k), 1e-12) << k;
  }
  const double mid = 0.5 * (kCurve[6] + kCurve[7]) / kCurve.back();
  EXPECT_NEAR(step_fraction_for_vx(mid, kCurve), 0.625, 1e-12);
  const double back_mid = -0.5 * (kCurve[1] + kCurve[2]) / kCurve.front();
  EXPECT_NEAR(step_fraction_for_vx(back_mid, kCurve), -0.625, 1e-12);
  EXPECT_EQ(step_fraction_for_vx(1.5, kCurve), 1.0);
  EXPECT_EQ(step_fraction_for_vx(-1.5, kCurve), -1.0);
  double last = -2.0;
  for (double v = -1.0; v <= 1.0; v += 0.01) {
    const double s = step_fraction_for_vx(v, kCurve);
    EXPECT_GT(s, last);
    last = s;
  }
}

TEST(SteeringToCommand, VxZeroStepsWhereTheCurveWalksNoSpeed) {
  // A walk whose step in place drifts back 0.027 m/s steps forward a little at VX 0: where the
  // line between the points at 0 and 1/4 of the step crosses zero speed.
  EXPECT_NEAR(step_fraction_for_vx(0.0, kCurve), 0.25 * 0.027 / (0.209 + 0.027), 1e-12);
  std::array<double, 9> ahead = kCurve;  // one drifting forward steps back a little
  ahead[4] = 0.03;
  EXPECT_NEAR(step_fraction_for_vx(0.0, ahead), -0.25 * 0.03 / (0.03 + 0.117), 1e-12);
  // The curve in proportion to the step is the identity.
  for (double v = -1.0; v <= 1.0; v += 0.05) EXPECT_NEAR(step_fraction_for_vx(v, kLinear), v, 1e-12);
}

TEST(SteeringToCommand, ASpeedCurveMustRiseThroughZero) {
  EXPECT_TRUE(speed_curve_rises(kCurve));
  EXPECT_TRUE(speed_curve_rises(kLinear));
  std::array<double, 9> c = kCurve;
  c[6] = c[5];
  EXPECT_FALSE(speed_curve_rises(c));
  c = kCurve;
  c[8] = 0.6;  // the largest step slower than 3/4 of it
  EXPECT_FALSE(speed_curve_rises(c));
  c = kLinear;
  for (double& v : c) v += 1.5;  // never backward
  EXPECT_FALSE(speed_curve_rises(c));
  c = kLinear;
  for (double& v : c) v -= 1.5;  // never forward
  EXPECT_FALSE(speed_curve_rises(c));
}

TEST(SteeringToCommand, VyWalksTheSidewaysCurvesStepEitherWayAlike) {
  // A walk that loses small sideways steps (type 2's curve): its points come back as their steps,
  // each way; VY 0 is the zero step; the proportional curve is the identity.
  const std::array<double, 4> side{0.022, 0.071, 0.120, 0.170};
  for (std::size_t k = 0; k < side.size(); ++k) {
    const double step = 0.25 * static_cast<double>(k + 1);
    EXPECT_NEAR(step_fraction_for_vy(side[k] / side[3], side), step, 1e-12) << k;
    EXPECT_NEAR(step_fraction_for_vy(-side[k] / side[3], side), -step, 1e-12) << k;
  }
  EXPECT_NEAR(step_fraction_for_vy(0.5 * 0.022 / 0.170, side), 0.125, 1e-12);
  EXPECT_EQ(step_fraction_for_vy(0.0, side), 0.0);
  EXPECT_EQ(step_fraction_for_vy(2.0, side), 1.0);
  EXPECT_EQ(step_fraction_for_vy(-2.0, side), -1.0);
  for (double v = -1.0; v <= 1.0; v += 0.05) EXPECT_NEAR(step_fraction_for_vy(v, {0.25, 0.5, 0.75, 1.0}), v, 1e-12);
  EXPECT_TRUE(speed_curve_rises(side));
  EXPECT_FALSE(speed_curve_rises(std::array<double, 4>{0.0, 0.071, 0.120, 0.170}));
  EXPECT_FALSE(speed_curve_rises(std::array<double, 4>{0.022, 0.071, 0.071, 0.170}));
  planning::FootstepParams limits;
  limits.max_step_width_m = 0.05;
  limits.sideways_speed_curve_m_s = side;
  const SteeringMessage m{SteeringVerb::Walk, 0.0, -0.071 / 0.170, 0.0, std::nullopt};
  EXPECT_NEAR(command_from_steering(m, limits, 0.12).step_width_m, -0.025, 1e-12);
}

TEST(SteeringToCommand, TheAskedVelocityIsTheCurvesSpeedOnTheEnvelope) {
  planning::FootstepParams limits;
  limits.forward_speed_curve_m_s = kCurve;
  limits.sideways_speed_curve_m_s = {0.040, 0.091, 0.139, 0.183};
  SteeringMessage m{SteeringVerb::Walk, 0.5, 0.0, 0.3, std::nullopt};
  AskedVelocity a = asked_velocity(m, limits);
  EXPECT_NEAR(a.forward_m_s, 0.5 * 0.809, 1e-12);
  EXPECT_EQ(a.lateral_m_s, 0.0);
  EXPECT_EQ(a.yaw_rate_rad_s, 0.3);
  m.vx_fraction = -0.5;
  m.vy_fraction = -0.5;
  a = asked_velocity(m, limits);
  EXPECT_NEAR(a.forward_m_s, -0.5 * 0.372, 1e-12);
  EXPECT_NEAR(a.lateral_m_s, -0.5 * 0.183, 1e-12);
  // Beyond the unit circle, and halved at 90 deg/s of turn, as the command is.
  m = {SteeringVerb::Walk, 1.0, 1.0, 0.0, std::nullopt};
  EXPECT_NEAR(asked_velocity(m, limits).forward_m_s, 0.809 / std::sqrt(2.0), 1e-12);
  m = {SteeringVerb::Walk, 1.0, 0.0, deg_to_rad(90.0), std::nullopt};
  EXPECT_NEAR(asked_velocity(m, limits).forward_m_s, 0.5 * 0.809, 1e-12);
  m.verb = SteeringVerb::Stop;
  a = asked_velocity(m, limits);
  EXPECT_EQ(a.forward_m_s, 0.0);
  EXPECT_EQ(a.yaw_rate_rad_s, 0.0);
}

TEST(SteeringToCommand, VxWalksTheSpeedCurvesStepEitherWay) {
  planning::FootstepParams limits;
  limits.max_step_length_m = 0.12;
  limits.max_backward_step_length_m = 0.05;
  limits.forward_speed_curve_m_s = kCurve;
  SteeringMessage m{SteeringVerb::Walk, 0.437 / 0.809, 0.0, 0.0, std::nullopt};
  EXPECT_NEAR(command_from_steering(m, limits, 0.12).step_length_m, 0.06, 1e-12);
  m.vx_fraction = 1.0;
  EXPECT_NEAR(command_from_steering(m, limits, 0.12).step_length_m, 0.12, 1e-12);
  m.vx_fraction = -0.207 / 0.372;
  EXPECT_NEAR(command_from_steering(m, limits, 0.12).step_length_m, -0.025, 1e-12);
  m.vx_fraction = -1.0;
  EXPECT_NEAR(command_from_steering(m, limits, 0.12).step_length_m, -0.05, 1e-12);
  m.vx_fraction = 0.0;
  EXPECT_NEAR(command_from_steering(m, limits, 0.12).step_length_m, 0.12 * step_fraction_for_vx(0.0, kCurve), 1e-12);
  EXPECT_GT(command_from_steering(m, limits, 0.12).step_length_m, 0.0);
  // On the unit circle's scale first: (1, 1) asks 1/sqrt(2) of the speed forward.
  m.vx_fraction = 1.0;
  m.vy_fraction = 1.0;
  EXPECT_NEAR(command_from_steering(m, limits, 0.12).step_length_m,
              0.12 * step_fraction_for_vx(1.0 / std::sqrt(2.0), kCurve), 1e-12);
}

TEST(SteeringToCommand, FastTurnsWalkWithinTheSpeedEnvelope) {
  // |(VX, VY)| up to 1 turning up to 60 deg/s, 1/2 from 90 deg/s on, linearly between: at 75
  // deg/s 3/4; either way of turning; inside the envelope a command is as it is.
  const std::array<double, 2> envelope{deg_to_rad(60.0), deg_to_rad(90.0)};
  EXPECT_EQ(speed_reach(0.0, envelope), 1.0);
  EXPECT_EQ(speed_reach(deg_to_rad(60.0), envelope), 1.0);
  EXPECT_NEAR(speed_reach(deg_to_rad(75.0), envelope), 0.75, 1e-12);
  EXPECT_NEAR(speed_reach(-deg_to_rad(75.0), envelope), 0.75, 1e-12);
  EXPECT_NEAR(speed_reach(deg_to_rad(90.0), envelope), 0.5, 1e-12);
  EXPECT_EQ(speed_reach(deg_to_rad(130.0), envelope), 0.5);
  planning::FootstepParams limits;
  limits.max_step_length_m = 0.12;
  limits.max_step_width_m = 0.05;
  limits.max_step_angle_rad = 0.5;
  limits.speed_envelope_turn_rad_s = envelope;
  SteeringMessage m{SteeringVerb::Walk, 1.0, 0.0, deg_to_rad(90.0), std::nullopt};
  EXPECT_NEAR(command_from_steering(m, limits, 0.12).step_length_m, 0.06, 1e-12);
  m.vx_fraction = 0.4;  // inside
  EXPECT_NEAR(command_from_steering(m, limits, 0.12).step_length_m, 0.048, 1e-12);
  m.vx_fraction = 0.6;  // (0.6, 0.8) at 75 deg/s: held to length 3/4
  m.vy_fraction = 0.8;
  m.turn_rate_rad_s = -deg_to_rad(75.0);
  const WalkCommand c = command_from_steering(m, limits, 0.12);
  EXPECT_NEAR(c.step_length_m, 0.45 * 0.12, 1e-12);
  EXPECT_NEAR(c.step_width_m, 0.6 * 0.05, 1e-12);
  EXPECT_NEAR(c.step_angle_rad, -deg_to_rad(75.0) * 0.24, 1e-12);  // the turn is kept
}

TEST(SteeringToCommand, ScalesByTheLargestStepAndClampsTheTurn) {
  planning::FootstepParams limits;
  limits.max_step_length_m = 0.08;
  limits.max_backward_step_length_m = 0.03;
  limits.max_step_width_m = 0.05;
  limits.max_step_angle_rad = 0.35;
  SteeringMessage m{SteeringVerb::Walk, 0.5, -0.8, 0.5, std::nullopt};
  WalkCommand c = command_from_steering(m, limits, 0.2);
  EXPECT_DOUBLE_EQ(c.step_length_m, 0.04);
  EXPECT_DOUBLE_EQ(c.step_width_m, -0.04);
  EXPECT_DOUBLE_EQ(c.step_angle_rad, 0.2);  // 0.5 rad/s: alpha every two 0.2 s steps = 0.2 rad
  m.turn_rate_rad_s = -5.0;                 // -2 rad per two steps: clamped
  c = command_from_steering(m, limits, 0.2);
  EXPECT_DOUBLE_EQ(c.step_angle_rad, -0.35);
  // Beyond the unit circle (VX, VY) keeps its direction at length 1; on it or inside, as it is.
  m.turn_rate_rad_s = 0.5;
  m.vx_fraction = 1.0;
  m.vy_fraction = 1.0;
  c = command_from_steering(m, limits, 0.2);
  EXPECT_DOUBLE_EQ(c.step_length_m, 0.08 / std::sqrt(2.0));
  EXPECT_DOUBLE_EQ(c.step_width_m, 0.05 / std::sqrt(2.0));
  // Backwards VX is a fraction of the largest backward step: -1 the largest, -0.5 half of it.
  m.vx_fraction = -0.6;
  m.vy_fraction = 0.8;
  c = command_from_steering(m, limits, 0.2);
  EXPECT_NEAR(c.step_length_m, -0.018, 1e-15);
  EXPECT_NEAR(c.step_width_m, 0.04, 1e-15);
  m.vy_fraction = 0.0;
  m.vx_fraction = -1.0;
  EXPECT_DOUBLE_EQ(command_from_steering(m, limits, 0.2).step_length_m, -0.03);
  m.vx_fraction = -0.5;
  EXPECT_DOUBLE_EQ(command_from_steering(m, limits, 0.2).step_length_m, -0.015);
  m.verb = SteeringVerb::Stop;
  c = command_from_steering(m, limits, 0.2);
  EXPECT_EQ(c.step_length_m, 0.0);
  EXPECT_EQ(c.step_width_m, 0.0);
  EXPECT_EQ(c.step_angle_rad, 0.0);
}

}  // namespace
}  // namespace strider::walk
