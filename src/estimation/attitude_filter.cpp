#include "strider/estimation/attitude_filter.hpp"

#include <cmath>

namespace strider::estimation {

namespace {

// Exp map of a rotation vector (rad) as a unit quaternion.
Eigen::Quaterniond exp_map(const Eigen::Vector3d& rotation_vector) {
  const double angle = rotation_vector.norm();
  if (angle < 1e-12) {
    // Second order: q = (1, v/2), normalised.
    return Eigen::Quaterniond(1.0, 0.5 * rotation_vector.x(), 0.5 * rotation_vector.y(),
                              0.5 * rotation_vector.z())
        .normalized();
  }
  return Eigen::Quaterniond(Eigen::AngleAxisd(angle, rotation_vector / angle));
}

// One cycle of a "held without a break" timer: held_s grows by a cycle while the condition holds
// and restarts at 0 when it does not; true once it has held for needed_s.
bool held_for(double& held_s, bool condition, double needed_s) {
  held_s = condition ? held_s + kCycle_s : 0.0;
  return condition && held_s >= needed_s - 1e-9;
}

}  // namespace

void declare_block(params::Block& b, AttitudeFilterParams& p) {
  b.real("correction_gain_per_s", p.correction_gain_per_s,
         {.unit = params::kPerSecond, .def = 0.1, .min = 0.0, .max = 20.0,
          .doc = "Tilt correction gain kp of the complementary filter (time constant 1/kp), while still."});
  b.real("accel_gate_ratio", p.accel_gate_ratio,
         {.unit = params::kUnitless, .def = 0.15, .min = 0.001, .max = 1.0,
          .doc = "Accelerometer used only when | |a| / g - 1 | is at most this."});
  b.real("still_rate_deg_s", p.still_rate_rad_s,
         {.unit = params::kDegPerSecond, .def = 3.0, .min = 0.01, .max = 90.0,
          .doc = "The torso counts as still while the gyro's magnitude is at most this."});
  b.real("still_time_s", p.still_time_s,
         {.unit = params::kSeconds, .def = 0.2, .min = 0.02, .max = 10.0,
          .doc = "How long the torso must be still before the accelerometer corrects the tilt."});
  b.real("relevel_angle_deg", p.relevel_angle_rad,
         {.unit = params::kDegrees, .def = 10.0, .min = 2.0, .max = 90.0,
          .doc = "Disagreement between measured and estimated up that, held, resets the tilt."});
  b.real("relevel_time_s", p.relevel_time_s,
         {.unit = params::kSeconds, .def = 0.5, .min = 0.02, .max = 10.0,
          .doc = "How long the disagreement must last before the tilt is reset."});
}

Eigen::Quaterniond tilt_from_up(const Eigen::Vector3d& torso_up) {
  // world_R_torso * torso_up = e_z.
  return Eigen::Quaterniond::FromTwoVectors(torso_up.normalized(), Eigen::Vector3d::UnitZ());
}

double tilt_error_rad(const Eigen::Matrix3d& est, const Eigen::Matrix3d& truth) {
  const Eigen::Vector3d up_est = est.transpose().col(2);
  const Eigen::Vector3d up_true = truth.transpose().col(2);
  return std::atan2(up_est.cross(up_true).norm(), up_est.dot(up_true));
}

AttitudeFilterOutput attitude_step(const Eigen::Vector3d& gyro, const Eigen::Vector3d& accel,
                                   bool has_accel, const AttitudeFilterParams& p,
                                   AttitudeFilterState& s) {
  AttitudeFilterOutput out;
  const double accel_norm = accel.norm();
  const bool accel_ok = has_accel && accel.allFinite() &&
                        std::abs(accel_norm / kGravity_m_s2 - 1.0) <= p.accel_gate_ratio;
  const Eigen::Vector3d gyro_ok = gyro.allFinite() ? gyro : Eigen::Vector3d::Zero();
  const bool still = held_for(s.still_s, gyro_ok.norm() <= p.still_rate_rad_s, p.still_time_s);

  // The accelerometer reports the previous step: compare it with the estimate before this
  // cycle's propagation.
  Eigen::Vector3d correction = Eigen::Vector3d::Zero();
  if (accel_ok) {
    const Eigen::Vector3d a_hat = accel / accel_norm;
    if (!s.initialised) {
      s.world_q_torso = tilt_from_up(a_hat);
      s.initialised = true;
    } else {
      const Eigen::Vector3d v_hat = s.world_q_torso.conjugate() * Eigen::Vector3d::UnitZ();
      const Eigen::Vector3d e = a_hat.cross(v_hat);
      const double disagreement = std::atan2(e.norm(), a_hat.dot(v_hat));
      if (held_for(s.disagreement_s, disagreement > p.relevel_angle_rad, p.relevel_time_s)) {
        // New tilt from the accelerometer, yaw kept: rotate the estimate by the rotation that
        // takes the estimated up onto the measured one (about a horizontal axis).
        s.world_q_torso = (s.world_q_torso * Eigen::Quaterniond::FromTwoVectors(a_hat, v_hat)).normalized();
        s.disagreement_s = 0.0;
        out.relevelled = true;
      } else if (still) {
        correction = p.correction_gain_per_s * e;
        out.corrected = true;
      }
    }
  } else {
    s.disagreement_s = 0.0;
  }
  const Eigen::Vector3d omega = gyro_ok + correction;
  s.world_q_torso = (s.world_q_torso * exp_map(omega * kCycle_s)).normalized();

  out.world_R_torso = s.world_q_torso.toRotationMatrix();
  out.initialised = s.initialised;
  out.accel_used = accel_ok;
  return out;
}

}  // namespace strider::estimation
