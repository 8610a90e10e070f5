// Forward kinematics (kinematics.hpp).
#include "strider/robot/kinematics.hpp"

#include <cmath>

namespace strider::robot {

KinematicModel make_kinematic_model(const RobotModel& model) {
  KinematicModel k;
  k.robot_type = model.type.type;
  k.body_count = model.body_count();
  k.total_mass_kg = 0.0;
  for (std::size_t i = 0; i < k.body_count; ++i) {
    const Body& b = model.bodies[i];
    k.mass_kg[i] = b.mass_kg;
    k.total_mass_kg += b.mass_kg;
    if (!b.parent) continue;
    const Hinge& h = model.hinge(*parent_joint(b.id));
    KinematicModel::Link& link = k.links[i];
    link.parent = *b.parent;
    link.joint = h.id;
    link.axis = h.axis;
    link.parent_p_anchor_m = h.torso_p_anchor_m - model.body(*b.parent).torso_p_body_m;
    link.anchor_p_body_m = b.torso_p_body_m - h.torso_p_anchor_m;
  }
  for (const Side s : {Side::Left, Side::Right})
    k.foot_p_sole_m[s == Side::Left ? 0 : 1] = model.foot(s).foot_p_sole_m;
  return k;
}

Eigen::Matrix3d axis_angle_rotation(const Eigen::Vector3d& u, double angle_rad) {
  const double c = std::cos(angle_rad);
  const double s = std::sin(angle_rad);
  const double t = 1.0 - c;
  Eigen::Matrix3d r;
  r << c + t * u.x() * u.x(), t * u.x() * u.y() - s * u.z(), t * u.x() * u.z() + s * u.y(),
      t * u.x() * u.y() + s * u.z(), c + t * u.y() * u.y(), t * u.y() * u.z() - s * u.x(),
      t * u.x() * u.z() - s * u.y(), t * u.y() * u.z() + s * u.x(), c + t * u.z() * u.z();
  return r;
}

void forward_kinematics(const KinematicModel& model, const JointArray<double>& q_rad, FkResult& out) {
  out.bodies[0].torso_R_body.setIdentity();
  out.bodies[0].torso_p_body_m.setZero();
  Eigen::Vector3d weighted = model.mass_kg[0] * out.bodies[0].torso_p_body_m;
  for (std::size_t i = 1; i < model.body_count; ++i) {
    const KinematicModel::Link& link = model.links[i];
    const BodyPose& parent = out.bodies[index(link.parent)];
    BodyPose& body = out.bodies[i];
    const std::size_t j = strider::index(link.joint);
    const Eigen::Vector3d anchor = parent.torso_p_body_m + parent.torso_R_body * link.parent_p_anchor_m;
    out.torso_p_anchor_m[j] = anchor;
    out.torso_axis[j] = parent.torso_R_body * link.axis;
    body.torso_R_body = parent.torso_R_body * axis_angle_rotation(link.axis, q_rad[j]);
    body.torso_p_body_m = anchor + body.torso_R_body * link.anchor_p_body_m;
    weighted += model.mass_kg[i] * body.torso_p_body_m;
  }
  out.torso_p_com_m = weighted / model.total_mass_kg;
  for (std::size_t s = 0; s < 2; ++s) {
    const BodyPose& foot = out.bodies[index(s == 0 ? BodyId::LFoot : BodyId::RFoot)];
    out.torso_T_sole[s].torso_R_body = foot.torso_R_body;
    out.torso_T_sole[s].torso_p_body_m = foot.torso_p_body_m + foot.torso_R_body * model.foot_p_sole_m[s];
  }
}

}  // namespace strider::robot
