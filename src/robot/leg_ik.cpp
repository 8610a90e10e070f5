#include "strider/robot/leg_ik.hpp"
#include "strider/common/units.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>
#include <string>

namespace strider::robot {

namespace {

constexpr double kStructureTolerance = 1e-9;
constexpr double kDegenerate = 1e-12;

[[noreturn]] void structure_error(Side side, const std::string& what) {
  std::ostringstream s;
  s << "leg IK (" << (side == Side::Left ? "left" : "right")
    << " leg): the robot model does not have the structure the closed form needs: " << what;
  throw RobotModelError(s.str());
}

void expect_axis(Side side, const Hinge& h, const Eigen::Vector3d& expected) {
  if ((h.axis - expected).norm() > kStructureTolerance) {
    std::ostringstream s;
    s << "joint '" << names(h.id).perceptor << "' axis (" << h.axis.transpose() << ") should be ("
      << expected.transpose() << ")";
    structure_error(side, s.str());
  }
}

void expect_in_pitch_plane(Side side, const char* what, const Eigen::Vector3d& v) {
  if (std::abs(v.y()) > kStructureTolerance) {
    std::ostringstream s;
    s << what << " (" << v.transpose() << ") has a lateral component; it should lie in the pitch plane";
    structure_error(side, s.str());
  }
}

double angle_of(const Eigen::Vector2d& v) { return std::atan2(v.y(), v.x()); }


// Standard counter-clockwise rotation in the (x, z) plane: a rotation by q about -y.
Eigen::Vector2d rotate_xz(double q, const Eigen::Vector2d& v) {
  const double c = std::cos(q);
  const double s = std::sin(q);
  return {c * v.x() - s * v.y(), s * v.x() + c * v.y()};
}

double reach_at_knee(const LegIkModel& leg, double knee_rad) {
  return (leg.thigh_xz_m + rotate_xz(knee_rad, leg.shank_xz_m)).norm();
}

}  // namespace

LegIkModel make_leg_ik_model(const RobotModel& model, Side side) {
  const auto j = leg_joints(side);
  for (JointId id : j)
    if (!model.has(id)) structure_error(side, "a leg joint is missing from the model");
  const Hinge& yaw_pitch = model.hinge(j[0]);
  const Hinge& hip_roll = model.hinge(j[1]);
  const Hinge& hip_pitch = model.hinge(j[2]);
  const Hinge& knee = model.hinge(j[3]);
  const Hinge& ankle_pitch = model.hinge(j[4]);
  const Hinge& ankle_roll = model.hinge(j[5]);

  const Eigen::Vector3d roll_axis = Eigen::Vector3d::UnitX();
  const Eigen::Vector3d pitch_axis = -Eigen::Vector3d::UnitY();
  expect_axis(side, hip_roll, roll_axis);
  expect_axis(side, hip_pitch, pitch_axis);
  expect_axis(side, knee, pitch_axis);
  expect_axis(side, ankle_pitch, pitch_axis);
  expect_axis(side, ankle_roll, roll_axis);

  LegIkModel leg;
  leg.side = side;
  leg.torso_p_hip_m = yaw_pitch.torso_p_anchor_m;
  leg.hip_yaw_pitch_axis = yaw_pitch.axis.normalized();
  if ((hip_roll.torso_p_anchor_m - leg.torso_p_hip_m).norm() > kStructureTolerance ||
      (hip_pitch.torso_p_anchor_m - leg.torso_p_hip_m).norm() > kStructureTolerance)
    structure_error(side, "the hip yaw-pitch, roll and pitch anchors do not coincide");
  if (std::abs(leg.hip_yaw_pitch_axis.dot(roll_axis)) > 1.0 - 1e-6 ||
      std::abs(leg.hip_yaw_pitch_axis.dot(pitch_axis)) > 1.0 - 1e-6)
    structure_error(side, "the hip yaw-pitch axis is parallel to the roll or pitch axis");

  const Eigen::Vector3d thigh = knee.torso_p_anchor_m - leg.torso_p_hip_m;
  const Eigen::Vector3d shank = ankle_pitch.torso_p_anchor_m - knee.torso_p_anchor_m;
  const Eigen::Vector3d ankle_to_roll = ankle_roll.torso_p_anchor_m - ankle_pitch.torso_p_anchor_m;
  expect_in_pitch_plane(side, "hip -> knee", thigh);
  expect_in_pitch_plane(side, "knee -> ankle pitch", shank);
  expect_in_pitch_plane(side, "ankle pitch -> ankle roll", ankle_to_roll);
  leg.thigh_xz_m = {thigh.x(), thigh.z()};
  leg.shank_xz_m = {shank.x(), shank.z()};
  if (leg.thigh_xz_m.norm() < 1e-6 || leg.shank_xz_m.norm() < 1e-6)
    structure_error(side, "a thigh or shank has zero length");
  leg.ankle_to_roll_m = {ankle_to_roll.x(), 0.0, ankle_to_roll.z()};
  leg.roll_to_sole_m = model.foot(side).torso_p_sole_m - ankle_roll.torso_p_anchor_m;

  for (std::size_t i = 0; i < 6; ++i) {
    leg.lower_rad[i] = model.hinge(j[i]).lower_rad;
    leg.upper_rad[i] = model.hinge(j[i]).upper_rad;
  }

  // Law of cosines: |thigh + Rot(q4) shank| = r  <=>  cos(q4 - alpha) = c(r), alpha = the knee
  // angle that aligns shank and thigh. The flexed branch q4 = alpha - acos(c) in [alpha - pi, alpha].
  leg.knee_straight_rad = wrap_angle(angle_of(leg.thigh_xz_m) - angle_of(leg.shank_xz_m));
  const double straightest = std::min(leg.upper_rad[3], leg.knee_straight_rad);
  const double most_flexed = std::max(leg.lower_rad[3], leg.knee_straight_rad - std::numbers::pi);
  if (straightest < most_flexed) structure_error(side, "the knee limits exclude the flexed branch");
  leg.reach_max_m = reach_at_knee(leg, straightest);
  leg.reach_min_m = reach_at_knee(leg, most_flexed);
  return leg;
}

LegIkResult solve_leg_ik(const LegIkModel& leg, const Eigen::Matrix3d& torso_R_foot,
                         const Eigen::Vector3d& torso_p_sole_m) {
  LegIkResult result;
  if (!torso_R_foot.allFinite() || !torso_p_sole_m.allFinite()) {
    result.status.invalid_input = true;
    for (std::size_t i = 0; i < 6; ++i)
      result.angles_rad[i] = result.unclamped_rad[i] = std::clamp(0.0, leg.lower_rad[i], leg.upper_rad[i]);
    return result;
  }
  const Eigen::Vector3d& hip = leg.torso_p_hip_m;

  // 1. The ankle roll axis u and the roll point R, from the target.
  const Eigen::Vector3d u = torso_R_foot.col(0);
  Eigen::Vector3d roll_point = torso_p_sole_m - torso_R_foot * leg.roll_to_sole_m;
  Eigen::Vector3d hip_to_roll = roll_point - hip;
  if (hip_to_roll.norm() < 1e-9) hip_to_roll = -1e-9 * torso_R_foot.col(2);  // R at H: any ray

  // 2. The pitch axis n, normal to u and to the leg plane; sign: ankle roll within +-90 deg.
  Eigen::Vector3d n = hip_to_roll.cross(u);
  const double n_norm = n.norm();
  if (n_norm < kDegenerate * std::max(1.0, hip_to_roll.norm())) {
    n = -torso_R_foot.col(1);  // the leg runs along the roll axis: ankle roll 0
  } else {
    n /= n_norm;
    if (n.dot(-torso_R_foot.col(1)) < 0.0) n = -n;
  }
  Eigen::Matrix3d torso_R_pitch;  // frame after the pitch joints (= torso at the zero pose)
  torso_R_pitch.col(0) = u;
  torso_R_pitch.col(1) = -n;
  torso_R_pitch.col(2) = u.cross(-n);
  const Eigen::Vector3d roll_to_ankle = -(torso_R_pitch * leg.ankle_to_roll_m);
  Eigen::Vector3d hip_to_ankle = hip_to_roll + roll_to_ankle;

  // Reach: move R along the ray H -> R until |A - H| is in [r_min, r_max]:
  // |lambda w + e| = r  with w = R - H, e = A - R  (e does not change, since n and P do not).
  const double reach = hip_to_ankle.norm();
  const double reach_clamped = std::clamp(reach, leg.reach_min_m, leg.reach_max_m);
  if (reach_clamped != reach) {
    result.status.reach_clamped = true;
    const Eigen::Vector3d& w = hip_to_roll;
    const Eigen::Vector3d& e = roll_to_ankle;
    const double ww = w.squaredNorm();
    const double we = w.dot(e);
    const double disc = std::max(0.0, we * we - ww * (e.squaredNorm() - reach_clamped * reach_clamped));
    const double lambda = std::max(0.0, (-we + std::sqrt(disc)) / ww);
    hip_to_roll = lambda * w;
    roll_point = hip + hip_to_roll;
    hip_to_ankle = hip_to_roll + e;
  }

  // 3. Hip yaw-pitch q1 and hip roll q2: Rot(a1, q1) Rot(x, q2) (-y) = n. With phi = -q1,
  // n' = Rot(a1, phi) n must have n'.x = 0: A cos(phi) + B sin(phi) + C = 0 (Rodrigues).
  const Eigen::Vector3d& a1 = leg.hip_yaw_pitch_axis;
  const double a1n = a1.dot(n);
  const double ca = n.x() - a1.x() * a1n;
  const double cb = a1.cross(n).x();
  const double cc = a1.x() * a1n;
  const double rho = std::hypot(ca, cb);
  double q1 = 0.0;
  if (rho > kDegenerate) {
    const double gamma = std::atan2(cb, ca);
    const double delta = std::acos(std::clamp(-cc / rho, -1.0, 1.0));
    double best_y = 2.0;
    for (const double phi : {gamma + delta, gamma - delta}) {
      const Eigen::Vector3d np = Eigen::AngleAxisd(phi, a1) * n;
      if (np.y() < best_y) {
        best_y = np.y();
        q1 = wrap_angle(-phi);
      }
    }
  }
  const Eigen::Matrix3d torso_R_yaw = Eigen::AngleAxisd(q1, a1).toRotationMatrix();
  const Eigen::Vector3d n_yaw = torso_R_yaw.transpose() * n;
  const double q2 = std::atan2(-n_yaw.z(), -n_yaw.y());
  const Eigen::Matrix3d torso_R_roll = torso_R_yaw * Eigen::AngleAxisd(q2, Eigen::Vector3d::UnitX());

  // 4. Planar two-link arm in the hip frame: hip pitch q3 and knee q4 place A; the total pitch
  // sigma = q3 + q4 + q5 comes from P.
  const Eigen::Vector3d d3 = torso_R_roll.transpose() * hip_to_ankle;
  const Eigen::Vector2d d(d3.x(), d3.z());
  const double lt = leg.thigh_xz_m.norm();
  const double ls = leg.shank_xz_m.norm();
  const double r = d.norm();
  const double cos_bend = std::clamp((r * r - lt * lt - ls * ls) / (2.0 * lt * ls), -1.0, 1.0);
  const double q4 = leg.knee_straight_rad - std::acos(cos_bend);
  const Eigen::Vector2d v = leg.thigh_xz_m + rotate_xz(q4, leg.shank_xz_m);
  const double q3 = wrap_angle(angle_of(d) - angle_of(v));
  const Eigen::Matrix3d roll_R_pitch = torso_R_roll.transpose() * torso_R_pitch;  // Rot(-y, sigma)
  const double sigma = std::atan2(roll_R_pitch(2, 0), roll_R_pitch(0, 0));
  const double q5 = wrap_angle(sigma - q3 - q4);

  // 5. Ankle roll: P^T torso_R_foot = Rot(x, q6).
  const Eigen::Matrix3d pitch_R_foot = torso_R_pitch.transpose() * torso_R_foot;
  const double q6 = std::atan2(pitch_R_foot(2, 1), pitch_R_foot(1, 1));

  const LegAngles exact{q1, q2, q3, wrap_angle(q4), q5, q6};
  for (std::size_t i = 0; i < 6; ++i) {
    const double a = std::isfinite(exact[i]) ? exact[i] : 0.0;
    result.unclamped_rad[i] = a;
    result.angles_rad[i] = std::clamp(a, leg.lower_rad[i], leg.upper_rad[i]);
    // A clamp by less than 1e-12 rad is rounding of a target exactly on a limit, not a violation.
    if (std::abs(result.angles_rad[i] - a) > 1e-12 || !std::isfinite(exact[i]))
      result.status.limit_clamped = true;
  }
  return result;
}

void write_leg_angles(Side side, const LegAngles& angles_rad, JointArray<double>& joints_rad) {
  const auto j = leg_joints(side);
  for (std::size_t i = 0; i < 6; ++i) joints_rad[strider::index(j[i])] = angles_rad[i];
}

}  // namespace strider::robot
