// The two-mass split of the paper's eq. (4) (two_mass.hpp).
#include "strider/robot/two_mass.hpp"

namespace strider::robot {

TwoMassModel two_mass_model(const KinematicModel& model, const FkResult& fk, Side support) {
  TwoMassModel t;
  Eigen::Vector3d torso_weighted = Eigen::Vector3d::Zero();
  Eigen::Vector3d lower_weighted = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < model.body_count; ++i) {
    const double m = model.mass_kg[i];
    if (is_torso_mass_body(body_at(i))) {
      t.torso_mass_kg += m;
      torso_weighted += m * fk.bodies[i].torso_p_body_m;
    } else {
      t.lower_body_mass_kg += m;
      lower_weighted += m * fk.bodies[i].torso_p_body_m;
    }
  }
  const Eigen::Vector3d torso_p_torso_com = torso_weighted / t.torso_mass_kg;
  const Eigen::Vector3d torso_p_lower_com = lower_weighted / t.lower_body_mass_kg;
  const Eigen::Vector3d torso_p_pivot =
      0.5 * (fk.torso_p_anchor_m[index(JointId::LHipPitch)] + fk.torso_p_anchor_m[index(JointId::RHipPitch)]);

  const BodyPose& sole = fk.sole(support);
  const auto to_sole = [&](const Eigen::Vector3d& torso_p) -> Eigen::Vector3d {
    return sole.torso_R_body.transpose() * (torso_p - sole.torso_p_body_m);
  };
  t.sole_p_torso_com_m = to_sole(torso_p_torso_com);
  t.sole_p_lower_body_com_m = to_sole(torso_p_lower_com);
  t.sole_p_hip_pivot_m = to_sole(torso_p_pivot);
  t.sole_p_com_m = to_sole(fk.torso_p_com_m);
  t.z_c_m = t.sole_p_lower_body_com_m.z();
  t.z_to_m = t.sole_p_torso_com_m.z();
  t.torso_length_m = (torso_p_torso_com - torso_p_pivot).norm();
  return t;
}

}  // namespace strider::robot
