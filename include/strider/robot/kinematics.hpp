#pragma once
// Forward kinematics of the NAO: every body's pose in the torso frame from the joint angles, the
// whole-body centre of mass, the joints' current anchors and axes, and the two foot frames.
//
// Frames as in robot_model.hpp: the torso frame is Strider's robot frame (x forward, y left,
// z up) at the torso centre; each body's frame is, at the zero pose, the torso frame moved to the
// body centre, and it moves with the body. A hinge turns its child about its axis through its
// anchor by the joint angle (ODE's sign: + is right-handed about the axis).
//
// Recursion (bodies in BodyId order, parents first; a = parent, b = child, j = the joint):
//   torso_R_b = torso_R_a * Rot(axis_j, q_j)           (axis_j in a's frame = its zero-pose value)
//   torso_p_b = torso_p_a + torso_R_a * a_p_anchor_j + torso_R_b * anchor_p_b
// with the constant offsets a_p_anchor_j = anchor - p_a and anchor_p_b = p_b - anchor taken from
// the zero pose. Everything is fixed-size; forward_kinematics() does not allocate.

#include "strider/common/joints.hpp"
#include "strider/robot/robot_model.hpp"

#include <Eigen/Core>

#include <array>
#include <cstddef>

namespace strider::robot {

// Constants of the kinematic tree, built once from a RobotModel (fixed-size copy).
struct KinematicModel {
  struct Link {                       // the link from a body's parent to the body
    BodyId parent = BodyId::Torso;
    JointId joint = JointId::HeadYaw;
    Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();   // unit, parent frame
    Eigen::Vector3d parent_p_anchor_m = Eigen::Vector3d::Zero();  // anchor in the parent frame
    Eigen::Vector3d anchor_p_body_m = Eigen::Vector3d::Zero();    // body centre from the anchor
  };
  int robot_type = 0;
  std::size_t body_count = 0;         // 23, or 25 with toes
  std::array<Link, kBodyCount> links{};              // links[index(b)]; links[0] (torso) unused
  std::array<double, kBodyCount> mass_kg{};
  double total_mass_kg = 0.0;
  std::array<Eigen::Vector3d, 2> foot_p_sole_m{{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()}};  // by Side (0 left, 1 right), foot frame
};

KinematicModel make_kinematic_model(const RobotModel& model);

struct BodyPose {
  Eigen::Matrix3d torso_R_body = Eigen::Matrix3d::Identity();
  Eigen::Vector3d torso_p_body_m = Eigen::Vector3d::Zero();
};

// The result of forward_kinematics(), and its preallocated workspace: create once, reuse every
// cycle. Entries of bodies/joints the robot type lacks (the toes of types 0-3) are left as they
// were.
struct FkResult {
  FkResult() {
    torso_p_anchor_m.fill(Eigen::Vector3d::Zero());
    torso_axis.fill(Eigen::Vector3d::Zero());
  }
  std::array<BodyPose, kBodyCount> bodies{};          // by BodyId; bodies[Torso] = identity
  JointArray<Eigen::Vector3d> torso_p_anchor_m;       // each hinge's anchor, current pose
  JointArray<Eigen::Vector3d> torso_axis;             // each hinge's unit axis, current pose
  Eigen::Vector3d torso_p_com_m = Eigen::Vector3d::Zero();  // whole-body centre of mass
  // Foot frames (by Side: 0 left, 1 right): origin at the sole point (centre of the foot box's
  // bottom face), axes the foot body's.
  std::array<BodyPose, 2> torso_T_sole{};

  const BodyPose& body(BodyId b) const { return bodies[index(b)]; }
  const BodyPose& sole(Side s) const { return torso_T_sole[s == Side::Left ? 0 : 1]; }
};

// Forward kinematics at the joint angles q_rad (toe angles are ignored for types 0-3).
// No allocation; about 24 rotations.
void forward_kinematics(const KinematicModel& model, const JointArray<double>& q_rad, FkResult& out);

// Rodrigues' formula: rotation by angle_rad about the unit axis.
Eigen::Matrix3d axis_angle_rotation(const Eigen::Vector3d& unit_axis, double angle_rad);

}  // namespace strider::robot
