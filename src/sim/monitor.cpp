#include "strider/sim/monitor.hpp"

#include <charconv>
#include <concepts>
#include <cmath>
#include <system_error>

namespace strider::sim {
namespace {

using protocol::PlayMode;
using robot::BodyId;
using protocol::TeamSide;

// The environment header's constants (rcssserver3d 0.7.3's soccer namespace), in the server's order.
struct HeaderConstant {
  std::string_view name;
  float value;
};
constexpr std::array<HeaderConstant, 17> kHeaderConstants{{
    {"FieldLength", 30.0f},        {"FieldWidth", 20.0f},         {"FieldHeight", 40.0f},
    {"GoalWidth", 2.1f},           {"GoalDepth", 0.6f},           {"GoalHeight", 0.8f},
    {"BorderSize", 0.0f},          {"FreeKickDistance", 2.0f},    {"WaitBeforeKickOff", 30.0f},
    {"AgentRadius", 0.4f},         {"BallRadius", 0.042f},        {"BallMass", 0.026f},
    {"RuleGoalPauseTime", 3.0f},   {"RuleKickInPauseTime", 1.0f}, {"RuleHalfTime", 300.0f},
    {"PassModeMinOppBallDist", 1.0f}, {"PassModeDuration", 4.0f},
}};

constexpr float kFieldHalfLength_m = 15.0f;
constexpr float kFieldHalfWidth_m = 10.0f;
constexpr float kGoalHalfDepth_m = 0.3f;
constexpr float kGoalHalfHeight_m = 0.4f;
constexpr float kBorderLength_m = 30.0f * 0.333f;  // soccer.rsg: FieldLength * 0.333
constexpr float kBorderWidth_m = 20.0f * 0.75f;    // soccer.rsg: FieldWidth * 0.75
constexpr float kSideExt_m = 1.0f;
constexpr int kFieldLineCount = 21;  // 11 straight lines and the 10 segments of the centre ring

// Robot visuals (nao_hetero.rsg, naoarm.rsg, naoleg(toe).rsg, naoneckhead.rsg).
constexpr float kTorsoMeshScale = 0.1f;
constexpr float kJointSphereScale = 0.01f;  // shoulder, elbow, hip and ankle spheres
constexpr float kUpperArmMeshScale = 0.07f;
constexpr float kLowerArmMeshScale = 0.05f;
constexpr float kThighMeshScale = 0.07f;
constexpr float kShankMeshScale = 0.08f;
constexpr float kFootMeshScale = 0.08f;
constexpr double kTotalFootLength_m = 0.16;
constexpr double kToeLength_m = 0.035517656;  // robot type 4 (robot_types.csv)
constexpr double kToeHeight_m = 0.01;
constexpr double kFootHeight_m = 0.02;

void append_float(std::string& out, float v) {
  char buf[32];
  // printf's %g with six significant digits: what std::ostream << float prints on the server.
  const auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general, 6);
  out.append(buf, r.ec == std::errc() ? r.ptr : buf);
}

void append_int(std::string& out, int v) {
  char buf[16];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, r.ptr);
}

SltMatrix translation(float x, float y, float z) {
  SltMatrix m = SltMatrix::Identity();
  m(0, 3) = x;
  m(1, 3) = y;
  m(2, 3) = z;
  return m;
}

SltMatrix rotated_at(float x, float y, float z, float rx_deg, float ry_deg, float rz_deg) {
  SltMatrix m = simspark_local_rotation(rx_deg, ry_deg, rz_deg);
  m(0, 3) = x;
  m(1, 3) = y;
  m(2, 3) = z;
  return m;
}

// Formats the scene graph, full or as an update, and keeps the per-node matrix cache.
class SceneWriter {
 public:
  SceneWriter(std::string& out, bool full, std::vector<SltMatrix>& sent)
      : out_(out), full_(full), sent_(sent) {}

  // Opens a transform node; the caller closes it with close().
  void transform(const SltMatrix& m) {
    constexpr float kPrecision = 0.005f;  // SparkMonitor::DescribeTransform
    bool write_matrix = full_;
    if (full_) {
      out_ += "(nd TRF";
      sent_.push_back(m);
    } else {
      out_ += "(nd";
      SltMatrix& old = sent_[next_];
      for (int i = 0; i < 16 && !write_matrix; ++i)
        write_matrix = std::fabs(old.data()[i] - m.data()[i]) > kPrecision;
      if (write_matrix) old = m;
    }
    ++next_;
    if (write_matrix) {
      out_ += " (SLT";
      for (int i = 0; i < 16; ++i) {
        out_ += ' ';
        append_float(out_, m.data()[i]);
      }
      out_ += ')';
      ++matrices_;
    }
  }

  void close() { out_ += ')'; }

  // An empty transform (flags, field lines, goal posts).
  void empty_transform(const SltMatrix& m) {
    transform(m);
    close();
  }

  void light(float ambient) {
    if (!full_) {
      out_ += "(nd)";
      return;
    }
    out_ += "(nd Light (setDiffuse 1 1 1 1) (setAmbient ";
    for (int i = 0; i < 3; ++i) {
      append_float(out_, ambient);
      out_ += ' ';
    }
    out_ += "1) (setSpecular 0.1 0.1 0.1 1))";
  }

  // A StaticMesh with its material list; materials are written only in a full state.
  template <std::invocable<std::string&> WriteMaterials>
  void static_mesh(bool transparent, std::string_view load, const Eigen::Vector3f& scale,
                   WriteMaterials&& write_materials) {
    out_ += "(nd StaticMesh";
    if (full_) {
      mesh_body(true, transparent, load, scale);
      out_ += "(resetMaterials";
      write_materials(out_);
      out_ += ')';
    }
    out_ += ')';
  }

  void static_mesh(bool transparent, std::string_view load, const Eigen::Vector3f& scale,
                   std::string_view materials) {
    static_mesh(transparent, load, scale, [&](std::string& o) {
      o += ' ';
      o += materials;
    });
  }

  // A single-material node (the server's SMN: spheres, capsules, boxes, the selection marker).
  void single_material_mesh(bool visible, bool transparent, std::string_view load,
                            const Eigen::Vector3f& scale, std::string_view material) {
    out_ += "(nd SMN";
    if (full_) {
      mesh_body(visible, transparent, load, scale);
      out_ += " (sMat ";
      out_ += material;
      out_ += ')';
    }
    out_ += ')';
  }

  std::size_t matrices() const { return matrices_; }

 private:
  void mesh_body(bool visible, bool transparent, std::string_view load, const Eigen::Vector3f& scale) {
    out_ += visible ? " (setVisible 1)" : " (setVisible 0)";
    if (transparent) out_ += " (setTransparent)";
    out_ += " (load ";
    out_ += load;
    out_ += ") (sSc ";
    append_float(out_, scale.x());
    out_ += ' ';
    append_float(out_, scale.y());
    out_ += ' ';
    append_float(out_, scale.z());
    out_ += ')';
  }

  std::string& out_;
  bool full_;
  std::vector<SltMatrix>& sent_;
  std::size_t next_ = 0;
  std::size_t matrices_ = 0;
};

Eigen::Vector3f uniform(float s) { return {s, s, s}; }

void write_goal(SceneWriter& w, float x, float rz_deg, std::string_view mesh, std::string_view colour) {
  w.transform(rotated_at(x, 0.0f, kGoalHalfHeight_m, 0.0f, 0.0f, rz_deg));
  w.transform(rotated_at(kGoalHalfDepth_m, 0.0f, -kGoalHalfHeight_m, 90.0f, 90.0f, 0.0f));
  w.static_mesh(true, mesh, Eigen::Vector3f(2.18f, 0.88f, 0.68f), [&](std::string& o) {
    o += " naogoalnet ";
    o += colour;
  });
  w.close();
  // Goal posts, bar and the two goal flags (collider and perceptor anchors, no visual).
  w.empty_transform(translation(0.0f, -1.07f, 0.0f));
  w.empty_transform(translation(0.0f, 1.07f, 0.0f));
  w.empty_transform(translation(-0.28f, 0.0f, 0.0f));
  w.empty_transform(translation(0.0f, 0.0f, 0.42f));
  w.empty_transform(translation(0.3f, 1.05f, 0.4f));
  w.empty_transform(translation(0.3f, -1.05f, 0.4f));
  w.close();
}

void write_static_scene(SceneWriter& w) {
  w.transform(translation(-10.0f, 10.0f, 10.0f));
  w.light(0.8f);
  w.close();
  w.transform(translation(10.0f, -10.0f, 10.0f));
  w.light(0.0f);
  w.close();

  w.transform(rotated_at(0.0f, 0.0f, 0.0f, 90.0f, 180.0f, 0.0f));
  w.static_mesh(false, "models/naosoccerfield.obj", Eigen::Vector3f(30.0f / 12.0f, 1.0f, 20.0f / 8.0f),
                "None_rcs-naofield.png");
  w.close();
  w.transform(rotated_at(0.0f, 0.0f, 0.0f, 90.0f, 180.0f, 0.0f));
  w.static_mesh(false, "models/skybox.obj", uniform(10.0f), [](std::string& o) {
    for (int i = 1; i <= 6; ++i) {
      o += " Material_skyrender_000";
      append_int(o, i);
      o += ".tif";
    }
  });
  w.close();

  write_goal(w, -(kFieldHalfLength_m + kGoalHalfDepth_m), 0.0f, "models/leftsoccergoal.obj", "yellow");
  write_goal(w, kFieldHalfLength_m + kGoalHalfDepth_m, 180.0f, "models/rightsoccergoal.obj", "sky-blue");

  const float side_length = kSideExt_m + 30.0f + 2.0f * kBorderLength_m;
  const float side_width = kSideExt_m + 20.0f + 2.0f * kBorderWidth_m;
  const float border_x = kFieldHalfLength_m + kBorderLength_m;
  const float border_y = kFieldHalfWidth_m + kBorderWidth_m;
  for (const float sx : {-1.0f, 1.0f}) {
    w.transform(translation(sx * border_x, 0.0f, 0.0f));
    w.single_material_mesh(true, false, "StdUnitBox", Eigen::Vector3f(kSideExt_m, side_width, kSideExt_m), "matGrey");
    w.close();
  }
  for (const float sy : {1.0f, -1.0f}) {
    w.transform(translation(0.0f, sy * border_y, 0.0f));
    w.single_material_mesh(true, false, "StdUnitBox", Eigen::Vector3f(side_length, kSideExt_m, kSideExt_m), "matGrey");
    w.close();
  }

  // Corner flags F1L, F2L, F1R, F2R.
  w.empty_transform(translation(-kFieldHalfLength_m, kFieldHalfWidth_m, 0.0f));
  w.empty_transform(translation(-kFieldHalfLength_m, -kFieldHalfWidth_m, 0.0f));
  w.empty_transform(translation(kFieldHalfLength_m, kFieldHalfWidth_m, 0.0f));
  w.empty_transform(translation(kFieldHalfLength_m, -kFieldHalfWidth_m, 0.0f));
  // Field lines: their end points live in the line nodes, the transforms stay at the origin.
  for (int i = 0; i < kFieldLineCount; ++i) w.empty_transform(SltMatrix::Identity());
}

// Writes the robot's team and number materials; before init the robot has neither.
struct RobotMaterials {
  const MonitorRobot& robot;

  void number(std::string& o) const {
    if (!robot.side) return;
    o += " matNum";
    append_int(o, robot.unum);
  }
  void team(std::string& o) const {
    if (!robot.side) return;
    o += *robot.side == TeamSide::Left ? " matLeft" : " matRight";
  }
  void type(std::string& o) const {
    o += " matType";
    append_int(o, robot.robot_type);
  }
};

void write_mesh_load(std::string& buf, std::string_view prefix, int robot_type) {
  buf.assign(prefix);
  append_int(buf, robot_type);
  buf += ".obj";
}

void write_robot(SceneWriter& w, const MonitorRobot& r, std::string& load) {
  const RobotMaterials mat{r};
  const SltMatrix mesh_rotation = simspark_local_rotation(-90.0f, 0.0f, 180.0f);
  const auto pose = [&](BodyId b) { return slt_from_pose(r.world_T_body[robot::index(b)]); };
  const auto sphere = [&](BodyId b, std::string_view material) {
    w.transform(pose(b));
    w.single_material_mesh(true, false, "StdUnitSphere", uniform(kJointSphereScale), material);
    w.close();
  };

  w.transform(SltMatrix::Identity());  // the robot's Space

  w.transform(pose(BodyId::Torso));
  w.transform(mesh_rotation);
  write_mesh_load(load, "models/naobody", r.robot_type);
  w.static_mesh(false, load, uniform(kTorsoMeshScale), [&](std::string& o) {
    mat.number(o);
    mat.team(o);
    mat.type(o);
    o += " naowhite";
  });
  w.close();
  w.transform(SltMatrix::Identity());  // AgentState's selection marker
  w.single_material_mesh(false, true, "StdUnitCylinder 1 1", Eigen::Vector3f(0.2f, 0.2f, 0.02f), "matSelect");
  w.close();
  w.close();

  w.transform(pose(BodyId::Neck));
  w.single_material_mesh(true, false, "StdCapsule 0.015 0.08", uniform(1.0f), "matDarkGrey");
  w.close();

  w.transform(pose(BodyId::Head));
  w.transform(mesh_rotation);
  w.static_mesh(false, "models/naohead.obj", uniform(kTorsoMeshScale), [&](std::string& o) {
    mat.team(o);
    o += " naoblack naogrey naowhite";
  });
  w.close();
  w.close();

  for (const char side : {'r', 'l'}) {
    const bool right = side == 'r';
    const BodyId shoulder = right ? BodyId::RShoulder : BodyId::LShoulder;
    sphere(shoulder, "matYellow");
    w.transform(pose(right ? BodyId::RUpperArm : BodyId::LUpperArm));
    write_mesh_load(load, right ? "models/rupperarm" : "models/lupperarm", r.robot_type);
    w.static_mesh(false, load, uniform(kUpperArmMeshScale), [&](std::string& o) {
      mat.team(o);
      mat.type(o);
      o += " naowhite";
    });
    w.close();
    sphere(right ? BodyId::RElbow : BodyId::LElbow, "matYellow");
    w.transform(pose(right ? BodyId::RLowerArm : BodyId::LLowerArm));
    w.static_mesh(false, right ? "models/rlowerarm.obj" : "models/llowerarm.obj", uniform(kLowerArmMeshScale),
                  [&](std::string& o) {
                    mat.team(o);
                    o += " naowhite";
                  });
    w.close();
  }

  const bool toes = r.robot_type == 4;
  const double foot_length_m = toes ? kTotalFootLength_m - kToeLength_m : kTotalFootLength_m;
  for (const char side : {'r', 'l'}) {
    const bool right = side == 'r';
    sphere(right ? BodyId::RHip1 : BodyId::LHip1, "matYellow");
    sphere(right ? BodyId::RHip2 : BodyId::LHip2, "matYellow");
    w.transform(pose(right ? BodyId::RThigh : BodyId::LThigh));
    w.static_mesh(false, right ? "models/rthigh.obj" : "models/lthigh.obj", uniform(kThighMeshScale),
                  [&](std::string& o) {
                    if (right) mat.number(o);  // the server numbers the right thigh only
                    mat.team(o);
                    o += " naowhite";
                  });
    w.close();
    w.transform(pose(right ? BodyId::RShank : BodyId::LShank));
    write_mesh_load(load, right ? "models/rshank" : "models/lshank", r.robot_type);
    w.static_mesh(false, load, uniform(kShankMeshScale), [&](std::string& o) {
      mat.team(o);
      mat.type(o);
      o += " naowhite";
    });
    w.close();
    sphere(right ? BodyId::RAnkle : BodyId::LAnkle, "matRed");
    const auto foot_materials = [&](std::string& o) {
      mat.team(o);
      o += " naowhite";
    };
    const std::string_view foot_mesh = right ? "models/rfoot.obj" : "models/lfoot.obj";
    w.transform(pose(right ? BodyId::RFoot : BodyId::LFoot));
    w.static_mesh(false, foot_mesh,
                  Eigen::Vector3f(kFootMeshScale, static_cast<float>(kFootMeshScale * (foot_length_m / kTotalFootLength_m)),
                                  kFootMeshScale),
                  foot_materials);
    w.close();
    if (toes) {
      // naolegtoe.rsg scales the foot mesh down to the toe box.
      w.transform(pose(right ? BodyId::RToe : BodyId::LToe));
      w.static_mesh(false, foot_mesh,
                    Eigen::Vector3f(kFootMeshScale, static_cast<float>(kFootMeshScale * (kToeLength_m / foot_length_m)),
                                    static_cast<float>(kFootMeshScale * (kToeHeight_m / kFootHeight_m))),
                    foot_materials);
      w.close();
    }
  }

  w.close();  // Space
}

// The bodies in the server's scene-graph order (nao_hetero.rsg: torso, neck and head, right arm,
// left arm, right leg, left leg; naolegtoe.rsg puts the toe after the foot).
constexpr std::array<BodyId, robot::kBodyCountNoToes> kSceneOrderNoToes{{
    BodyId::Torso, BodyId::Neck, BodyId::Head,
    BodyId::RShoulder, BodyId::RUpperArm, BodyId::RElbow, BodyId::RLowerArm,
    BodyId::LShoulder, BodyId::LUpperArm, BodyId::LElbow, BodyId::LLowerArm,
    BodyId::RHip1, BodyId::RHip2, BodyId::RThigh, BodyId::RShank, BodyId::RAnkle, BodyId::RFoot,
    BodyId::LHip1, BodyId::LHip2, BodyId::LThigh, BodyId::LShank, BodyId::LAnkle, BodyId::LFoot,
}};
constexpr std::array<BodyId, robot::kBodyCount> kSceneOrderToes{{
    BodyId::Torso, BodyId::Neck, BodyId::Head,
    BodyId::RShoulder, BodyId::RUpperArm, BodyId::RElbow, BodyId::RLowerArm,
    BodyId::LShoulder, BodyId::LUpperArm, BodyId::LElbow, BodyId::LLowerArm,
    BodyId::RHip1, BodyId::RHip2, BodyId::RThigh, BodyId::RShank, BodyId::RAnkle, BodyId::RFoot, BodyId::RToe,
    BodyId::LHip1, BodyId::LHip2, BodyId::LThigh, BodyId::LShank, BodyId::LAnkle, BodyId::LFoot, BodyId::LToe,
}};

}  // namespace

std::span<const robot::BodyId> monitor_body_order(int robot_type) {
  if (robot_type == 4) return kSceneOrderToes;
  return kSceneOrderNoToes;
}

std::optional<int> monitor_play_mode_number(PlayMode mode) {
  if (mode == PlayMode::Unknown) return std::nullopt;
  return static_cast<int>(mode) - static_cast<int>(PlayMode::BeforeKickOff);
}

SltMatrix slt_from_pose(const Eigen::Isometry3d& world_T_node) {
  return world_T_node.matrix().cast<float>();
}

SltMatrix simspark_local_rotation(float x_deg, float y_deg, float z_deg) {
  constexpr float kDegToRad = 3.14159265358979323846f / 180.0f;
  const auto rot = [](int axis, float deg) {
    const float a = deg * kDegToRad;
    const float c = std::cos(a);
    const float s = std::sin(a);
    SltMatrix m = SltMatrix::Identity();
    const int i = (axis + 1) % 3;
    const int j = (axis + 2) % 3;
    m(i, i) = c;
    m(i, j) = -s;
    m(j, i) = s;
    m(j, j) = c;
    return m;
  };
  return rot(0, x_deg) * rot(1, y_deg) * rot(2, z_deg);
}

bool MonitorWriter::structure_changed(const MonitorSnapshot& snapshot) const {
  if (snapshot.robots.size() != structure_.size()) return true;
  for (std::size_t i = 0; i < structure_.size(); ++i) {
    const MonitorRobot& r = snapshot.robots[i];
    if (!(structure_[i] == RobotKey{r.robot_type, r.unum, r.side})) return true;
  }
  return false;
}

void MonitorWriter::write_header(const MonitorGame& game, bool full_state, std::string& out) {
  out += '(';
  if (full_state) {
    sent_ = Sent{};
    for (const HeaderConstant& c : kHeaderConstants) {
      out += '(';
      out += c.name;
      out += ' ';
      append_float(out, c.value);
      out += ')';
    }
    out += "(play_modes";
    for (std::size_t i = static_cast<std::size_t>(PlayMode::BeforeKickOff); i < protocol::kPlayModeCount; ++i) {
      out += ' ';
      out += protocol::kPlayModeNames[i];
    }
    out += ')';
  }
  out += "(time ";
  append_float(out, static_cast<float>(game.game_time_s));
  out += ')';
  if (!sent_.team_left && !game.team_left.empty()) {
    out += "(team_left ";
    out += game.team_left.view();
    out += ')';
    sent_.team_left = true;
  }
  if (!sent_.team_right && !game.team_right.empty()) {
    out += "(team_right ";
    out += game.team_right.view();
    out += ')';
    sent_.team_right = true;
  }
  const auto changed_int = [&](std::string_view name, int value, std::optional<int>& last) {
    if (last == value) return;
    last = value;
    out += '(';
    out += name;
    out += ' ';
    append_int(out, value);
    out += ')';
  };
  changed_int("half", game.half, sent_.half);
  changed_int("score_left", game.score_left, sent_.score_left);
  changed_int("score_right", game.score_right, sent_.score_right);
  if (sent_.play_mode != game.play_mode) {
    sent_.play_mode = game.play_mode;
    if (const auto n = monitor_play_mode_number(game.play_mode)) {
      out += "(play_mode ";
      append_int(out, *n);
      out += ')';
    }
  }
  out += ')';
}

MonitorMessageKind MonitorWriter::write(const MonitorSnapshot& snapshot, bool full_state, std::string& out) {
  const bool full = full_state || !started_ || structure_changed(snapshot);
  out.clear();
  write_header(snapshot.game, full, out);
  if (full) {
    started_ = true;
    structure_.clear();
    for (const MonitorRobot& r : snapshot.robots) structure_.push_back({r.robot_type, r.unum, r.side});
    sent_matrix_.clear();
  }
  out += full ? "(RSG 0 1)(" : "(RDS 0 1)(";
  SceneWriter w(out, full, sent_matrix_);
  write_static_scene(w);
  w.transform(slt_from_pose(snapshot.world_T_ball));
  w.static_mesh(false, "models/soccerball.obj", uniform(0.042f), "soccerball_rcs-soccerball.png");
  w.close();
  for (const MonitorRobot& r : snapshot.robots) write_robot(w, r, load_buffer_);
  out += ')';
  last_matrix_count_ = w.matrices();
  return full ? MonitorMessageKind::FullState : MonitorMessageKind::Update;
}

}  // namespace strider::sim
