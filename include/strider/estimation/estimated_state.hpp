#pragma once
// EstimatedState: the output of the estimation stage (state_estimator.hpp), every cycle.
//
// Frames (each name says where a quantity lives, Pinocchio style a_p_b = position of b in a):
//  - torso:   Strider's torso frame (robot_model.hpp): torso centre, x forward, y left, z up.
//  - world:   gravity-aligned (z up); its yaw origin is the torso's yaw when the attitude filter
//             initialised (yaw is the integrated gyro: no magnetometer), its origin is unused.
//  - support: the support foot's frame levelled by the IMU: origin at the support foot's sole
//             point (robot_model.hpp's Foot), z up against gravity, x the support foot's
//             forward axis projected on the horizontal plane. The paper's "COM relative to the
//             support foot, rotated by the IMU" (section 4.1) lives here; it does not drift in yaw.

#include "strider/common/joints.hpp"

#include <Eigen/Core>

namespace strider::estimation {

struct EstimatedState {
  // Attitude (attitude_filter.hpp).
  Eigen::Matrix3d world_R_torso = Eigen::Matrix3d::Identity();
  bool attitude_initialised = false;  // tilt set from an accepted accelerometer reading
  bool accel_used = false;            // this cycle's accelerometer passed the gate
  bool attitude_corrected = false;    // ... and the torso was still: it corrected the tilt

  // Contacts (support_detector.hpp).
  Side support_side = Side::Left;
  bool left_contact = false;
  bool right_contact = false;
  bool airborne = false;          // neither foot in contact
  bool support_switched = false;  // the support foot changed this cycle
  double left_load_n = 0.0;       // foot (+ toe) normal force, N
  double right_load_n = 0.0;

  // Kinematics (forward kinematics rotated by the attitude).
  Eigen::Vector3d torso_p_com_m = Eigen::Vector3d::Zero();     // whole-body COM, torso frame
  Eigen::Matrix3d support_R_torso = Eigen::Matrix3d::Identity();
  Eigen::Vector3d support_p_torso_m = Eigen::Vector3d::Zero();  // torso centre
  Eigen::Vector3d support_p_com_m = Eigen::Vector3d::Zero();    // whole-body COM
  Eigen::Vector3d support_v_com_m_s = Eigen::Vector3d::Zero();  // its derivative, lag-filtered
  Eigen::Vector3d support_p_swing_sole_m = Eigen::Vector3d::Zero();  // the other foot's sole point
};

}  // namespace strider::estimation
