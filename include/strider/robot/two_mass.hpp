#pragma once
// The two masses of the paper's dynamics model, eq. (4):
//   xdd_c = mu (x_c + alpha l / (1 + alpha) theta_to - p_x) - alpha beta l / (1 + alpha beta) thetadd_to
//   alpha = m_to / m_c,  beta = z_to / z_c,  mu = (1 + alpha) / (1 + alpha beta) omega^2,
//   x_to = x_c + l theta_to,
// computed from the robot data and the current joint angles (nothing typed in).
//
// THE SPLIT (section 3: "the torso is considered as a mass with a small sinusoidal movement
// relative to the hip"):
//  - m_to, the torso mass: every body above the hips: torso, neck, head and both arms.
//  - m_c, the lower body: both legs, hip1 (yaw-pitch) down to the feet, and the toes of type 4.
//  - l: the distance from the hip pivot to the torso mass's centre. The torso pitches about the
//    hip pitch axes, so the pivot is the midpoint of the two hip pitch anchors (llj3, rlj3), at
//    the current angles. With x_to = x_c + l theta_to the model places the pivot above m_c.
//  - z_c, z_to: heights of m_c's and m_to's centres above the support sole, i.e. their z in the
//    support foot frame (origin at the sole point, axes the foot's; the foot is taken flat on the
//    ground, as the paper's estimator does, section 4.1). Eq. (4) follows from the ZMP of eq. (1)
//    with these two masses at constant heights, so z_c is the height of m_c (not of the
//    whole-body COM, which is also given for comparison). With this split eq. (4)'s
//    mu = (1 + alpha) / (1 + alpha beta) * g / z_c equals g / (whole-body COM height): the model
//    reduces to the LIPM of the whole-body COM when the torso does not pitch.
// All positions below are in the support foot frame.

#include "strider/common/joints.hpp"
#include "strider/robot/kinematics.hpp"
#include "strider/robot/robot_model.hpp"

#include <Eigen/Core>

namespace strider::robot {

// True for the bodies that make up the torso mass m_to (see above).
constexpr bool is_torso_mass_body(BodyId b) {
  const std::size_t i = index(b);
  return i < index(BodyId::LHip1);
}

struct TwoMassModel {
  double lower_body_mass_kg = 0.0;  // m_c
  double torso_mass_kg = 0.0;       // m_to
  Eigen::Vector3d sole_p_lower_body_com_m = Eigen::Vector3d::Zero();  // centre of m_c
  Eigen::Vector3d sole_p_torso_com_m = Eigen::Vector3d::Zero();       // centre of m_to
  Eigen::Vector3d sole_p_hip_pivot_m = Eigen::Vector3d::Zero();       // midpoint of hip pitch anchors
  Eigen::Vector3d sole_p_com_m = Eigen::Vector3d::Zero();             // whole-body COM
  double z_c_m = 0.0;            // height of m_c above the sole
  double z_to_m = 0.0;           // height of m_to above the sole
  double torso_length_m = 0.0;   // l = |torso COM - hip pivot|

  double alpha() const { return torso_mass_kg / lower_body_mass_kg; }  // eq. (4)
  double beta() const { return z_to_m / z_c_m; }                       // eq. (4)
};

// The split at the pose of fk (forward_kinematics of the same model), relative to the sole of
// the support foot. No allocation.
TwoMassModel two_mass_model(const KinematicModel& model, const FkResult& fk, Side support);

}  // namespace strider::robot
