// RobotModel helpers and the YAML loader (config/robots/nao.yaml; its header comment describes
// the format). Every error names the file and the key path.
#include "strider/robot/robot_model.hpp"

#include "strider/common/units.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <map>
#include <numbers>
#include <string_view>

namespace strider::robot {

Eigen::Vector3d uniform_inertia_diag(const Shape& shape, double mass_kg) {
  struct Visitor {
    double m;
    // dMassSetBoxTotal: I_xx = m (ly^2 + lz^2) / 12, ...
    Eigen::Vector3d operator()(const BoxShape& b) const {
      const Eigen::Vector3d s2 = b.size_m.cwiseProduct(b.size_m);
      return {m / 12.0 * (s2.y() + s2.z()), m / 12.0 * (s2.x() + s2.z()),
              m / 12.0 * (s2.x() + s2.y())};
    }
    // dMassSetSphereTotal: I = 2/5 m r^2.
    Eigen::Vector3d operator()(const SphereShape& s) const {
      const double i = 0.4 * m * s.radius_m * s.radius_m;
      return {i, i, i};
    }
    // dMassSetCapsuleTotal (direction 3 = z): cylinder of length l plus two hemispherical caps,
    // uniform density, the caps' inertia about the centre as ODE's mass.cpp computes it.
    Eigen::Vector3d operator()(const CapsuleShape& c) const {
      const double r = c.radius_m;
      const double l = c.length_m;
      const double m1 = std::numbers::pi * r * r * l;             // cylinder volume
      const double m2 = 4.0 / 3.0 * std::numbers::pi * r * r * r;  // both caps' volume
      const double density = m / (m1 + m2);
      const double mc = m1 * density;
      const double ms = m2 * density;
      const double ia = mc * (0.25 * r * r + l * l / 12.0) +
                        ms * (0.4 * r * r + 0.375 * r * l + 0.25 * l * l);
      const double ib = (mc * 0.5 + ms * 0.4) * r * r;
      return {ia, ia, ib};
    }
  };
  return std::visit(Visitor{mass_kg}, shape);
}

namespace {

// Reads one file for one robot type; carries the file name for messages and the type's
// parameters for the named-number references.
class Reader {
 public:
  Reader(std::string file, std::map<std::string, double> params)
      : file_(std::move(file)), params_(std::move(params)) {}

  [[noreturn]] void fail(const std::string& path, const std::string& what) const {
    throw RobotModelError(file_ + ": " + path + ": " + what);
  }

  void set_params(std::map<std::string, double> params) { params_ = std::move(params); }

  static std::string text(const YAML::Node& n) {
    if (n.IsScalar()) return "'" + n.Scalar() + "'";
    if (n.IsSequence()) return "a list";
    if (n.IsMap()) return "a map";
    return "nothing";
  }

  void require_map(const YAML::Node& n, const std::string& path) const {
    if (!n.IsMap()) fail(path, "expected a map, got " + text(n));
  }

  // Fails on a key not in allowed.
  void check_keys(const YAML::Node& n, const std::string& path,
                  std::initializer_list<std::string_view> allowed) const {
    require_map(n, path);
    for (const auto& kv : n) {
      const std::string key = kv.first.as<std::string>();
      if (std::find(allowed.begin(), allowed.end(), key) == allowed.end()) {
        std::string list;
        for (auto a : allowed) list += (list.empty() ? "" : ", ") + std::string(a);
        fail(path + "." + key, "unknown key (allowed: " + list + ")");
      }
    }
  }

  YAML::Node get(const YAML::Node& n, const std::string& key, const std::string& path) const {
    require_map(n, path);
    YAML::Node v = n[key];
    if (!v) fail(path + "." + key, "missing key");
    return v;
  }

  // A number, or the name of a robot-type parameter, optionally with a leading '-'.
  double number(const YAML::Node& n, const std::string& path) const {
    if (!n.IsScalar()) fail(path, "expected a number, got " + text(n));
    const std::string s = n.Scalar();
    double v = 0.0;
    if (YAML::convert<double>::decode(n, v) && std::isfinite(v)) return v;
    const bool negate = !s.empty() && s.front() == '-';
    const std::string name = negate ? s.substr(1) : s;
    const auto it = params_.find(name);
    if (it == params_.end())
      fail(path, "expected a number or a robot-type parameter name, got '" + s + "'");
    return negate ? -it->second : it->second;
  }

  double number(const YAML::Node& map, const std::string& key, const std::string& path) const {
    return number(get(map, key, path), path + "." + key);
  }

  bool boolean(const YAML::Node& n, const std::string& path) const {
    bool b = false;
    if (!n.IsScalar() || !YAML::convert<bool>::decode(n, b))
      fail(path, "expected true or false, got " + text(n));
    return b;
  }

  std::string string(const YAML::Node& n, const std::string& path) const {
    if (!n.IsScalar()) fail(path, "expected a name, got " + text(n));
    return n.Scalar();
  }

  int integer(const YAML::Node& n, const std::string& path) const {
    int i = 0;
    if (!n.IsScalar() || !YAML::convert<int>::decode(n, i))
      fail(path, "expected an integer, got " + text(n));
    return i;
  }

  Eigen::Vector3d vec3(const YAML::Node& n, const std::string& path) const {
    if (!n.IsSequence() || n.size() != 3) fail(path, "expected a list of 3 numbers, got " + text(n));
    return {number(n[0], path + "[0]"), number(n[1], path + "[1]"), number(n[2], path + "[2]")};
  }

  double positive(const YAML::Node& map, const std::string& key, const std::string& path) const {
    const double v = number(map, key, path);
    if (!(v > 0.0)) fail(path + "." + key, "must be > 0, got " + std::to_string(v));
    return v;
  }

  Shape shape(const YAML::Node& n, const std::string& path) const {
    require_map(n, path);
    if (n.size() != 1) fail(path, "expected exactly one of box, sphere, capsule");
    if (n["box"]) {
      const Eigen::Vector3d s = vec3(n["box"], path + ".box");
      if (!(s.minCoeff() > 0.0)) fail(path + ".box", "sizes must be > 0");
      return BoxShape{s};
    }
    if (n["sphere"]) {
      check_keys(n["sphere"], path + ".sphere", {"radius"});
      return SphereShape{positive(n["sphere"], "radius", path + ".sphere")};
    }
    if (n["capsule"]) {
      check_keys(n["capsule"], path + ".capsule", {"radius", "length"});
      return CapsuleShape{positive(n["capsule"], "radius", path + ".capsule"),
                          positive(n["capsule"], "length", path + ".capsule")};
    }
    fail(path, "expected one of box, sphere, capsule, got '" + n.begin()->first.as<std::string>() + "'");
  }

 private:
  std::string file_;
  std::map<std::string, double> params_;
};

RobotTypeParameters read_type(const Reader& r, const YAML::Node& types, int robot_type,
                              std::map<std::string, double>& params, YAML::Node& overrides) {
  r.require_map(types, "robot_types");
  const std::string path = "robot_types." + std::to_string(robot_type);
  const YAML::Node t = types[std::to_string(robot_type)];
  if (!t) r.fail(path, "missing key (robot type " + std::to_string(robot_type) + " is not described)");
  r.check_keys(t, path,
               {"hip1_rel_torso_lateral_m", "hip1_rel_torso_z_m", "thigh_rel_hip2_z_m",
                "ankle_rel_shank_z_m", "elbow_rel_upperarm_forward_m",
                "ankle_pitch_max_speed_rad_s", "ankle_roll_max_speed_rad_s", "toe_length_m",
                "overrides"});
  RobotTypeParameters p{};
  p.type = robot_type;
  p.hip1_rel_torso_lateral_m = r.number(t, "hip1_rel_torso_lateral_m", path);
  p.hip1_rel_torso_z_m = r.number(t, "hip1_rel_torso_z_m", path);
  p.thigh_rel_hip2_z_m = r.number(t, "thigh_rel_hip2_z_m", path);
  p.ankle_rel_shank_z_m = r.number(t, "ankle_rel_shank_z_m", path);
  p.elbow_rel_upperarm_forward_m = r.number(t, "elbow_rel_upperarm_forward_m", path);
  p.ankle_pitch_max_speed_rad_s = r.positive(t, "ankle_pitch_max_speed_rad_s", path);
  p.ankle_roll_max_speed_rad_s = r.positive(t, "ankle_roll_max_speed_rad_s", path);
  if (t["toe_length_m"]) p.toe_length_m = r.positive(t, "toe_length_m", path);
  for (const auto& kv : t) {
    const std::string key = kv.first.as<std::string>();
    if (key != "overrides") params[key] = r.number(kv.second, path + "." + key);
  }
  if (t["overrides"]) {
    overrides = t["overrides"];
    r.require_map(overrides, path + ".overrides");
  }
  return p;
}

JointId joint_by_perceptor(const Reader& r, const std::string& name, const std::string& path) {
  const auto j = joint_from_perceptor(name);
  if (!j) r.fail(path, "unknown joint perceptor name '" + name + "' (e.g. llj3)");
  return *j;
}

}  // namespace

RobotModel load_robot_model(const std::filesystem::path& path, int robot_type) {
  const std::string file = path.string();
  if (robot_type < 0 || robot_type > 4)
    throw RobotModelError(file + ": robot type " + std::to_string(robot_type) +
                          " is outside [0, 4]");
  YAML::Node root;
  try {
    root = YAML::LoadFile(file);
  } catch (const YAML::Exception& e) {
    throw RobotModelError(file + ": cannot read: " + e.what());
  }

  Reader r(file, {});
  r.check_keys(root, "(root)", {"defaults", "robot_types", "bodies", "creation_order", "sensors"});

  std::map<std::string, double> params;
  YAML::Node overrides;
  RobotModel model;
  model.type = read_type(r, r.get(root, "robot_types", "(root)"), robot_type, params, overrides);
  r.set_params(params);

  // Defaults.
  const YAML::Node defaults = r.get(root, "defaults", "(root)");
  r.check_keys(defaults, "defaults", {"body", "hinge", "contact_surface"});
  const YAML::Node body_defaults = r.get(defaults, "body", "defaults");
  r.check_keys(body_defaults, "defaults.body", {"linear_drag", "angular_drag"});
  const YAML::Node hinge_defaults = r.get(defaults, "hinge", "defaults");
  r.check_keys(hinge_defaults, "defaults.hinge",
               {"max_speed_rad_s", "max_motor_force_n_m", "cfm", "stop_cfm", "stop_erp",
                "fudge_factor", "bounce"});
  const YAML::Node surface_node = r.get(defaults, "contact_surface", "defaults");
  r.check_keys(surface_node, "defaults.contact_surface",
               {"bounce_mode", "bounce_value", "min_bounce_vel_m_s", "soft_erp_mode", "soft_erp",
                "soft_cfm_mode", "soft_cfm", "slip_mode", "slip"});
  const std::string sp = "defaults.contact_surface";
  const ContactSurface surface{
      r.boolean(r.get(surface_node, "bounce_mode", sp), sp + ".bounce_mode"),
      r.number(surface_node, "bounce_value", sp),
      r.number(surface_node, "min_bounce_vel_m_s", sp),
      r.boolean(r.get(surface_node, "soft_erp_mode", sp), sp + ".soft_erp_mode"),
      r.number(surface_node, "soft_erp", sp),
      r.boolean(r.get(surface_node, "soft_cfm_mode", sp), sp + ".soft_cfm_mode"),
      r.number(surface_node, "soft_cfm", sp),
      r.boolean(r.get(surface_node, "slip_mode", sp), sp + ".slip_mode"),
      r.number(surface_node, "slip", sp)};
  const HingeDynamics dynamics{r.number(hinge_defaults, "max_motor_force_n_m", "defaults.hinge"),
                               r.number(hinge_defaults, "cfm", "defaults.hinge"),
                               r.number(hinge_defaults, "stop_cfm", "defaults.hinge"),
                               r.number(hinge_defaults, "stop_erp", "defaults.hinge"),
                               r.number(hinge_defaults, "fudge_factor", "defaults.hinge"),
                               r.number(hinge_defaults, "bounce", "defaults.hinge")};
  const double default_max_speed = r.positive(hinge_defaults, "max_speed_rad_s", "defaults.hinge");

  // Bodies, with this type's overrides merged in (a field of the override replaces the base's).
  const YAML::Node bodies_node = r.get(root, "bodies", "(root)");
  r.require_map(bodies_node, "bodies");
  if (overrides) {
    for (const auto& kv : overrides) {
      const std::string name = kv.first.as<std::string>();
      if (!bodies_node[name])
        r.fail("robot_types." + std::to_string(robot_type) + ".overrides." + name,
               "no such body in bodies");
    }
  }

  const std::size_t body_count = body_count_for_type(robot_type);
  std::vector<std::optional<Body>> bodies(body_count);
  std::vector<std::optional<Hinge>> hinges(joint_count_for_type(robot_type));
  struct PendingCollider {
    Collider collider;
    std::vector<std::string> freeze_names;
    std::string path;
  };
  std::vector<PendingCollider> pending;

  for (const auto& kv : bodies_node) {
    const std::string name = kv.first.as<std::string>();
    const std::string bp = "bodies." + name;
    YAML::Node b = YAML::Clone(kv.second);
    r.require_map(b, bp);
    if (overrides && overrides[name]) {
      r.require_map(overrides[name], "robot_types." + std::to_string(robot_type) + ".overrides." + name);
      for (const auto& o : overrides[name]) b[o.first.as<std::string>()] = o.second;
    }
    r.check_keys(b, bp,
                 {"only_types", "parent", "offset_from_parent_m", "shape", "mass_kg", "hinge",
                  "collider", "force_sensor"});
    const auto id = body_from_name(name);
    if (!id) r.fail(bp, "unknown body name (the rsg's names: body, neck, head, lthigh, ...)");
    if (b["only_types"]) {
      const YAML::Node ot = b["only_types"];
      if (!ot.IsSequence()) r.fail(bp + ".only_types", "expected a list of robot types");
      bool included = false;
      for (std::size_t i = 0; i < ot.size(); ++i)
        included |= r.integer(ot[i], bp + ".only_types[" + std::to_string(i) + "]") == robot_type;
      if (!included) continue;
    }
    if (index(*id) >= body_count)
      r.fail(bp, "body exists only in types with toes; add only_types: [4]");
    if (bodies[index(*id)]) r.fail(bp, "body described twice");

    Body body{};
    body.id = *id;
    body.name = name;
    body.mass_kg = r.positive(b, "mass_kg", bp);
    body.mass_shape = r.shape(r.get(b, "shape", bp), bp + ".shape");
    body.inertia_diag_kg_m2 = uniform_inertia_diag(body.mass_shape, body.mass_kg);
    body.linear_drag = r.number(body_defaults, "linear_drag", "defaults.body");
    body.angular_drag = r.number(body_defaults, "angular_drag", "defaults.body");
    if (*id == BodyId::Torso) {
      if (b["parent"] || b["offset_from_parent_m"] || b["hinge"])
        r.fail(bp, "the torso has no parent, offset or hinge");
      body.offset_from_parent_m.setZero();
    } else {
      const std::string parent_name = r.string(r.get(b, "parent", bp), bp + ".parent");
      const auto parent = body_from_name(parent_name);
      if (!parent) r.fail(bp + ".parent", "unknown body '" + parent_name + "'");
      if (index(*parent) >= index(*id))
        r.fail(bp + ".parent", "a parent must come before its child in BodyId order");
      body.parent = *parent;
      body.offset_from_parent_m = r.vec3(r.get(b, "offset_from_parent_m", bp), bp + ".offset_from_parent_m");

      const YAML::Node h = r.get(b, "hinge", bp);
      const std::string hp = bp + ".hinge";
      r.check_keys(h, hp, {"joint", "anchor_from_child_m", "axis", "limits_deg", "max_speed_rad_s"});
      Hinge hinge{};
      hinge.id = joint_by_perceptor(r, r.string(r.get(h, "joint", hp), hp + ".joint"), hp + ".joint");
      if (child_body(hinge.id) != *id)
        r.fail(hp + ".joint", "joint '" + std::string(names(hinge.id).perceptor) +
                                  "' moves body '" + std::string(name_of(child_body(hinge.id))) +
                                  "', not '" + name + "'");
      hinge.parent = *parent;
      hinge.child = *id;
      hinge.anchor_from_child_m = r.vec3(r.get(h, "anchor_from_child_m", hp), hp + ".anchor_from_child_m");
      const Eigen::Vector3d axis = r.vec3(r.get(h, "axis", hp), hp + ".axis");
      if (!(axis.norm() > 1e-6)) r.fail(hp + ".axis", "axis must not be zero");
      hinge.axis = axis.normalized();
      const YAML::Node lim = r.get(h, "limits_deg", hp);
      if (!lim.IsSequence() || lim.size() != 2)
        r.fail(hp + ".limits_deg", "expected [lower, upper], got " + Reader::text(lim));
      const double lo = r.number(lim[0], hp + ".limits_deg[0]");
      const double hi = r.number(lim[1], hp + ".limits_deg[1]");
      if (!(lo < hi)) r.fail(hp + ".limits_deg", "lower must be below upper");
      hinge.lower_rad = deg_to_rad(lo);
      hinge.upper_rad = deg_to_rad(hi);
      hinge.max_speed_rad_s = h["max_speed_rad_s"] ? r.positive(h, "max_speed_rad_s", hp) : default_max_speed;
      hinge.dynamics = dynamics;
      hinges[strider::index(hinge.id)] = hinge;
    }

    if (b["collider"]) {
      const YAML::Node c = b["collider"];
      const std::string cp = bp + ".collider";
      r.check_keys(c, cp, {"name", "shape", "handler", "not_collide_with", "self_collision_freeze"});
      PendingCollider pc;
      pc.path = cp;
      pc.collider.name = c["name"] ? r.string(c["name"], cp + ".name") : std::string{};
      pc.collider.body = *id;
      pc.collider.shape = c["shape"] ? r.shape(c["shape"], cp + ".shape") : body.mass_shape;
      const std::string handler = c["handler"] ? r.string(c["handler"], cp + ".handler") : "contact_joint";
      if (handler == "contact_joint") {
        pc.collider.handler = ContactHandlerKind::ContactJoint;
      } else if (handler == "touch_perceptor") {
        pc.collider.handler = ContactHandlerKind::TouchPerceptor;
      } else {
        r.fail(cp + ".handler", "expected contact_joint or touch_perceptor, got '" + handler + "'");
      }
      // contactjointhandler.rsg installs an AgentCollisionHandler beside the contact handler;
      // touchperceptorhandler.rsg does not.
      pc.collider.agent_collision_handler = pc.collider.handler == ContactHandlerKind::ContactJoint;
      pc.collider.surface = surface;
      for (const char* key : {"not_collide_with", "self_collision_freeze"}) {
        if (!c[key]) continue;
        if (!c[key].IsSequence()) r.fail(cp + "." + key, "expected a list of names");
        for (std::size_t i = 0; i < c[key].size(); ++i) {
          const std::string v = r.string(c[key][i], cp + "." + key + "[" + std::to_string(i) + "]");
          if (std::string_view(key) == "not_collide_with") {
            pc.collider.not_collide_with.push_back(v);
          } else {
            pc.freeze_names.push_back(v);
          }
        }
      }
      pending.push_back(std::move(pc));
    }
    if (b["force_sensor"])
      model.sensors.force.push_back({r.string(b["force_sensor"], bp + ".force_sensor"), *id});
    bodies[index(*id)] = std::move(body);
  }

  for (std::size_t i = 0; i < body_count; ++i)
    if (!bodies[i]) r.fail("bodies", "body '" + std::string(name_of(body_at(i))) + "' is missing");

  // Torso-frame positions: sum the offsets down the tree (parents come first).
  for (auto& b : bodies) {
    b->torso_p_body_m = b->offset_from_parent_m;
    if (b->parent) b->torso_p_body_m += bodies[index(*b->parent)]->torso_p_body_m;
  }
  model.bodies.reserve(body_count);
  model.total_mass_kg = 0.0;
  for (auto& b : bodies) {
    model.total_mass_kg += b->mass_kg;
    model.bodies.push_back(std::move(*b));
  }
  model.hinges.reserve(hinges.size());
  for (auto& h : hinges) {
    h->torso_p_anchor_m = model.body(h->child).torso_p_body_m + h->anchor_from_child_m;
    model.hinges.push_back(*h);
  }

  // Colliders: resolve the freeze joint names (skipping joints this type lacks) and check the
  // not-collide names.
  for (auto& pc : pending) {
    for (std::size_t i = 0; i < pc.freeze_names.size(); ++i) {
      const auto j = joint_from_effector(pc.freeze_names[i]);
      if (!j)
        r.fail(pc.path + ".self_collision_freeze[" + std::to_string(i) + "]",
               "unknown joint effector name '" + pc.freeze_names[i] + "' (e.g. lle3)");
      if (model.has(*j)) pc.collider.self_collision_freeze.push_back(*j);
    }
    model.colliders.push_back(std::move(pc.collider));
  }
  for (std::size_t k = 0; k < model.colliders.size(); ++k) {
    for (const auto& other : model.colliders[k].not_collide_with) {
      const bool found = std::any_of(model.colliders.begin(), model.colliders.end(),
                                     [&](const Collider& c) { return c.name == other; });
      if (!found) r.fail(pending[k].path + ".not_collide_with", "no collider named '" + other + "'");
    }
  }

  // Creation order: a permutation of the type's bodies.
  const YAML::Node order = r.get(root, "creation_order", "(root)");
  if (!order.IsSequence()) r.fail("creation_order", "expected a list of body names");
  std::vector<bool> listed(body_count, false);
  for (std::size_t i = 0; i < order.size(); ++i) {
    const std::string p = "creation_order[" + std::to_string(i) + "]";
    const std::string n = r.string(order[i], p);
    const auto b = body_from_name(n);
    if (!b) r.fail(p, "unknown body '" + n + "'");
    if (!model.has(*b)) continue;
    if (listed[index(*b)]) r.fail(p, "body '" + n + "' listed twice");
    listed[index(*b)] = true;
    model.creation_order.push_back(*b);
  }
  for (std::size_t i = 0; i < body_count; ++i)
    if (!listed[i]) r.fail("creation_order", "body '" + std::string(name_of(body_at(i))) + "' is missing");

  // Sensors.
  const YAML::Node sensors = r.get(root, "sensors", "(root)");
  r.check_keys(sensors, "sensors", {"imu", "camera"});
  const auto body_ref = [&](const YAML::Node& map, const std::string& p) {
    const std::string n = r.string(r.get(map, "body", p), p + ".body");
    const auto b = body_from_name(n);
    if (!b || !model.has(*b)) r.fail(p + ".body", "unknown body '" + n + "'");
    return *b;
  };
  const YAML::Node imu = r.get(sensors, "imu", "sensors");
  r.check_keys(imu, "sensors.imu", {"body", "gyro", "accelerometer"});
  model.sensors.imu = {body_ref(imu, "sensors.imu"),
                       r.string(r.get(imu, "gyro", "sensors.imu"), "sensors.imu.gyro"),
                       r.string(r.get(imu, "accelerometer", "sensors.imu"), "sensors.imu.accelerometer")};
  const YAML::Node cam = r.get(sensors, "camera", "sensors");
  r.check_keys(cam, "sensors.camera",
               {"body", "view_cone_horizontal_deg", "view_cone_vertical_deg", "interval_cycles"});
  model.sensors.camera = {body_ref(cam, "sensors.camera"),
                          r.positive(cam, "view_cone_horizontal_deg", "sensors.camera"),
                          r.positive(cam, "view_cone_vertical_deg", "sensors.camera"),
                          r.integer(r.get(cam, "interval_cycles", "sensors.camera"),
                                    "sensors.camera.interval_cycles")};
  if (model.sensors.camera.interval_cycles < 1)
    r.fail("sensors.camera.interval_cycles", "must be >= 1");

  // Feet: the sole is the bottom face of the foot box, and of the toe box with it where the type
  // has toes (the walk holds the toe straight, so the two boxes stand as one sole).
  for (const Side side : {Side::Left, Side::Right}) {
    const BodyId foot_id = side == Side::Left ? BodyId::LFoot : BodyId::RFoot;
    const Body& foot = model.body(foot_id);
    const auto* box = std::get_if<BoxShape>(&foot.mass_shape);
    if (!box) r.fail("bodies." + foot.name + ".shape", "a foot must be a box");
    double back_m = -0.5 * box->size_m.x(), front_m = 0.5 * box->size_m.x();
    double width_m = box->size_m.y();
    if (model.has_toes()) {
      const Body& toe = model.body(side == Side::Left ? BodyId::LToe : BodyId::RToe);
      const auto* toe_box = std::get_if<BoxShape>(&toe.mass_shape);
      if (!toe_box) r.fail("bodies." + toe.name + ".shape", "a toe must be a box");
      const Eigen::Vector3d foot_p_toe = toe.torso_p_body_m - foot.torso_p_body_m;
      const double toe_bottom_m = foot_p_toe.z() - 0.5 * toe_box->size_m.z();
      if (std::abs(toe_bottom_m + 0.5 * box->size_m.z()) > 1e-6)
        r.fail("bodies." + toe.name, "the toe's bottom face must lie in the foot's sole plane");
      back_m = std::min(back_m, foot_p_toe.x() - 0.5 * toe_box->size_m.x());
      front_m = std::max(front_m, foot_p_toe.x() + 0.5 * toe_box->size_m.x());
      width_m = std::max(width_m, toe_box->size_m.y());
    }
    Foot f{foot_id, Eigen::Vector3d(0.5 * (back_m + front_m), 0.0, -0.5 * box->size_m.z()), Eigen::Vector3d::Zero(),
           Eigen::Vector2d(front_m - back_m, width_m)};
    f.torso_p_sole_m = foot.torso_p_body_m + f.foot_p_sole_m;
    model.feet[side == Side::Left ? 0 : 1] = f;
  }
  return model;
}

}  // namespace strider::robot
