#pragma once
// The simulated NAO (rcssserver3d 0.7.3, robot types 0-4) as plain, constant data: bodies,
// hinges, colliders, sensors and the per-type parameters. Built once at start-up by
// load_robot_model() from config/robots/nao.yaml; read by the embedded simulator (to build the
// robot exactly as the server does) and by the kinematics (robot/kinematics.hpp).
//
// FRAMES AND REFERENCE POINTS (every number in this header)
// - All vectors are in Strider's robot frame: x forward, y left, z up (common/frames.hpp).
//   SimSpark's model files (rsg) use the body frame x right, y forward, z up. The YAML is
//   written in the robot frame; the rsg check test (tests/robot/test_rsg_check.cpp) converts the
//   rsg's numbers with strider::from_simspark_body and compares every one. Box sizes are
//   converted the same way (a SimSpark box 0.08 x 0.16 x 0.02 (x right, y forward) is 0.16 long
//   in x, 0.08 wide in y here).
// - "Torso frame" = the torso body's frame: origin at the torso box centre (= the torso's centre
//   of mass), axes the robot frame's.
// - Zero pose = every joint angle 0. At the zero pose every body of the NAO is unrotated
//   relative to the torso (the server creates all bodies axis-aligned), so a body's own frame is
//   the torso frame translated to the body centre. Body frames follow their body when joints move
//   (robot/kinematics.hpp gives torso_R_body, torso_p_body).
// - Body::torso_p_body_m: the body centre (= its centre of mass, uniform density) in the torso
//   frame at the zero pose. In the rsg every body is a Transform whose setLocalPos is
//   "parent body position + <Child>Rel<Parent> offset"; the YAML keeps those offsets
//   (offset_from_parent_m) and the loader sums them down the tree from the torso at 0.
// - Hinge::torso_p_anchor_m: the hinge anchor in the torso frame at the zero pose. The rsg's
//   setAnchor is relative to the body the HingeJoint node sits in, which is ODE's body1 =
//   the CHILD body (e.g. the knee lj4 sits in the shank: anchor (0, -0.01, 0.045) from the shank
//   centre). The YAML keeps that child-relative anchor (anchor_from_child_m); the loader adds the
//   child's torso-frame position.
// - Hinge::axis: unit vector in the torso frame at the zero pose (= in the parent's and the
//   child's body frames, which coincide at the zero pose). ODE normalises the rsg's axis
//   (the hip yaw-pitch's (-0.7071, 0, +-0.7071)); so does the loader. The hinge angle is ODE's:
//   a positive angle rotates the CHILD about +axis relative to the parent (right-hand rule).
//
// SIGN CONVENTIONS that follow from the axes (asserted by tests/robot): hip pitch + moves the
// thigh forward, knee - flexes, ankle pitch + lifts the toes, shoulder pitch + raises the arm,
// positive hip roll on either leg moves the foot to the robot's left (with the feet fixed: the
// torso shifts to the robot's right). The roll- and yaw-type joints (hip roll, ankle roll,
// shoulder roll, elbow yaw, elbow roll) have the same axis on both sides, so their left/right
// mirror image has the opposite sign (as has head yaw in a mirrored pose); pitch joints and the
// hip yaw-pitch (axis (0, 0.7071, -+0.7071) left/right) mirror with the same sign.
//
// Sensor frames: GYR, ACC (torso) and FRP (foot/toe) are reported by the server in SimSpark's
// body frame of that body (FRP: contact point relative to the body centre); the protocol stage
// converts them. The sole point of each foot (centre of the bottom face of the foot box) and
// the foot frame (origin at the sole point, axes the foot body's) are given by Foot below.

#include "strider/common/joints.hpp"

#include <Eigen/Core>

#include <array>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace strider::robot {

// ---- Bodies -------------------------------------------------------------------------------
// One body per hinge plus the torso: the body of joint j is its child, BodyId(index(j) + 1), so
// a parent always comes before its children (the order is a topological order of the tree).
enum class BodyId : std::uint8_t {
  Torso,
  Neck, Head,                                   // children of HeadYaw, HeadPitch
  LShoulder, LUpperArm, LElbow, LLowerArm,      // children of LShoulderPitch .. LElbowRoll
  RShoulder, RUpperArm, RElbow, RLowerArm,
  LHip1, LHip2, LThigh, LShank, LAnkle, LFoot,  // children of LHipYawPitch .. LAnkleRoll
  RHip1, RHip2, RThigh, RShank, RAnkle, RFoot,
  LToe, RToe,                                   // robot type 4 only
};

inline constexpr std::size_t kBodyCount = 25;         // every type's bodies (type 4)
inline constexpr std::size_t kBodyCountNoToes = 23;   // types 0-3

constexpr std::size_t index(BodyId b) { return static_cast<std::size_t>(b); }
constexpr BodyId body_at(std::size_t i) { return static_cast<BodyId>(i); }

// The rsg's Transform names of the bodies (the torso is the AgentAspect "body"), by BodyId.
inline constexpr std::array<std::string_view, kBodyCount> kBodyNames{
    "body",      "neck",      "head",
    "lshoulder", "lupperarm", "lelbow", "llowerarm",
    "rshoulder", "rupperarm", "relbow", "rlowerarm",
    "lhip1",     "lhip2",     "lthigh", "lshank", "lankle", "lfoot",
    "rhip1",     "rhip2",     "rthigh", "rshank", "rankle", "rfoot",
    "ltoe",      "rtoe",
};
constexpr std::string_view name_of(BodyId b) { return kBodyNames[index(b)]; }
constexpr std::optional<BodyId> body_from_name(std::string_view body_name) {
  for (std::size_t i = 0; i < kBodyCount; ++i)
    if (kBodyNames[i] == body_name) return body_at(i);
  return std::nullopt;
}
// The body a joint moves (the hinge's child, ODE body1).
constexpr BodyId child_body(JointId j) { return body_at(strider::index(j) + 1); }
// The joint that connects a body to its parent; none for the torso.
constexpr std::optional<JointId> parent_joint(BodyId b) {
  if (b == BodyId::Torso) return std::nullopt;
  return joint_at(index(b) - 1);
}
constexpr std::size_t body_count_for_type(int robot_type) {
  return robot_type == 4 ? kBodyCount : kBodyCountNoToes;
}

// Shapes. Sizes in metres; a box's size is its full edge lengths along the body's x, y, z
// (robot frame); a capsule's axis is the body's z (ODE direction 3), length_m its cylinder part.
struct BoxShape {
  Eigen::Vector3d size_m;
};
struct SphereShape {
  double radius_m;
};
struct CapsuleShape {
  double radius_m;
  double length_m;
};
using Shape = std::variant<BoxShape, SphereShape, CapsuleShape>;

struct Body {
  BodyId id;
  std::string name;                  // the rsg's Transform name: "body" (torso), "lthigh", ...
  std::optional<BodyId> parent;      // none for the torso
  Eigen::Vector3d torso_p_body_m;    // body centre, torso frame, zero pose
  Eigen::Vector3d offset_from_parent_m;  // torso_p_body_m - parent's torso_p_body_m (rsg offset)
  double mass_kg;
  // The shape that sets the mass distribution: uniform density, exactly as the server's
  // setBoxTotal / setSphereTotal / setCapsuleTotal (ODE's dMassSet<Shape>Total). NOT the
  // collider (the small spheres have no collider; see Collider).
  Shape mass_shape;
  // Principal moments of inertia about the body centre, along the body's x, y, z (robot
  // frame), from mass_shape (ODE's formulas; products of inertia are 0).
  Eigen::Vector3d inertia_diag_kg_m2;
  double linear_drag;    // DragController: force  -linear_drag * v  each step
  double angular_drag;   // DragController: torque -angular_drag * w each step
};

// ---- Hinges -------------------------------------------------------------------------------
// ODE hinge parameters as hingejoint.rsg sets them (parameter group 0 of the joint).
struct HingeDynamics {
  double max_motor_force_n_m;  // setMaxMotorForce (dParamFMax)
  double cfm;                  // setCFM (dParamCFM)
  double stop_cfm;             // setStopCFM (dParamStopCFM)
  double stop_erp;             // setStopERP (dParamStopERP)
  double fudge_factor;         // setFudgeFactor (dParamFudgeFactor)
  double bounce;               // setBounce (dParamBounce)
};

struct Hinge {
  JointId id;                      // names(id) gives the HJ perceptor / effector names
  BodyId parent;                   // ODE body2
  BodyId child;                    // ODE body1 (== child_body(id))
  Eigen::Vector3d torso_p_anchor_m;    // anchor, torso frame, zero pose
  Eigen::Vector3d anchor_from_child_m; // anchor relative to the child's centre (the rsg value)
  Eigen::Vector3d axis;            // unit, torso frame, zero pose; + angle rotates child about it
  double lower_rad;                // setLowStopDeg
  double upper_rad;                // setHighStopDeg
  double max_speed_rad_s;          // setJointMaxSpeed1: |commanded speed| is clamped to this
  HingeDynamics dynamics;
};

// ---- Colliders ----------------------------------------------------------------------------
// The contact handler node under a collider and the surface it asks for (the server mixes it with
// the other geom's surface: the mean where both set a value, else the one that is set).
enum class ContactHandlerKind : std::uint8_t {
  ContactJoint,    // ContactJointHandler (+ AgentCollisionHandler "handler")
  TouchPerceptor,  // TouchPerceptorHandler: feeds the FRP of its body (feet, toes)
};
struct ContactSurface {
  bool bounce_mode;
  double bounce_value;
  double min_bounce_vel_m_s;
  bool soft_erp_mode;
  double soft_erp;
  bool soft_cfm_mode;
  double soft_cfm;
  bool slip_mode;
  double slip;
};

struct Collider {
  std::string name;                  // rsg setName, e.g. "TorsoCollider"; "" when unnamed
  BodyId body;                       // centred on the body, axes the body's
  Shape shape;
  ContactHandlerKind handler;
  bool agent_collision_handler;      // an AgentCollisionHandler sits beside the handler
  ContactSurface surface;
  std::vector<std::string> not_collide_with;   // addNotCollideWithColliderName (collider names)
  // addSCFreezeJointEffName: the joints frozen (1 s) when this collider overlaps another box of
  // the same robot while the game runs.
  std::vector<JointId> self_collision_freeze;
};

// ---- Sensors ------------------------------------------------------------------------------
struct ImuSensors {
  BodyId body;                 // torso
  std::string gyro_name;       // "torso": (GYR (n torso) ...)
  std::string accelerometer_name;  // "torso": (ACC (n torso) ...)
};
struct ForceSensor {           // ForceResistancePerceptor
  std::string name;            // "lf", "rf", "lf1", "rf1"
  BodyId body;                 // LFoot, RFoot, LToe, RToe
};
struct Camera {                // RestrictedVisionPerceptor, at the head centre
  BodyId body;
  double view_cone_horizontal_deg;
  double view_cone_vertical_deg;
  int interval_cycles;         // a See every interval_cycles cycles
};
struct Sensors {
  ImuSensors imu;
  std::vector<ForceSensor> force;   // 2 (types 0-3) or 4 (type 4)
  Camera camera;
};

// Sole of one foot: the bottom face of the foot box, for type 4 together with the toe box's (the
// toe held straight). The foot frame has its origin at the sole point, the sole's centre, and the
// foot body's axes.
struct Foot {
  BodyId body;                       // LFoot / RFoot
  Eigen::Vector3d foot_p_sole_m;     // sole point in the foot body frame: (x, 0, -size_z / 2)
  Eigen::Vector3d torso_p_sole_m;    // sole point, torso frame, zero pose
  Eigen::Vector2d sole_size_m;       // sole length (x) and width (y)
};

// ---- Per-type parameters (the columns of the server's robot type table) --------------------
// Named for the robot frame: "lateral" is |y| (the rsg's X), "forward" is x (the rsg's Y).
struct RobotTypeParameters {
  int type;                              // 0..4
  double hip1_rel_torso_lateral_m;       // Hip1RelTorso_X (|y| of the hips from the torso)
  double hip1_rel_torso_z_m;             // Hip1RelTorso_Z
  double thigh_rel_hip2_z_m;             // ThighRelHip2_Z
  double ankle_rel_shank_z_m;            // AnkleRelShank_Z
  double elbow_rel_upperarm_forward_m;   // ElbowRelUpperArm_Y
  double ankle_pitch_max_speed_rad_s;    // lj5_max_abs_speed
  double ankle_roll_max_speed_rad_s;     // lj6_max_abs_speed
  std::optional<double> toe_length_m;    // ToeLength; present iff the type has toes (UseToe)
};

struct RobotModel {
  RobotTypeParameters type;
  std::vector<Body> bodies;        // indexed by BodyId: bodies[index(b)].id == b
  std::vector<Hinge> hinges;       // indexed by JointId: hinges[index(j)].id == j
  std::vector<Collider> colliders;   // in the YAML's order; look them up by body
  Sensors sensors;
  std::array<Foot, 2> feet;        // indexed by Side: feet[0] left, feet[1] right
  // The order in which the server creates the bodies (the rsg's scene-graph order: torso, neck,
  // head, right arm, left arm, right leg, left leg, each toe after its foot); each body's hinge
  // and collider are created with it. ODE steps bodies and joints in creation order, so a
  // faithful simulator creates them in this order too.
  std::vector<BodyId> creation_order;
  double total_mass_kg;            // sum of the bodies' masses

  std::size_t body_count() const { return bodies.size(); }
  std::size_t joint_count() const { return hinges.size(); }
  bool has_toes() const { return type.toe_length_m.has_value(); }
  bool has(BodyId b) const { return index(b) < bodies.size(); }
  bool has(JointId j) const { return strider::index(j) < hinges.size(); }
  const Body& body(BodyId b) const { return bodies.at(index(b)); }
  const Hinge& hinge(JointId j) const { return hinges.at(strider::index(j)); }
  const Foot& foot(Side s) const { return feet[s == Side::Left ? 0 : 1]; }
};

// ---- Loading ------------------------------------------------------------------------------
// Thrown by load_robot_model: the message names the file and the key path
// ("config/robots/nao.yaml: bodies.lthigh.mass_kg: expected a number, got 'abc'").
class RobotModelError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Composes the model of robot type robot_type (0..4) from the YAML description at path (base
// description + that type's differences). Throws RobotModelError on any missing, unknown or
// malformed key, an unknown body or joint, or a type outside 0..4.
RobotModel load_robot_model(const std::filesystem::path& path, int robot_type);

// ODE's uniform-density inertia (dMassSet<Shape>Total) about the centre, principal axes.
Eigen::Vector3d uniform_inertia_diag(const Shape& shape, double mass_kg);

}  // namespace strider::robot
