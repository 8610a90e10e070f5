#include "strider/estimation/state_estimator.hpp"

#include "strider/common/units.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>

namespace strider::estimation {

void declare_params(params::Block& root, EstimatorParams& p) {
  params::Block b = root.block("estimator", "State estimation (attitude, support foot, COM).");
  b.block("attitude", p.attitude, "Complementary (Mahony) attitude filter.");
  b.block("support", p.support, "Support foot from the foot force sensors.");
  b.real("com_velocity_time_constant_s", p.com_velocity_time_constant_s,
         {.unit = params::kSeconds, .def = 0.03, .min = 0.0, .max = 1.0,
          .doc = "First-order lag on the COM velocity (finite difference of the COM position)."});
}

namespace {

constexpr std::size_t slot(Side s) { return s == Side::Left ? 0 : 1; }

Eigen::Matrix3d rot_z(double angle_rad) {
  return Eigen::AngleAxisd(angle_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
}

}  // namespace

EstimatedState step(const EstimatorInput& in, const EstimatorParams& p, EstimatorWorkspace& ws) {
  EstimatedState out;

  // 1. Attitude.
  const AttitudeFilterOutput att =
      attitude_step(in.has_gyro ? in.torso_gyro_rad_s : Eigen::Vector3d::Zero(),
                    in.torso_accel_m_s2, in.has_accel, p.attitude, ws.attitude);
  out.world_R_torso = att.world_R_torso;
  out.attitude_initialised = att.initialised;
  out.accel_used = att.accel_used;
  out.attitude_corrected = att.corrected;

  // 2. Support foot.
  out.left_load_n = std::isfinite(in.left_load_n) ? std::max(0.0, in.left_load_n) : 0.0;
  out.right_load_n = std::isfinite(in.right_load_n) ? std::max(0.0, in.right_load_n) : 0.0;
  const SupportDetectorOutput sup = support_step(out.left_load_n, out.right_load_n, p.support, ws.support);
  out.support_side = sup.support;
  out.left_contact = sup.left_contact;
  out.right_contact = sup.right_contact;
  out.airborne = sup.airborne;
  out.support_switched = sup.switched;

  // 3. COM relative to each foot, in that foot's levelled frame.
  out.torso_p_com_m = in.torso_p_com_m;
  std::array<Eigen::Matrix3d, 2> foot_R_torso;
  std::array<Eigen::Vector3d, 2> foot_p_com;
  std::array<double, 2> heading{};
  for (std::size_t f = 0; f < 2; ++f) {
    const Eigen::Vector3d world_x_foot = out.world_R_torso * in.torso_R_foot[f].col(0);
    heading[f] = std::atan2(world_x_foot.y(), world_x_foot.x());
    foot_R_torso[f] = rot_z(-heading[f]) * out.world_R_torso;
    foot_p_com[f] = foot_R_torso[f] * (in.torso_p_com_m - in.torso_p_sole_m[f]);
  }
  const std::size_t s = slot(out.support_side);
  const std::size_t o = 1 - s;
  out.support_R_torso = foot_R_torso[s];
  out.support_p_com_m = foot_p_com[s];
  out.support_p_torso_m = -(foot_R_torso[s] * in.torso_p_sole_m[s]);
  out.support_p_swing_sole_m = foot_R_torso[s] * (in.torso_p_sole_m[o] - in.torso_p_sole_m[s]);

  // 4. COM velocity: finite difference in the support frame, then the first-order lag.
  Eigen::Vector3d raw_velocity = Eigen::Vector3d::Zero();
  if (ws.has_previous) {
    raw_velocity = (foot_p_com[s] - ws.previous_foot_p_com_m[s]) / kCycle_s;
    if (out.support_switched && ws.com_velocity.initialised)
      ws.com_velocity.value = rot_z(ws.previous_heading_rad[o] - ws.previous_heading_rad[s]) *
                              ws.com_velocity.value;
  }
  out.support_v_com_m_s =
      ws.com_velocity.step(raw_velocity, lag_alpha(p.com_velocity_time_constant_s, kCycle_s));
  ws.previous_foot_p_com_m = foot_p_com;
  ws.previous_heading_rad = heading;
  ws.has_previous = true;
  return out;
}

double foot_load_n(const protocol::FootContact& contact) {
  if (!contact.contact || !std::isfinite(contact.force_n.z())) return 0.0;
  return std::max(0.0, contact.force_n.z());
}

EstimatorInput make_estimator_input(const robot::KinematicModel& kinematics,
                                    const protocol::Perception& perception, robot::FkResult& fk) {
  using protocol::FootSensor;
  EstimatorInput in;
  in.torso_gyro_rad_s = perception.gyro_rad_s;
  in.has_gyro = perception.has_gyro;
  in.torso_accel_m_s2 = perception.accel_m_s2;
  in.has_accel = perception.has_accel;
  in.left_load_n = foot_load_n(perception.foot_contact(FootSensor::LeftFoot)) +
                   foot_load_n(perception.foot_contact(FootSensor::LeftToe));
  in.right_load_n = foot_load_n(perception.foot_contact(FootSensor::RightFoot)) +
                    foot_load_n(perception.foot_contact(FootSensor::RightToe));
  JointArray<double> q{};
  for (std::size_t i = 0; i < kJointCount; ++i) {
    const double a = perception.joint_angle_rad[i];
    q[i] = perception.joint_present[i] && std::isfinite(a) ? a : 0.0;
  }
  robot::forward_kinematics(kinematics, q, fk);
  in.torso_p_com_m = fk.torso_p_com_m;
  for (std::size_t f = 0; f < 2; ++f) {
    in.torso_R_foot[f] = fk.torso_T_sole[f].torso_R_body;
    in.torso_p_sole_m[f] = fk.torso_T_sole[f].torso_p_body_m;
  }
  return in;
}

}  // namespace strider::estimation
