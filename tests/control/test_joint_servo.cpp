// Joint servo: the proportional law and its clamps in closed form, the "never into a stop"
// invariant over random states, and a closed loop against a model of the server's hinge
// (latency of two cycles, commands dropped at a limit, the last accepted speed persisting).

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "allocation_counter.hpp"
#include "strider/common/units.hpp"
#include "strider/control/joint_servo.hpp"

namespace {

using strider::deg_to_rad;
using strider::JointArray;
using strider::JointId;
using strider::control::JointServoLimits;
using strider::control::JointServoParams;
using strider::control::JointServoInput;
using strider::control::servo_joint;
using strider::control::servo_step;

constexpr double kLo = deg_to_rad(-25.0);  // hip pitch limits
constexpr double kHi = deg_to_rad(100.0);
constexpr double kVmax = 6.1395;

JointServoParams params(double gain = 5.0) { return {.gain_per_s = gain, .limit_margin_rad = deg_to_rad(0.5)}; }

// One joint at rest (no command in flight) unless a previous speed is given.
strider::control::JointSpeed servo(double angle, double target, const JointServoParams& p, double previous = 0.0,
                                   double vmax = kVmax) {
  return servo_joint({angle, target, previous}, kLo, kHi, vmax, p);
}

TEST(JointServo, ProportionalInsideTheLimits) {
  const auto s = servo(0.2, 0.5, params(5.0));
  EXPECT_DOUBLE_EQ(s.speed_rad_s, 5.0 * 0.3);
  EXPECT_FALSE(s.capped);
  EXPECT_FALSE(s.at_limit);
  EXPECT_DOUBLE_EQ(servo(0.5, 0.2, params(5.0)).speed_rad_s, -1.5);
  EXPECT_EQ(servo(0.5, 0.5, params(5.0)).speed_rad_s, 0.0);
}

TEST(JointServo, ClampedToTheMaximumSpeed) {
  const auto s = servo(-0.3, 1.5, params(20.0));
  EXPECT_EQ(s.speed_rad_s, kVmax);
  EXPECT_TRUE(s.capped);
  EXPECT_EQ(servo(1.5, -0.3, params(20.0), 0.0, 2.0).speed_rad_s, -2.0);
}

TEST(JointServo, TargetBeyondALimitStopsAtTheMargin) {
  const double inner = kHi - deg_to_rad(0.5);
  EXPECT_EQ(servo(inner, deg_to_rad(150.0), params()).speed_rad_s, 0.0);
  // Approaching: speed = gain x distance to the margin, below the latency cap.
  const auto s = servo(inner - 0.1, deg_to_rad(150.0), params(5.0));
  EXPECT_NEAR(s.speed_rad_s, 0.5, 1e-12);
  EXPECT_TRUE(s.capped);
}

TEST(JointServo, TheCommandInFlightIsAccountedFor) {
  const double inner = kHi - deg_to_rad(0.5);
  // At rest 0.05 below the inner limit, gain 80 would ask 4 rad/s: one cycle of it would overshoot.
  auto s = servo(inner - 0.05, inner, params(80.0));
  EXPECT_NEAR(s.speed_rad_s, 0.05 / strider::kCycle_s, 1e-12);
  EXPECT_TRUE(s.capped);
  // With 1.5 rad/s still in flight the joint reaches inner - 0.02 first: only 0.02 is left.
  s = servo(inner - 0.05, inner, params(80.0), 1.5);
  EXPECT_NEAR(s.speed_rad_s, 0.02 / strider::kCycle_s, 1e-12);
  // With 3 rad/s in flight it will be 0.01 past the target when this command takes over: the
  // servo brakes, gain x (target - predicted).
  s = servo(inner - 0.05, inner, params(80.0), 3.0);
  EXPECT_NEAR(s.speed_rad_s, -80.0 * 0.01, 1e-9);
  // Far from the limits too, the error is the predicted one.
  EXPECT_NEAR(servo(0.2, 0.5, params(5.0), 2.0).speed_rad_s, 5.0 * (0.5 - 0.2 - strider::kCycle_s * 2.0), 1e-12);
}

TEST(JointServo, AtOrPastALimitPointsBackInside) {
  auto s = servo(kHi + deg_to_rad(3.0), kHi, params());
  EXPECT_TRUE(s.at_limit);
  EXPECT_LT(s.speed_rad_s, 0.0);
  s = servo(kLo, kLo - 1.0, params());
  EXPECT_TRUE(s.at_limit);
  EXPECT_GT(s.speed_rad_s, 0.0);
  EXPECT_NEAR(s.speed_rad_s, 5.0 * deg_to_rad(0.5), 1e-12);
}

TEST(JointServo, NonFiniteInputHoldsStill) {
  EXPECT_EQ(servo(std::nan(""), 0.0, params()).speed_rad_s, 0.0);
  EXPECT_EQ(servo(0.0, INFINITY, params()).speed_rad_s, 0.0);
}

TEST(JointServo, NeverDrivesTowardsAStopOverRandomStates) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> angle(kLo - 0.2, kHi + 0.2);
  std::uniform_real_distribution<double> gain(0.0, 100.0);
  std::uniform_real_distribution<double> previous(-kVmax, kVmax);
  const double margin = deg_to_rad(0.5);
  for (int i = 0; i < 100000; ++i) {
    const double a = angle(rng);
    const double v0 = previous(rng);
    const auto s = servo(a, angle(rng), params(gain(rng)), v0);
    ASSERT_LE(std::abs(s.speed_rad_s), kVmax);
    const double predicted = a + strider::kCycle_s * v0;  // when this command takes over
    const double reach = predicted + strider::kCycle_s * s.speed_rad_s;
    if (s.speed_rad_s > 0.0) {
      ASSERT_LE(reach, kHi - margin + 1e-12) << a << " " << v0;
    }
    if (s.speed_rad_s < 0.0) {
      ASSERT_GE(reach, kLo + margin - 1e-12) << a << " " << v0;
    }
    if (a >= kHi) {
      ASSERT_LE(s.speed_rad_s, 0.0);
    }
    if (a <= kLo) {
      ASSERT_GE(s.speed_rad_s, 0.0);
    }
  }
}

// The server's hinge as FACTS.md describes it, reduced to kinematics: the speed command the agent
// sends in reply to the perception of step k reaches the server at step k + 1, is dropped if the
// joint is then at or past a limit, and otherwise replaces the persisting motor speed; the stop
// holds the joint at the limit. Returns the number of dropped commands; `final_angle` gets the end.
template <typename Servo>
int run_hinge(Servo servo, double start, double target, int steps, double& final_angle, double& max_angle) {
  constexpr double dt = strider::kCycle_s;
  double angle = start;
  double motor = 0.0;
  double in_flight = 0.0;  // sent at the previous step, arrives now
  int dropped = 0;
  max_angle = angle;
  for (int k = 0; k < steps; ++k) {
    const double command = servo(angle, target);  // the agent's answer to this perception
    if (k > 0) {
      if (angle > kLo && angle < kHi) motor = in_flight;
      else ++dropped;
    }
    in_flight = command;
    angle = std::clamp(angle + dt * std::clamp(motor, -kVmax, kVmax), kLo, kHi);
    max_angle = std::max(max_angle, angle);
  }
  final_angle = angle;
  return dropped;
}

TEST(JointServo, ClosedLoopAgainstTheServerHingeNeverHitsTheStop) {
  for (const double gain : {5.0, 12.5, 25.0, 50.0, 60.0}) {
    const JointServoParams p = params(gain);
    double previous = 0.0;
    double end = 0.0;
    double peak = 0.0;
    const int dropped = run_hinge(
        [&](double a, double t) {
          previous = servo(a, t, p, previous).speed_rad_s;
          return previous;
        },
        0.0, deg_to_rad(120.0), 400, end, peak);
    EXPECT_EQ(dropped, 0) << gain;
    EXPECT_LE(peak, kHi - deg_to_rad(0.5) + 1e-12) << gain;
    if (gain <= 50.0) {
      EXPECT_NEAR(end, kHi - deg_to_rad(0.5), 1e-6) << gain;
    }
  }
}

TEST(JointServo, MatchesTheClosedFormOfTheDelayedLoop) {
  // Far from the limits, with the two-cycle latency, the predicted angle is the angle one cycle
  // later, so e[k+2] = (1 - gain dt) e[k+1] with e[0] = e[1] = the initial error: a geometric
  // approach without overshoot for gain dt <= 1, reaching the target in one command at 1 / dt.
  for (const double gain : {5.0, 25.0, 50.0}) {
    const JointServoParams p = params(gain);
    double previous = 0.0;
    double end = 0.0;
    double peak = 0.0;
    std::vector<double> angles;
    run_hinge(
        [&](double a, double t) {
          angles.push_back(a);
          previous = servo(a, t, p, previous).speed_rad_s;
          return previous;
        },
        0.0, 0.1, 60, end, peak);  // 0.1 rad: below the maximum speed at every gain
    std::vector<double> e{0.1, 0.1};  // nothing acts before the first command lands
    while (e.size() < angles.size()) e.push_back((1.0 - gain * strider::kCycle_s) * e.back());
    for (std::size_t k = 0; k < angles.size(); ++k) EXPECT_NEAR(0.1 - angles[k], e[k], 1e-12) << gain << " " << k;
    EXPECT_LE(peak, 0.1 + 1e-12) << gain;
  }
}

TEST(JointServo, ANaiveServoGetsStuckOnTheStop) {
  // The reference the test above guards against: plain clamped P control into the stop.
  double end = 0.0;
  double peak = 0.0;
  const int dropped = run_hinge(
      [](double a, double t) { return std::clamp(20.0 * (t - a), -kVmax, kVmax); }, 0.0, deg_to_rad(120.0), 100,
      end, peak);
  EXPECT_GT(dropped, 0);
  EXPECT_EQ(end, kHi);
}

JointServoLimits nao_like_limits(std::size_t joint_count) {
  JointServoLimits l;
  l.joint_count = joint_count;
  l.lower_rad.fill(deg_to_rad(-45.0));
  l.upper_rad.fill(deg_to_rad(45.0));
  l.max_speed_rad_s.fill(kVmax);
  return l;
}

TEST(JointServo, StepServesEveryJointOfTheTypeAndNoOther) {
  JointArray<double> angle{};
  JointArray<double> target{};
  target.fill(0.1);
  target[strider::index(JointId::LKnee)] = 0.3;
  const auto out = servo_step({angle, target, {}}, nao_like_limits(strider::kJointCountNoToes), params(5.0));
  EXPECT_DOUBLE_EQ(out.speed_rad_s[strider::index(JointId::HeadYaw)], 0.5);
  EXPECT_DOUBLE_EQ(out.speed_rad_s[strider::index(JointId::LKnee)], 1.5);
  EXPECT_EQ(out.speed_rad_s[strider::index(JointId::LToe)], 0.0);
  EXPECT_EQ(out.speed_rad_s[strider::index(JointId::RToe)], 0.0);
  const auto with_toes = servo_step({angle, target, {}}, nao_like_limits(strider::kJointCount), params(5.0));
  EXPECT_DOUBLE_EQ(with_toes.speed_rad_s[strider::index(JointId::RToe)], 0.5);
}

TEST(JointServo, StepDoesNotAllocate) {
  JointServoInput in;
  in.target_rad.fill(0.2);
  const JointServoLimits limits = nao_like_limits(strider::kJointCount);
  const JointServoParams p = params(5.0);
  double sum = 0.0;
  const strider::testing::AllocationCounter counter;
  for (int i = 0; i < 1000; ++i) {
    const auto out = servo_step(in, limits, p);
    in.previous_speed_rad_s = out.speed_rad_s;
    sum += out.speed_rad_s[0];
    in.angle_rad[0] += 1e-4;
  }
  EXPECT_EQ(counter.count(), 0u);
  EXPECT_GT(sum, 0.0);
}

}  // namespace
