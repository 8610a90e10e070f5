// The attitude filter against closed forms: exact tracking of a known rotation, the tilt error's
// decay law, the low-pass attenuation of a linear acceleration, the accelerometer gate, and the
// stillness that the correction waits for.
#include <gtest/gtest.h>

#include "strider/common/units.hpp"
#include "strider/estimation/attitude_filter.hpp"
#include "strider/estimation/state_estimator.hpp"

#include <Eigen/Geometry>

#include <cmath>

namespace strider::estimation {
namespace {

AttitudeFilterParams default_params() { return params::defaults<EstimatorParams>().attitude; }

Eigen::Vector3d specific_force(const Eigen::Matrix3d& world_R_torso,
                               const Eigen::Vector3d& world_accel = Eigen::Vector3d::Zero()) {
  return world_R_torso.transpose() * (world_accel + Eigen::Vector3d(0, 0, kGravity_m_s2));
}

TEST(AttitudeFilter, DefaultsAreDeclaredOnce) {
  const AttitudeFilterParams p = default_params();
  EXPECT_DOUBLE_EQ(p.correction_gain_per_s, 0.1);
  EXPECT_NEAR(p.relevel_angle_rad, deg_to_rad(10.0), 1e-15);
  EXPECT_DOUBLE_EQ(p.accel_gate_ratio, 0.15);
  EXPECT_NEAR(p.still_rate_rad_s, deg_to_rad(3.0), 1e-15);
  EXPECT_DOUBLE_EQ(p.still_time_s, 0.2);
}

TEST(AttitudeFilter, InitialisesTiltFromTheFirstAcceptedReading) {
  const Eigen::Matrix3d truth =
      (Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitX()) * Eigen::AngleAxisd(-0.1, Eigen::Vector3d::UnitY()))
          .toRotationMatrix();
  AttitudeFilterState s;
  const auto out = attitude_step(Eigen::Vector3d::Zero(), specific_force(truth), true, default_params(), s);
  EXPECT_TRUE(out.initialised);
  EXPECT_LT(tilt_error_rad(out.world_R_torso, truth), 1e-12);
}

TEST(AttitudeFilter, FreeFallAndTeleportSpikesAreGated) {
  AttitudeFilterState s;
  const auto p = default_params();
  auto out = attitude_step(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), true, p, s);  // free fall
  EXPECT_FALSE(out.accel_used);
  EXPECT_FALSE(out.initialised);
  out = attitude_step(Eigen::Vector3d::Zero(), Eigen::Vector3d(0, 0, 29.42), true, p, s);  // teleport
  EXPECT_FALSE(out.accel_used);
  out = attitude_step(Eigen::Vector3d::Zero(), Eigen::Vector3d(0, 0, 9.81), false, p, s);  // absent
  EXPECT_FALSE(out.accel_used);
  out = attitude_step(Eigen::Vector3d::Zero(), Eigen::Vector3d(0, 0, 9.81), true, p, s);
  EXPECT_TRUE(out.accel_used);
  EXPECT_TRUE(out.initialised);
}

// A rotation at a constant body rate, exact gyro, accelerometer one step late (as the server's):
// the filter stays on the true attitude (no correction is needed, none is made).
TEST(AttitudeFilter, TracksAKnownRotationExactly) {
  const Eigen::Vector3d omega(0.3, -0.2, 0.5);  // rad/s, torso frame
  const Eigen::Matrix3d r0 = tilt_from_up(Eigen::Vector3d(0.1, 0.05, 1.0)).toRotationMatrix();
  const Eigen::Matrix3d step = Eigen::AngleAxisd(omega.norm() * kCycle_s, omega.normalized()).toRotationMatrix();
  AttitudeFilterState s;
  const auto p = default_params();
  Eigen::Matrix3d previous = r0;  // the accelerometer of cycle k sees the attitude of cycle k-1
  Eigen::Matrix3d truth = r0 * step;
  attitude_step(omega, specific_force(previous), true, p, s);
  double worst = 0.0;
  for (int k = 1; k < 500; ++k) {
    previous = truth;
    truth = truth * step;
    const auto out = attitude_step(omega, specific_force(previous), true, p, s);
    worst = std::max(worst, Eigen::AngleAxisd(out.world_R_torso.transpose() * truth).angle());
  }
  EXPECT_LT(worst, 1e-9);
}

// Static robot, estimate tilted by e0: the correction obeys de/dt = -kp sin(e), whose solution is
// tan(e/2) = tan(e0/2) exp(-kp t).
TEST(AttitudeFilter, TiltErrorDecaysAsTheClosedForm) {
  AttitudeFilterParams p = default_params();
  p.correction_gain_per_s = 0.5;
  p.relevel_angle_rad = deg_to_rad(90.0);  // no re-levelling: the law alone
  p.still_time_s = kCycle_s;               // still from the first cycle
  const double e0 = 0.5;
  AttitudeFilterState s;
  s.initialised = true;
  s.world_q_torso = Eigen::Quaterniond(Eigen::AngleAxisd(e0, Eigen::Vector3d::UnitX()));
  const Eigen::Matrix3d truth = Eigen::Matrix3d::Identity();
  for (int k = 1; k <= 100; ++k) {
    const auto out = attitude_step(Eigen::Vector3d::Zero(), specific_force(truth), true, p, s);
    const double t = k * kCycle_s;
    const double expected = 2.0 * std::atan(std::tan(e0 / 2.0) * std::exp(-p.correction_gain_per_s * t));
    // Forward-Euler discretisation of the law: relative error about k (kp dt)^2 / 2 <= 0.5 %.
    EXPECT_NEAR(tilt_error_rad(out.world_R_torso, truth), expected, 0.01 * expected) << "t " << t;
  }
}

// Upright torso, still (no rotation), pushed sideways with a = A sin(w t): the accelerometer's
// apparent tilt A/g sin(wt) reaches the estimate through the first-order low-pass kp / (s + kp):
// amplitude (A/g) kp / sqrt(kp^2 + w^2).
TEST(AttitudeFilter, LinearAccelerationIsLowPassed) {
  const auto p = default_params();
  const double amplitude = 1.0, w = 2.0 * kPi * 1.0;
  const Eigen::Matrix3d truth = Eigen::Matrix3d::Identity();
  AttitudeFilterState s;
  attitude_step(Eigen::Vector3d::Zero(), specific_force(truth), true, p, s);
  double worst = 0.0;
  for (int k = 1; k < 5000; ++k) {
    const double t = k * kCycle_s;
    const Eigen::Vector3d a(0, amplitude * std::sin(w * t), 0);
    const auto out = attitude_step(Eigen::Vector3d::Zero(), specific_force(truth, a), true, p, s);
    EXPECT_FALSE(out.relevelled);
    // After 60 s the start transient, exp(-kp t), has died out.
    if (t > 60.0) worst = std::max(worst, tilt_error_rad(out.world_R_torso, truth));
  }
  const double kp = p.correction_gain_per_s;
  const double expected = std::atan(amplitude / kGravity_m_s2) * kp / std::hypot(kp, w);
  EXPECT_NEAR(worst, expected, 0.1 * expected);
}

// A torso rocking about x at the gait frequency, theta = A sin(w t), with a sideways acceleration
// of 1 m/s^2 in phase: |gyro| is below still_rate for only ~0.02 s around each reversal, never for
// still_time, so the accelerometer never corrects and the estimate is the exact gyro integral.
TEST(AttitudeFilter, ARockingTorsoIsTrackedByTheGyroAlone) {
  const auto p = default_params();
  const double amplitude = deg_to_rad(3.0), w = 2.0 * kPi * 1.5;
  AttitudeFilterState s;
  Eigen::Matrix3d truth = Eigen::Matrix3d::Identity();
  attitude_step(Eigen::Vector3d(amplitude * w, 0, 0), specific_force(truth), true, p, s);
  truth = Eigen::AngleAxisd(amplitude * w * kCycle_s, Eigen::Vector3d::UnitX()).toRotationMatrix();
  double worst = 0.0;
  int used = 0;
  for (int k = 1; k < 2500; ++k) {
    const double t = k * kCycle_s;
    const Eigen::Vector3d omega(amplitude * w * std::cos(w * t), 0, 0);
    const Eigen::Vector3d push(0, std::sin(w * t), 0);
    const Eigen::Vector3d force = specific_force(truth, push);  // one step late
    truth = truth * Eigen::AngleAxisd(omega.x() * kCycle_s, Eigen::Vector3d::UnitX()).toRotationMatrix();
    const auto out = attitude_step(omega, force, true, p, s);
    EXPECT_FALSE(out.corrected) << "t " << t;
    used += out.accel_used ? 1 : 0;
    worst = std::max(worst, Eigen::AngleAxisd(out.world_R_torso.transpose() * truth).angle());
  }
  EXPECT_GT(used, 2000);  // the readings pass the magnitude gate: stillness alone keeps them out
  EXPECT_LT(worst, 1e-9);
}

// The correction starts once |gyro| has stayed within still_rate for still_time, and a single
// faster cycle starts the wait again.
TEST(AttitudeFilter, TheCorrectionWaitsForStillness) {
  const auto p = default_params();
  const Eigen::Matrix3d truth = Eigen::Matrix3d::Identity();
  AttitudeFilterState s;
  s.initialised = true;
  s.world_q_torso = Eigen::Quaterniond(Eigen::AngleAxisd(0.05, Eigen::Vector3d::UnitY()));
  const int wait = static_cast<int>(std::lround(p.still_time_s / kCycle_s));
  const Eigen::Vector3d slow(0, 0, 0.5 * p.still_rate_rad_s);  // about z: no tilt change
  for (int k = 1; k <= wait; ++k) {
    const auto out = attitude_step(slow, specific_force(truth), true, p, s);
    EXPECT_EQ(out.corrected, k == wait) << k;
  }
  const Eigen::Vector3d fast(0, 0, 2.0 * p.still_rate_rad_s);
  EXPECT_FALSE(attitude_step(fast, specific_force(truth), true, p, s).corrected);
  const double before = tilt_error_rad(s.world_q_torso.toRotationMatrix(), truth);
  for (int k = 1; k < wait; ++k) EXPECT_FALSE(attitude_step(slow, specific_force(truth), true, p, s).corrected) << k;
  EXPECT_NEAR(tilt_error_rad(s.world_q_torso.toRotationMatrix(), truth), before, 1e-12);
  EXPECT_TRUE(attitude_step(slow, specific_force(truth), true, p, s).corrected);
  EXPECT_LT(tilt_error_rad(s.world_q_torso.toRotationMatrix(), truth), before);
}

// A teleport turns the torso by 30 deg (no gyro signal): after relevel_time_s of disagreement the
// tilt is reset from the accelerometer, the heading of the torso's x axis kept.
TEST(AttitudeFilter, RelevelsAfterATeleport) {
  const auto p = default_params();
  AttitudeFilterState s;
  const Eigen::Matrix3d before = Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Eigen::Matrix3d estimate_before =
      attitude_step(Eigen::Vector3d::Zero(), specific_force(before), true, p, s).world_R_torso;
  const double heading_before = std::atan2(estimate_before(1, 0), estimate_before(0, 0));
  const Eigen::Matrix3d after = before * Eigen::AngleAxisd(deg_to_rad(30), Eigen::Vector3d::UnitY()).toRotationMatrix();
  const int cycles = static_cast<int>(std::lround(p.relevel_time_s / kCycle_s));
  AttitudeFilterOutput out;
  for (int k = 1; k <= cycles; ++k) {
    out = attitude_step(Eigen::Vector3d::Zero(), specific_force(after), true, p, s);
    EXPECT_EQ(out.relevelled, k == cycles) << k;
  }
  out = attitude_step(Eigen::Vector3d::Zero(), specific_force(after), true, p, s);
  EXPECT_LT(tilt_error_rad(out.world_R_torso, after), 1e-9);
  // Pitch about the torso's y axis: the torso's x axis keeps its (estimated) heading.
  const Eigen::Vector3d x = out.world_R_torso.col(0);
  EXPECT_NEAR(std::atan2(x.y(), x.x()), heading_before, 1e-9);
}

}  // namespace
}  // namespace strider::estimation
