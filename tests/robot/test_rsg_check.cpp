// Checks every number of config/robots/nao.yaml, as composed by load_robot_model for each robot
// type, against the server's own model files (../shared/simspark/rsg/, evaluated by
// rsg_scene.hpp), plus the cross-checks of FACTS.md (total mass, sole height, body table).
#include "rsg_scene.hpp"
#include "strider/common/frames.hpp"
#include "strider/common/units.hpp"
#include "strider/robot/robot_model.hpp"
#include "strider_test_paths.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <set>

namespace strider::robot {
namespace {

namespace rsg = strider::testing::rsg;
constexpr double kTol = 1e-9;

std::filesystem::path yaml_path() { return strider::testing::source_dir() / "config/robots/nao.yaml"; }

rsg::Environment environment() {
  rsg::Environment env;
  env.rsg_dir = strider::testing::simspark_dir() / "rsg";
  env.types = rsg::read_type_table(env.rsg_dir / "robot_types.csv");
  // robot_types.csv spells the two speed columns with their unit; the rsg looks them up as
  // NaoType[t]['lj5_max_abs_speed'] (the server's type table's own keys).
  for (auto& [type, row] : env.types) {
    for (const char* key : {"lj5_max_abs_speed", "lj6_max_abs_speed"}) {
      const auto it = row.find(std::string(key) + "_rad_s");
      if (it == row.end()) throw std::runtime_error(std::string("robot_types.csv lacks ") + key + "_rad_s");
      row[key] = it->second;
    }
  }
  env.constants["Nao.UseTexture"] = "false";
  return env;
}

Eigen::Vector3d vec(const rsg::Node& n, std::string_view method, std::size_t first = 0) {
  return {n.number(method, first), n.number(method, first + 1), n.number(method, first + 2)};
}

// SimSpark body-frame vector -> robot frame; sizes are lengths, so without signs.
Eigen::Vector3d robot_vec(const Eigen::Vector3d& v) { return from_simspark_body(v); }
Eigen::Vector3d robot_size(const Eigen::Vector3d& v) { return from_simspark_body(v).cwiseAbs(); }

void expect_vec_near(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const std::string& what) {
  EXPECT_LT((a - b).norm(), kTol) << what << ": yaml (" << a.transpose() << ") vs rsg ("
                                  << b.transpose() << ")";
}

// The shape of a RigidBody from its set*Total call.
Shape rigid_body_shape(const rsg::Node& rb, double& mass_kg) {
  if (rb.has_call("setBoxTotal")) {
    mass_kg = rb.number("setBoxTotal", 0);
    return BoxShape{robot_size(vec(rb, "setBoxTotal", 1))};
  }
  if (rb.has_call("setSphereTotal")) {
    mass_kg = rb.number("setSphereTotal", 0);
    return SphereShape{rb.number("setSphereTotal", 1)};
  }
  mass_kg = rb.number("setCapsuleTotal", 0);
  return CapsuleShape{rb.number("setCapsuleTotal", 1), rb.number("setCapsuleTotal", 2)};
}

Shape collider_shape(const rsg::Node& c) {
  if (c.type == "BoxCollider") return BoxShape{robot_size(vec(c, "setBoxLengths"))};
  if (c.type == "SphereCollider") return SphereShape{c.number("setRadius", 0)};
  return CapsuleShape{c.number("setParams", 0), c.number("setParams", 1)};
}

void expect_shape_eq(const Shape& yaml, const Shape& ref, const std::string& what) {
  ASSERT_EQ(yaml.index(), ref.index()) << what << ": shape kind";
  if (const auto* b = std::get_if<BoxShape>(&yaml)) {
    expect_vec_near(b->size_m, std::get<BoxShape>(ref).size_m, what + " box size");
  } else if (const auto* s = std::get_if<SphereShape>(&yaml)) {
    EXPECT_NEAR(s->radius_m, std::get<SphereShape>(ref).radius_m, kTol) << what << " radius";
  } else {
    const auto& c = std::get<CapsuleShape>(yaml);
    EXPECT_NEAR(c.radius_m, std::get<CapsuleShape>(ref).radius_m, kTol) << what << " radius";
    EXPECT_NEAR(c.length_m, std::get<CapsuleShape>(ref).length_m, kTol) << what << " length";
  }
}

const rsg::Node& space_of(const rsg::Node& root) {
  std::vector<const rsg::Node*> spaces;
  root.collect("Space", spaces);
  if (spaces.size() != 1) throw std::runtime_error("expected one Space");
  return *spaces.front();
}

// The Transform (or AgentAspect) holding a node (walks up).
const rsg::Node& container_of(const rsg::Node& n) {
  const rsg::Node* p = n.parent;
  while (p && p->type != "Transform" && p->type != "AgentAspect") p = p->parent;
  if (!p) throw std::runtime_error("node without a Transform");
  return *p;
}

class RsgCheck : public ::testing::TestWithParam<int> {
 protected:
  void SetUp() override {
    env_ = environment();
    scene_ = rsg::load_scene(env_, "nao_hetero.rsg", {std::to_string(GetParam())});
    model_ = load_robot_model(yaml_path(), GetParam());
  }
  rsg::Environment env_;
  std::unique_ptr<rsg::Node> scene_;
  RobotModel model_;
};

TEST_P(RsgCheck, TypeParametersMatchTheTypeTable) {
  const auto& row = env_.types.at(GetParam());
  const auto num = [&](const char* k) { return rsg::to_number(row.at(k)); };
  const RobotTypeParameters& p = model_.type;
  EXPECT_EQ(p.type, GetParam());
  EXPECT_NEAR(p.hip1_rel_torso_lateral_m, num("Hip1RelTorso_X"), kTol);
  EXPECT_NEAR(p.hip1_rel_torso_z_m, num("Hip1RelTorso_Z"), kTol);
  EXPECT_NEAR(p.thigh_rel_hip2_z_m, num("ThighRelHip2_Z"), kTol);
  EXPECT_NEAR(p.ankle_rel_shank_z_m, num("AnkleRelShank_Z"), kTol);
  EXPECT_NEAR(p.elbow_rel_upperarm_forward_m, num("ElbowRelUpperArm_Y"), kTol);
  EXPECT_NEAR(p.ankle_pitch_max_speed_rad_s, num("lj5_max_abs_speed_rad_s"), kTol);
  EXPECT_NEAR(p.ankle_roll_max_speed_rad_s, num("lj6_max_abs_speed_rad_s"), kTol);
  const bool use_toe = row.at("UseToe") == "true";
  ASSERT_EQ(p.toe_length_m.has_value(), use_toe);
  EXPECT_EQ(model_.has_toes(), use_toe);
  if (use_toe) {
    EXPECT_NEAR(*p.toe_length_m, num("ToeLength"), kTol);
  }
}

TEST_P(RsgCheck, BodiesMatchTheModelFiles) {
  const rsg::Node& space = space_of(*scene_);
  const rsg::Node& torso = space.resolve("body");
  const Eigen::Vector3d torso_pos = vec(torso, "setLocalPos");
  std::set<BodyId> seen;
  double rsg_total = 0.0;
  for (const auto& child : space.children) {
    const auto bodies = child->children_of("RigidBody");
    if (bodies.empty()) continue;
    ASSERT_EQ(bodies.size(), 1u) << child->name;
    const auto id = body_from_name(child->name);
    ASSERT_TRUE(id.has_value()) << "rsg body '" << child->name << "' unknown to BodyId";
    ASSERT_TRUE(model_.has(*id)) << "rsg body '" << child->name << "' missing from the model";
    seen.insert(*id);
    const Body& b = model_.body(*id);
    const std::string what = "type " + std::to_string(GetParam()) + " body " + child->name;
    EXPECT_EQ(b.id, *id);
    EXPECT_EQ(b.name, child->name);
    expect_vec_near(b.torso_p_body_m, robot_vec(vec(*child, "setLocalPos") - torso_pos), what + " position");
    double mass = 0.0;
    expect_shape_eq(b.mass_shape, rigid_body_shape(*bodies[0], mass), what + " mass shape");
    EXPECT_NEAR(b.mass_kg, mass, kTol) << what << " mass";
    rsg_total += mass;
    const auto drag = bodies[0]->children_of("DragController");
    ASSERT_EQ(drag.size(), 1u) << what;
    EXPECT_NEAR(b.linear_drag, drag[0]->number("setLinearDrag", 0), kTol) << what;
    EXPECT_NEAR(b.angular_drag, drag[0]->number("setAngularDrag", 0), kTol) << what;
    EXPECT_EQ(b.inertia_diag_kg_m2, uniform_inertia_diag(b.mass_shape, b.mass_kg)) << what;
  }
  EXPECT_EQ(seen.size(), model_.body_count());
  EXPECT_NEAR(rsg_total, 4.6071, 1e-9);
  EXPECT_NEAR(model_.total_mass_kg, 4.6071, 1e-9);
}

TEST_P(RsgCheck, HingesMatchTheModelFiles) {
  std::vector<const rsg::Node*> joints;
  scene_->collect("HingeJoint", joints);
  ASSERT_EQ(joints.size(), model_.joint_count());
  std::set<JointId> seen;
  for (const rsg::Node* j : joints) {
    const auto per = j->children_of("HingePerceptor");
    const auto eff = j->children_of("HingeEffector");
    ASSERT_EQ(per.size(), 1u);
    ASSERT_EQ(eff.size(), 1u);
    const auto id = joint_from_perceptor(per[0]->name);
    ASSERT_TRUE(id.has_value()) << per[0]->name;
    ASSERT_TRUE(model_.has(*id)) << per[0]->name;
    seen.insert(*id);
    const Hinge& h = model_.hinge(*id);
    const std::string what = "type " + std::to_string(GetParam()) + " hinge " + per[0]->name;
    EXPECT_EQ(h.id, *id);
    EXPECT_EQ(names(*id).effector, eff[0]->name) << what;
    // attach body1 body2: body1 is the child (the Transform the joint sits in).
    const rsg::Call& attach = j->call("attach");
    ASSERT_EQ(attach.args.size(), 2u);
    const rsg::Node& body1 = j->resolve(attach.args[0]);
    const rsg::Node& body2 = j->resolve(attach.args[1]);
    EXPECT_EQ(container_of(body1).name, name_of(h.child)) << what;
    EXPECT_EQ(container_of(body2).name, name_of(h.parent)) << what;
    EXPECT_EQ(&container_of(body1), &container_of(*j)) << what << ": joint not in its body1";
    EXPECT_EQ(h.child, child_body(*id)) << what;
    EXPECT_EQ(model_.body(h.child).parent, h.parent) << what;
    // Anchor relative to body1, and in the torso frame.
    const Eigen::Vector3d anchor = robot_vec(vec(*j, "setAnchor"));
    expect_vec_near(h.anchor_from_child_m, anchor, what + " anchor");
    expect_vec_near(h.torso_p_anchor_m, model_.body(h.child).torso_p_body_m + anchor, what + " torso anchor");
    expect_vec_near(h.axis, robot_vec(vec(*j, "setAxis")).normalized(), what + " axis");
    EXPECT_NEAR(h.lower_rad, deg_to_rad(j->number("setLowStopDeg", 1)), kTol) << what;
    EXPECT_NEAR(h.upper_rad, deg_to_rad(j->number("setHighStopDeg", 1)), kTol) << what;
    EXPECT_NEAR(h.max_speed_rad_s, j->number("setJointMaxSpeed1", 0), kTol) << what;
    EXPECT_NEAR(h.dynamics.max_motor_force_n_m, j->number("setMaxMotorForce", 1), kTol) << what;
    EXPECT_NEAR(h.dynamics.cfm, j->number("setCFM", 1), 1e-15) << what;
    EXPECT_NEAR(h.dynamics.stop_cfm, j->number("setStopCFM", 1), 1e-15) << what;
    EXPECT_NEAR(h.dynamics.stop_erp, j->number("setStopERP", 1), kTol) << what;
    EXPECT_NEAR(h.dynamics.fudge_factor, j->number("setFudgeFactor", 1), 1e-15) << what;
    EXPECT_NEAR(h.dynamics.bounce, j->number("setBounce", 1), kTol) << what;
    for (const char* m : {"setMaxMotorForce", "setCFM", "setStopCFM", "setStopERP",
                          "setFudgeFactor", "setBounce", "setLowStopDeg", "setHighStopDeg"})
      EXPECT_EQ(j->call(m).args.at(0), "0") << what << " " << m << " sets parameter group 0";
  }
  EXPECT_EQ(seen.size(), model_.joint_count());
}

TEST_P(RsgCheck, CollidersMatchTheModelFiles) {
  std::vector<const rsg::Node*> colliders;
  for (const char* type : {"BoxCollider", "SphereCollider", "CapsuleCollider"})
    scene_->collect(type, colliders);
  ASSERT_EQ(colliders.size(), model_.colliders.size());
  std::set<BodyId> seen;
  for (const rsg::Node* c : colliders) {
    const std::string body_name = container_of(*c).name;
    const auto body = body_from_name(body_name);
    ASSERT_TRUE(body.has_value()) << body_name;
    const auto it = std::find_if(model_.colliders.begin(), model_.colliders.end(),
                                 [&](const Collider& m) { return m.body == *body; });
    ASSERT_NE(it, model_.colliders.end()) << "no collider on " << body_name << " in the yaml";
    EXPECT_TRUE(seen.insert(*body).second) << "two colliders on " << body_name;
    const Collider& m = *it;
    const std::string what = "type " + std::to_string(GetParam()) + " collider on " + body_name;
    EXPECT_EQ(m.name, c->name) << what;
    expect_shape_eq(m.shape, collider_shape(*c), what);
    std::vector<std::string> not_collide;
    for (const auto* call : c->calls_of("addNotCollideWithColliderName")) {
      not_collide.push_back(call->args.at(0));
      EXPECT_EQ(call->args.at(1), "true") << what;
    }
    EXPECT_EQ(m.not_collide_with, not_collide) << what;
    std::vector<JointId> freeze;
    for (const auto* call : c->calls_of("addSCFreezeJointEffName")) {
      const auto j = joint_from_effector(call->args.at(0));
      ASSERT_TRUE(j.has_value()) << call->args.at(0);
      freeze.push_back(*j);
    }
    EXPECT_EQ(m.self_collision_freeze, freeze) << what;
    const auto contact = c->children_of("ContactJointHandler");
    const auto touch = c->children_of("TouchPerceptorHandler");
    ASSERT_EQ(contact.size() + touch.size(), 1u) << what;
    const rsg::Node& handler = contact.empty() ? *touch[0] : *contact[0];
    EXPECT_EQ(m.handler, contact.empty() ? ContactHandlerKind::TouchPerceptor : ContactHandlerKind::ContactJoint) << what;
    EXPECT_EQ(m.agent_collision_handler, !c->children_of("AgentCollisionHandler").empty()) << what;
    const auto flag = [&](const char* method) { return handler.call(method).args.at(0) == "true"; };
    EXPECT_EQ(m.surface.bounce_mode, flag("setContactBounceMode")) << what;
    EXPECT_NEAR(m.surface.bounce_value, handler.number("setContactBounceValue", 0), kTol) << what;
    EXPECT_NEAR(m.surface.min_bounce_vel_m_s, handler.number("setMinBounceVel", 0), kTol) << what;
    EXPECT_EQ(m.surface.soft_erp_mode, flag("setContactSoftERPMode")) << what;
    EXPECT_NEAR(m.surface.soft_erp, handler.number("setContactSoftERP", 0), kTol) << what;
    EXPECT_EQ(m.surface.soft_cfm_mode, flag("setContactSoftCFMMode")) << what;
    EXPECT_NEAR(m.surface.soft_cfm, handler.number("setContactSoftCFM", 0), 1e-15) << what;
    EXPECT_EQ(m.surface.slip_mode, flag("setContactSlipMode")) << what;
    EXPECT_NEAR(m.surface.slip, handler.number("setContactSlip", 0), 1e-15) << what;
  }
}

TEST_P(RsgCheck, SensorsMatchTheModelFiles) {
  const rsg::Node& space = space_of(*scene_);
  const rsg::Node& torso = space.resolve("body");
  ASSERT_EQ(torso.children_of("GyroRatePerceptor").size(), 1u);
  ASSERT_EQ(torso.children_of("Accelerometer").size(), 1u);
  EXPECT_EQ(model_.sensors.imu.body, BodyId::Torso);
  EXPECT_EQ(model_.sensors.imu.gyro_name, torso.children_of("GyroRatePerceptor")[0]->name);
  EXPECT_EQ(model_.sensors.imu.accelerometer_name, torso.children_of("Accelerometer")[0]->name);

  std::vector<const rsg::Node*> frp;
  scene_->collect("ForceResistancePerceptor", frp);
  ASSERT_EQ(frp.size(), model_.sensors.force.size());
  for (const rsg::Node* f : frp) {
    const auto it = std::find_if(model_.sensors.force.begin(), model_.sensors.force.end(),
                                 [&](const ForceSensor& s) { return s.name == f->name; });
    ASSERT_NE(it, model_.sensors.force.end()) << f->name;
    EXPECT_EQ(name_of(it->body), container_of(*f).name) << f->name;
  }

  std::vector<const rsg::Node*> cams;
  scene_->collect("RestrictedVisionPerceptor", cams);
  ASSERT_EQ(cams.size(), 1u);
  EXPECT_EQ(name_of(model_.sensors.camera.body), container_of(*cams[0]).name);
  EXPECT_NEAR(model_.sensors.camera.view_cone_horizontal_deg, cams[0]->number("setViewCones", 0), kTol);
  EXPECT_NEAR(model_.sensors.camera.view_cone_vertical_deg, cams[0]->number("setViewCones", 1), kTol);
  EXPECT_EQ(model_.sensors.camera.interval_cycles, static_cast<int>(cams[0]->number("setInterval", 0)));
}

// The sole spans the foot box's bottom face and, where the type has toes, the toe box's.
TEST_P(RsgCheck, SolesAreTheFootAndToeBoxBottoms) {
  const rsg::Node& space = space_of(*scene_);
  const Eigen::Vector3d torso_pos = vec(space.resolve("body"), "setLocalPos");
  for (const Side side : {Side::Left, Side::Right}) {
    const char* names[] = {side == Side::Left ? "lfoot" : "rfoot", side == Side::Left ? "ltoe" : "rtoe"};
    const int boxes = model_.has_toes() ? 2 : 1;
    double back = 1e9, front = -1e9, width = 0.0, bottom = 0.0;
    for (int i = 0; i < boxes; ++i) {
      const rsg::Node& part = space.resolve(names[i]);
      const rsg::Node& rb = part.resolve("boxBody");
      const Eigen::Vector3d centre = robot_vec(vec(part, "setLocalPos") - torso_pos);
      const double length = rb.number("setBoxTotal", 2), half_height = 0.5 * rb.number("setBoxTotal", 3);
      back = std::min(back, centre.x() - 0.5 * length);
      front = std::max(front, centre.x() + 0.5 * length);
      width = std::max(width, rb.number("setBoxTotal", 1));
      if (i == 0) bottom = centre.z() - half_height;
      EXPECT_NEAR(centre.z() - half_height, bottom, kTol) << names[i] << ": the bottoms share a plane";
    }
    const Foot& foot = model_.foot(side);
    const Eigen::Vector3d foot_centre = robot_vec(vec(space.resolve(names[0]), "setLocalPos") - torso_pos);
    expect_vec_near(foot.torso_p_sole_m, Eigen::Vector3d(0.5 * (back + front), foot_centre.y(), bottom), "sole");
    expect_vec_near(foot.foot_p_sole_m, foot.torso_p_sole_m - foot_centre, "foot_p_sole");
    EXPECT_NEAR(foot.sole_size_m.x(), front - back, kTol);
    EXPECT_NEAR(foot.sole_size_m.y(), width, kTol);
    EXPECT_NEAR(foot.sole_size_m.x(), 0.16, kTol) << "every type stands on a 0.16 m sole";
  }
}

TEST_P(RsgCheck, CreationOrderIsTheSceneGraphOrder) {
  std::vector<std::string> rsg_order;
  for (const auto& child : space_of(*scene_).children)
    if (!child->children_of("RigidBody").empty()) rsg_order.push_back(child->name);
  std::vector<std::string> yaml_order;
  for (const BodyId b : model_.creation_order) yaml_order.emplace_back(name_of(b));
  EXPECT_EQ(yaml_order, rsg_order);
}

INSTANTIATE_TEST_SUITE_P(AllTypes, RsgCheck, ::testing::Values(0, 1, 2, 3, 4));

TEST(RsgCheck, NaoRsgIsType0) {
  const auto env = environment();
  const auto nao = rsg::load_scene(env, "nao.rsg", {});
  const auto hetero0 = rsg::load_scene(env, "nao_hetero.rsg", {"0"});
  const rsg::Node& a = space_of(*nao);
  const rsg::Node& b = space_of(*hetero0);
  ASSERT_EQ(a.children.size(), b.children.size());
  for (std::size_t i = 0; i < a.children.size(); ++i) {
    EXPECT_EQ(a.children[i]->name, b.children[i]->name);
    if (a.children[i]->has_call("setLocalPos")) {
      EXPECT_EQ(a.children[i]->call("setLocalPos").args, b.children[i]->call("setLocalPos").args);
    }
  }
}

// FACTS.md's cross-checks for type 0: the sole 0.385 m below the torso centre, and its body table
// (typed here from FACTS.md, SimSpark frame x right, y forward, z up; masses kg).
TEST(RsgCheck, Type0MatchesFactsBodyTable) {
  const RobotModel m = load_robot_model(yaml_path(), 0);
  EXPECT_NEAR(m.foot(Side::Left).torso_p_sole_m.z(), -0.385, kTol);
  EXPECT_NEAR(m.foot(Side::Right).torso_p_sole_m.z(), -0.385, kTol);
  struct Row {
    BodyId left;   // the right side's body is the mirror (x -> -x in SimSpark's frame)
    double mass;
    Eigen::Vector3d right_pos_simspark;
  };
  const std::vector<Row> rows = {
      {BodyId::Torso, 1.2171, {0, 0, 0}},          {BodyId::Neck, 0.05, {0, 0, 0.09}},
      {BodyId::Head, 0.35, {0, 0, 0.155}},         {BodyId::LShoulder, 0.07, {0.098, 0, 0.075}},
      {BodyId::LUpperArm, 0.15, {0.108, 0.02, 0.075}}, {BodyId::LElbow, 0.035, {0.098, 0.09, 0.084}},
      {BodyId::LLowerArm, 0.2, {0.098, 0.14, 0.084}},  {BodyId::LHip1, 0.09, {0.055, -0.01, -0.115}},
      {BodyId::LHip2, 0.125, {0.055, -0.01, -0.115}},  {BodyId::LThigh, 0.275, {0.055, 0, -0.155}},
      {BodyId::LShank, 0.225, {0.055, 0.005, -0.28}},  {BodyId::LAnkle, 0.125, {0.055, -0.005, -0.335}},
      {BodyId::LFoot, 0.2, {0.055, 0.025, -0.375}},
  };
  const std::map<BodyId, BodyId> right_of = {
      {BodyId::LShoulder, BodyId::RShoulder}, {BodyId::LUpperArm, BodyId::RUpperArm},
      {BodyId::LElbow, BodyId::RElbow},       {BodyId::LLowerArm, BodyId::RLowerArm},
      {BodyId::LHip1, BodyId::RHip1},         {BodyId::LHip2, BodyId::RHip2},
      {BodyId::LThigh, BodyId::RThigh},       {BodyId::LShank, BodyId::RShank},
      {BodyId::LAnkle, BodyId::RAnkle},       {BodyId::LFoot, BodyId::RFoot}};
  for (const Row& r : rows) {
    const Eigen::Vector3d right = from_simspark_body(r.right_pos_simspark);
    const Eigen::Vector3d left(right.x(), -right.y(), right.z());
    const auto rit = right_of.find(r.left);
    const BodyId rb = rit == right_of.end() ? r.left : rit->second;
    expect_vec_near(m.body(rb).torso_p_body_m, right, std::string(name_of(rb)));
    expect_vec_near(m.body(r.left).torso_p_body_m, left, std::string(name_of(r.left)));
    EXPECT_NEAR(m.body(rb).mass_kg, r.mass, kTol);
    EXPECT_NEAR(m.body(r.left).mass_kg, r.mass, kTol);
  }
  // Only the boxes, the neck capsule and the head sphere have colliders.
  for (const Body& b : m.bodies) {
    const bool has = std::any_of(m.colliders.begin(), m.colliders.end(),
                                 [&](const Collider& c) { return c.body == b.id; });
    EXPECT_EQ(has, !std::holds_alternative<SphereShape>(b.mass_shape) || b.id == BodyId::Head) << b.name;
  }
}

}  // namespace
}  // namespace strider::robot
