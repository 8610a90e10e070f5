#pragma once
// Torso attitude from the gyro and the accelerometer: a Mahony-style complementary filter on
// SO(3) (Mahony, Hamel, Pflimlin, "Nonlinear complementary filters on the special orthogonal
// group", IEEE TAC 2008, the "explicit complementary filter" with one vector measurement).
//
//   world_R_torso(k) = world_R_torso(k-1) * Exp((gyro + kp * e) * dt),   dt = kCycle_s,
//   the kp * e term only while the torso is still (below)
//   e = a_hat x v_hat   (a_hat: measured up direction = accel / |accel|, torso frame;
//                        v_hat: estimated up direction = world_R_torso^T e_z)
// (Mahony's bias integrator is left out: SimSpark's gyro has no bias.)
//
// Why this filter (and not an EKF): in SimSpark the gyro is exact up to its 0.01 deg/s print
// resolution (no noise, no bias), so integrating it is nearly perfect and only the initial tilt
// and slow drift need correcting. The accelerometer is also noise-free but measures the specific
// force, i.e. gravity PLUS the torso's own linear acceleration: +-1 m/s^2 while the robot rocks
// (about 6 deg of apparent tilt). It is also a finite difference of the velocity one step late.
// An EKF would need noise models that SimSpark does not have. Because the accelerometer is one
// step late, its up direction is compared with the PREVIOUS cycle's estimate. Readings with
// | |a| - g | above a gate (free fall, landing spikes, the 29.42 m/s^2 spike after a teleport)
// are not used; the gate is a ratio of g.
//
// The correction acts only while the torso is STILL: |gyro| at most still_rate for still_time
// without a break. A walk never is: its torso rocks at the gait frequency, so walking is gyro
// integration alone, which does not drift in SimSpark. Measured on the stability course (8
// episodes of the arms policy, rms tilt error about x / y against the true attitude of the same
// cycle): with the correction acting on every gated reading at 0.1 /s, 0.11 / 0.16 deg in the
// first 5 s grew to 0.79 / 0.85 deg after 70 s; gated by stillness, 0.02-0.04 deg throughout
// the 150 s. The drift is the correction's own: the readings that pass the magnitude gate while
// walking carry the gait's linear acceleration, and do not average it out.
// Still is judged by the gyro alone, so a torso that translates without turning (a sideways hip
// sway) counts as still, and its linear acceleration reaches the estimate through the low-pass
// kp / (s + kp): kp stays low for that. On the real server's recorded sway
// (reference/dynamic/sway_type0_k10, 0.58 m/s^2 at 0.4 Hz) the tilt error peaks at 0.078 deg with
// kp = 0.1 /s and at 0.78 deg with 1 /s.
//
// The first accepted accelerometer reading initialises the tilt directly (yaw 0); before that the
// filter integrates the gyro from the identity and reports initialised = false. Re-levelling:
// when accepted readings disagree with the estimate by more than relevel_angle for relevel_time
// without a break (a teleport, or the server's `move`, turns the robot without any gyro signal),
// the tilt is reset from the accelerometer and the yaw kept. A walk cannot trigger it: 10 deg of
// apparent tilt needs 1.7 m/s^2 of horizontal acceleration held for the whole 0.5 s. Yaw is not
// observable (no magnetometer): it is the integrated gyro, with an arbitrary origin.
//
// Frames: torso = Strider's robot frame of the torso (x forward, y left, z up); world = a
// gravity-aligned frame (z up) whose yaw origin is the torso's yaw at initialisation.

#include "strider/common/params.hpp"
#include "strider/common/units.hpp"

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace strider::estimation {

// Declared once, with units and bounds, in declare_block below (estimator.attitude.*).
struct AttitudeFilterParams {
  double correction_gain_per_s = 0.0;  // kp: the accelerometer correction's bandwidth, rad/s
  double accel_gate_ratio = 0.0;       // accelerometer used only when | |a| / g - 1 | <= this
  double still_rate_rad_s = 0.0;       // the torso is still while |gyro| <= this ...
  double still_time_s = 0.0;           // ... for this long; only then does the correction act
  double relevel_angle_rad = 0.0;      // persistent disagreement that resets the tilt, rad
  double relevel_time_s = 0.0;         // ... when it lasts this long, s
};

void declare_block(params::Block& block, AttitudeFilterParams& p);

struct AttitudeFilterState {
  Eigen::Quaterniond world_q_torso = Eigen::Quaterniond::Identity();
  bool initialised = false;  // the tilt has been set from an accepted accelerometer reading
  double disagreement_s = 0.0;  // how long accepted readings have disagreed by > relevel_angle
  double still_s = 0.0;         // how long |gyro| has been at most still_rate
};

struct AttitudeFilterOutput {
  Eigen::Matrix3d world_R_torso = Eigen::Matrix3d::Identity();
  bool initialised = false;
  bool accel_used = false;  // this cycle's accelerometer reading passed the gate
  bool corrected = false;   // ... and the torso was still: the correction acted
  bool relevelled = false;  // the tilt was reset from the accelerometer this cycle
};

// One cycle. torso_gyro_rad_s: angular velocity, torso frame. torso_accel_m_s2: specific force,
// torso frame (+9.81 on z at rest). has_accel false: gyro only.
AttitudeFilterOutput attitude_step(const Eigen::Vector3d& torso_gyro_rad_s,
                                   const Eigen::Vector3d& torso_accel_m_s2, bool has_accel,
                                   const AttitudeFilterParams& params, AttitudeFilterState& state);

// The rotation with the given up direction (torso frame) and zero yaw in the sense of the
// minimal rotation taking up_torso to world z.
Eigen::Quaterniond tilt_from_up(const Eigen::Vector3d& torso_up);

// Angle between the estimated and the true world z axis seen from the torso (tilt error), rad.
double tilt_error_rad(const Eigen::Matrix3d& world_R_torso_estimate,
                      const Eigen::Matrix3d& world_R_torso_truth);

}  // namespace strider::estimation
