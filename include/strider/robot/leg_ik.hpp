#pragma once
// Closed-form inverse kinematics of one SimSpark NAO leg: the sole pose in the torso frame ->
// the six joint angles (hip yaw-pitch, hip roll, hip pitch, knee, ankle pitch, ankle roll).
//
// Frames (robot_model.hpp): torso frame = Strider robot frame at the torso centre (x forward,
// y left, z up). The target is the FOOT FRAME of robot_model.hpp's Foot: origin at the sole point
// (centre of the bottom face of the foot box), axes the foot body's. At the zero pose the foot
// frame is the torso frame translated to the sole point.
//
// Structure used (make_leg_ik_model checks it on the model and throws if it does not hold):
//  - the hip yaw-pitch (inclined axis a1, SimSpark's (-0.7071, 0, +-0.7071) -> (0, 0.7071,
//    +-0.7071) here), hip roll (x) and hip pitch (-y) axes meet in one point, the hip centre H;
//  - hip pitch, knee and ankle pitch are parallel (-y at the zero pose) and the links between
//    them (hip -> knee -> ankle pitch -> ankle roll axis) lie in the plane normal to them;
//  - the ankle roll axis (x at the zero pose) is perpendicular to the pitch axes but does NOT
//    pass through the ankle pitch axis: it lies 5 mm below it (rsg: anchor (0, -0.03, 0.035)
//    from the foot centre vs. the ankle centre (0, 0.03, -0.04) above it). The solution below is
//    exact for that offset.
// The two hip yaw-pitch joints are separate hinges in SimSpark, so each leg is solved alone.
//
// Solution (all closed form, no iteration):
//  1. The ankle roll axis is the foot's x axis u and passes through the roll point R (fixed in
//     the foot frame), both known from the target.
//  2. The pitch axis n (torso frame) is normal to both u and R - H (the leg lies in the plane
//     through H normal to n): n = (R - H) x u / |(R - H) x u|. That fixes the frame P after
//     the pitch joints (P x = u, P y = -n), hence the ankle pitch point A = R - P * (R0 - A0).
//  3. Hip yaw-pitch q1 and hip roll q2 turn the zero-pose pitch axis -y into n: the condition
//     (Rot(a1, -q1) n).x = 0 is a cos/sin equation in q1 (two roots; the one with |q2| < 90 deg
//     is kept), then q2 = atan2(-n'.z, -n'.y).
//  4. In the hip frame after q1, q2, hip pitch and knee form a planar two-link arm to A: the knee
//     from the law of cosines (the flexed branch, knee <= its straight angle), the hip pitch
//     from the direction of A, the ankle pitch from the total pitch of P.
//  5. The ankle roll from P^T * foot orientation = Rot(x, q6).
//
// Unreachable targets and joint limits (status flags; the angles are always finite and within
// the limits):
//  - reach_clamped: |A - H| is outside the knee's range [r_min, r_max] (r_max: the knee at its
//    straightest allowed angle, r_min: the knee at its flexion limit). Then the roll point R is
//    moved along the ray from H through the requested R until |A - H| is exactly r_min or r_max,
//    with the foot orientation kept. The returned pose therefore has the requested orientation,
//    its roll point on the ray H -> R_target, and is the closest such pose to the target.
//  - limit_clamped: an angle of the exact solution is outside its joint limits; each angle is
//    clamped to its range (the nearest point of the joint-limit box to the exact solution).
//  - invalid_input: a non-finite target; the zero pose is returned.
// Nothing allocates; the solve is a few dozen trigonometric calls.

#include "strider/common/joints.hpp"
#include "strider/robot/robot_model.hpp"

#include <Eigen/Core>

#include <array>

namespace strider::robot {

// Leg joint angles in leg_joints(side) order: hip yaw-pitch, hip roll, hip pitch, knee,
// ankle pitch, ankle roll.
using LegAngles = std::array<double, 6>;

// Constants of one leg for the IK, built once from the robot model.
struct LegIkModel {
  Side side = Side::Left;
  Eigen::Vector3d torso_p_hip_m = Eigen::Vector3d::Zero();  // H: the three hip axes meet here
  Eigen::Vector3d hip_yaw_pitch_axis = Eigen::Vector3d::UnitZ();  // a1, unit, torso frame
  // Planar links in the pitch plane, (x, z) at the zero pose (the y components are 0):
  Eigen::Vector2d thigh_xz_m = Eigen::Vector2d::Zero();   // H -> knee axis point
  Eigen::Vector2d shank_xz_m = Eigen::Vector2d::Zero();   // knee -> ankle pitch axis point A
  Eigen::Vector3d ankle_to_roll_m = Eigen::Vector3d::Zero();  // A -> ankle roll axis point R (P frame)
  Eigen::Vector3d roll_to_sole_m = Eigen::Vector3d::Zero();   // R -> sole point (foot frame)
  LegAngles lower_rad{};  // joint limits
  LegAngles upper_rad{};
  double knee_straight_rad = 0.0;  // knee angle at which thigh and shank are aligned
  double reach_min_m = 0.0;        // |A - H| at the knee's flexion limit
  double reach_max_m = 0.0;        // |A - H| at the straightest allowed knee angle
};

// Builds the IK constants of one leg. Throws RobotModelError if the model lacks the structure
// listed above (tolerance 1e-9), naming the violated condition.
LegIkModel make_leg_ik_model(const RobotModel& model, Side side);

struct LegIkStatus {
  bool reach_clamped = false;
  bool limit_clamped = false;
  bool invalid_input = false;
  bool exact() const { return !reach_clamped && !limit_clamped && !invalid_input; }
};

struct LegIkResult {
  LegAngles angles_rad{};  // within the joint limits, always finite
  // The closed-form solution before the joint-limit clamp (for a reach-clamped target: of the
  // moved target). Equal to angles_rad unless status.limit_clamped; may lie outside the limits.
  LegAngles unclamped_rad{};
  LegIkStatus status;
};

// torso_R_foot, torso_p_sole_m: the target foot frame (orientation, sole point) in the torso frame.
LegIkResult solve_leg_ik(const LegIkModel& leg, const Eigen::Matrix3d& torso_R_foot,
                         const Eigen::Vector3d& torso_p_sole_m);

// Writes a leg's angles into a whole-body joint array at leg_joints(side).
void write_leg_angles(Side side, const LegAngles& angles_rad, JointArray<double>& joints_rad);

}  // namespace strider::robot
