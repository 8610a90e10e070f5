#include "strider/scenario/server_world.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <vector>

#include <Eigen/Geometry>

#include "strider/common/frames.hpp"
#include "strider/common/units.hpp"
#include "strider/net/connection.hpp"
#include "strider/protocol/effector_writer.hpp"
#include "strider/protocol/perception_decoder.hpp"
#include "strider/sexp/sexp.hpp"
#include "strider/sim/monitor.hpp"

namespace strider::scenario {

namespace {

// Game times of the monitor header (six significant digits) and of the GS (two decimals) agree
// to this.
constexpr double kTimeMatch_s = 0.006;
// Torso centre above the ground at the zero pose with the soles 5 mm up (embedded_world.cpp).
constexpr double kZeroPoseTorsoHeight_m = 0.39;
// Held this high while the joints go to 0, so that no foot touches the ground.
constexpr double kHoldTorsoHeight_m = 0.5;
constexpr double kZeroPoseGain_1_s = 20.0;  // joint speed per rad of angle while held
constexpr double kWakeSpeed_rad_s = 0.01;   // added to every joint for one cycle: 0.2 mrad
// On loopback a cycle's monitor message follows its perception within a millisecond or two.
constexpr double kSkippedCycleWait_s = 0.02;
// Perceptions answered after the init before the number must have come (both servers: 2).
constexpr int kMaxInitRounds = 10;

bool is_nd(const sexp::Node& n) { return n.is_list() && n.head() == "nd"; }

// The list children of a node named "nd" (its child scene nodes), in order.
void nd_children(const sexp::Node& node, std::vector<sexp::Node>& out) {
  out.clear();
  for (const sexp::Node c : node.children())
    if (is_nd(c)) out.push_back(c);
}

// The (SLT m0..m15) of a node, if it has one.
std::optional<Eigen::Isometry3d> slt_of(const sexp::Node& node) {
  for (const sexp::Node c : node.children()) {
    if (!c.is_list() || c.head() != "SLT") continue;
    if (c.size() != 17) return std::nullopt;
    Eigen::Matrix4d m;
    for (int i = 0; i < 16; ++i) {
      double v = 0.0;
      if (sexp::to_double(c.child(static_cast<std::size_t>(i) + 1), v)) return std::nullopt;
      m.data()[i] = v;  // column-major, as SimSpark writes it
    }
    Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
    // Printed with six digits: re-orthonormalise the rotation.
    t.linear() = Eigen::Quaterniond(Eigen::Matrix3d(m.topLeftCorner<3, 3>())).normalized().toRotationMatrix();
    t.translation() = m.block<3, 1>(0, 3);
    return t;
  }
  return std::nullopt;
}

// Searches a subtree for (load models/naobody...) and (resetMaterials matNum<N> matLeft|matRight).
struct TorsoMark {
  bool torso = false;
  std::optional<int> unum;
  std::optional<protocol::TeamSide> side;
};
void find_torso_mark(const sexp::Node& node, TorsoMark& mark, int depth = 0) {
  if (depth > 4) return;
  for (const sexp::Node c : node.children()) {
    if (!c.is_list()) continue;
    const std::string_view h = c.head();
    if (h == "load" && c.size() >= 2 && c.child(1).is_atom() && c.child(1).text().starts_with("models/naobody")) {
      mark.torso = true;
    } else if (h == "resetMaterials") {
      for (const sexp::Node a : c.children()) {
        if (!a.is_atom()) continue;
        const std::string_view t = a.text();
        if (t.starts_with("matNum") && t.size() > 6) {
          int n = 0;
          if (!sexp::parse_int(t.substr(6), 0, n)) mark.unum = n;
        } else if (t == "matLeft") {
          mark.side = protocol::TeamSide::Left;
        } else if (t == "matRight") {
          mark.side = protocol::TeamSide::Right;
        }
      }
    } else if (h == "nd") {
      find_torso_mark(c, mark, depth + 1);
    }
  }
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// MonitorTruthReader

struct MonitorTruthReader::Impl {
  const robot::RobotModel* model;
  sexp::Document doc{sexp::Limits{.max_depth = 32, .max_nodes = 1u << 18, .max_bytes = 1u << 24}};
  int unum = 0;
  protocol::TeamSide side = protocol::TeamSide::Left;
  // Where the robot is in the scene (index of its node among the scene's top-level nodes) and
  // how many body nodes it has.
  std::optional<std::size_t> robot_node;
  std::size_t body_nodes = 0;
  std::array<Eigen::Isometry3d, robot::kBodyCount> world_T_body_simspark{};
  bool all_bodies = false;
  double game_time_s = 0.0;
  bool full_state = false;
  std::vector<sexp::Node> top, bodies, inner;
  // The ball's node among the top-level ones, and the other robots' torsos.
  std::optional<std::size_t> ball_node;
  Eigen::Vector3d world_p_ball_m = Eigen::Vector3d::Zero();
  struct Other {
    std::size_t node = 0, torso_index = 0;
    GroundTruth::OtherRobot robot;
  };
  std::vector<Other> others;

  explicit Impl(const robot::RobotModel& m) : model(&m) { world_T_body_simspark.fill(Eigen::Isometry3d::Identity()); }

  bool read(std::string_view message) {
    if (doc.parse(message)) return false;
    const sexp::Node root = doc.root();
    // ((header...))(RSG|RDS 0 1)((nd ...) ...)
    std::optional<sexp::Node> header, scene;
    std::optional<bool> full;
    for (const sexp::Node c : root.children()) {
      if (!c.is_list()) continue;
      const std::string_view h = c.head();
      if (h == "RSG") full = true;
      else if (h == "RDS") full = false;
      else if (!header && !full) header = c;
      else if (full && !scene) scene = c;
    }
    if (!header || !full || !scene) return false;
    for (const sexp::Node item : header->children()) {
      if (item.is_list() && item.head() == "time" && item.size() >= 2) {
        double t = 0.0;
        if (!sexp::to_double(item.child(1), t)) game_time_s = t;
      }
    }
    full_state = *full;
    nd_children(*scene, top);
    if (full_state) locate_robot();
    read_ball_and_others();
    if (!robot_node || *robot_node >= top.size()) return true;
    nd_children(top[*robot_node], bodies);
    if (bodies.size() != body_nodes) return true;
    const auto order = sim::monitor_body_order(model->type.type);
    for (std::size_t i = 0; i < bodies.size(); ++i) {
      if (const auto t = slt_of(bodies[i])) {
        const std::size_t b = all_bodies ? robot::index(order[i]) : robot::index(robot::BodyId::Torso);
        if (all_bodies || i == torso_index) world_T_body_simspark[b] = *t;
      }
    }
    return true;
  }

  std::size_t torso_index = 0;

  // Finds the followed robot in a full state: a top-level node one of whose children is a
  // torso marked with the robot's number and side; and the ball and the other robots.
  void locate_robot() {
    robot_node.reset();
    ball_node.reset();
    others.clear();
    all_bodies = false;
    for (std::size_t i = 0; i < top.size(); ++i) {
      if (is_ball(top[i])) ball_node = i;
      nd_children(top[i], inner);
      for (std::size_t j = 0; j < inner.size(); ++j) {
        TorsoMark mark;
        find_torso_mark(inner[j], mark);
        if (!mark.torso) continue;
        if (mark.unum != unum || mark.side != side) {
          if (others.size() < GroundTruth::kMaxOtherRobots)
            others.push_back({i, j, {mark.side.value_or(protocol::TeamSide::Left), mark.unum.value_or(0), {}}});
          break;
        }
        robot_node = i;
        body_nodes = inner.size();
        torso_index = j;
        all_bodies = j == 0 && inner.size() == sim::monitor_body_order(model->type.type).size() &&
                     model->body_count() == inner.size();
        break;
      }
    }
  }

  // A top-level node whose mesh is the ball's.
  static bool is_ball(const sexp::Node& node) {
    for (const sexp::Node c : node.children()) {
      if (!c.is_list() || c.head() != "nd") continue;
      for (const sexp::Node d : c.children())
        if (d.is_list() && d.head() == "load" && d.size() >= 2 && d.child(1).is_atom() &&
            d.child(1).text() == "models/soccerball.obj")
          return true;
    }
    return false;
  }

  void read_ball_and_others() {
    if (ball_node && *ball_node < top.size())
      if (const auto t = slt_of(top[*ball_node])) world_p_ball_m = t->translation();
    for (Other& o : others) {
      if (o.node >= top.size()) continue;
      nd_children(top[o.node], inner);
      if (o.torso_index >= inner.size()) continue;
      if (const auto t = slt_of(inner[o.torso_index])) o.robot.world_p_torso_m = t->translation();
    }
  }

  void fill(GroundTruth& out) const {
    out.has_ball = ball_node.has_value();
    out.world_p_ball_m = world_p_ball_m;
    out.other_count = others.size();
    for (std::size_t i = 0; i < others.size(); ++i) out.others[i] = others[i].robot;
    const Eigen::Matrix3d simspark_R_strider = simspark_R_robot();
    const Eigen::Isometry3d& torso = world_T_body_simspark[robot::index(robot::BodyId::Torso)];
    out.world_p_torso_m = torso.translation();
    out.world_R_torso = torso.linear() * simspark_R_strider;
    out.body_count = 0;
    out.has_com = false;
    if (!all_bodies) return;
    out.body_count = model->body_count();
    Eigen::Vector3d com = Eigen::Vector3d::Zero();
    for (std::size_t i = 0; i < out.body_count; ++i) {
      out.world_p_body_m[i] = world_T_body_simspark[i].translation();
      com += model->bodies[i].mass_kg * out.world_p_body_m[i];
    }
    out.world_p_com_m = com / model->total_mass_kg;
    out.has_com = true;
  }
};

MonitorTruthReader::MonitorTruthReader(const robot::RobotModel& model) : impl_(std::make_unique<Impl>(model)) {}
MonitorTruthReader::~MonitorTruthReader() = default;
MonitorTruthReader::MonitorTruthReader(MonitorTruthReader&&) noexcept = default;
MonitorTruthReader& MonitorTruthReader::operator=(MonitorTruthReader&&) noexcept = default;

void MonitorTruthReader::set_robot(int unum, protocol::TeamSide side) {
  impl_->unum = unum;
  impl_->side = side;
  impl_->robot_node.reset();
}
bool MonitorTruthReader::read(std::string_view message) { return impl_->read(message); }
bool MonitorTruthReader::last_was_full_state() const { return impl_->full_state; }
double MonitorTruthReader::game_time_s() const { return impl_->game_time_s; }
bool MonitorTruthReader::has_robot() const { return impl_->robot_node.has_value(); }
void MonitorTruthReader::fill(GroundTruth& out) const { impl_->fill(out); }

// ---------------------------------------------------------------------------------------------
// ServerWorld

struct ServerWorld::Links {
  net::Connection agent;
  net::Connection monitor;
  protocol::PerceptionDecoder decoder;
  protocol::EffectorWriter writer;
  MonitorTruthReader reader;
  std::string text;

  Links(const robot::RobotModel& model, const ServerWorldOptions& o)
      : agent(o.host, o.agent_port, net::ConnectionOptions{.connect_timeout_s = o.timeout_s, .read_timeout_s = o.timeout_s}),
        monitor(o.host, o.monitor_port,
                net::ConnectionOptions{.connect_timeout_s = o.timeout_s, .read_timeout_s = o.timeout_s}),
        reader(model) {}
};

ServerWorld::ServerWorld(const robot::RobotModel& model, const ServerWorldOptions& options)
    : model_(model), options_(options), links_(std::make_unique<Links>(model, options)) {
  Links& l = *links_;
  l.reader.read(l.monitor.receive());  // the full state a new monitor gets at once
  protocol::EffectorCommand hello;
  hello.scene = protocol::SceneRequest{};
  hello.scene->rsg_path.assign("rsg/agent/nao/nao_hetero.rsg");
  hello.scene->robot_type = model.type.type;
  send_agent(hello);
  receive_perception();
  protocol::EffectorCommand init;
  init.init = protocol::InitRequest{};
  init.init->unum = 0;
  init.init->team_name.assign(options.team);
  init.syn = true;
  send_agent(init);
  // Both servers step a cycle or two without waiting once a robot is built, and announce the
  // number in the second perception after the init (rcssserver3d: about 1 s apart while it
  // builds the robot). So: read until the agent port is quiet, and answer the newest perception
  // with (syn) until one carries the number; never two (syn) for one perception.
  std::optional<int> unum;
  std::optional<protocol::TeamSide> side;
  const auto note = [&](std::string_view frame) {
    decode(frame);
    if (perception_.game.unum) unum = perception_.game.unum;
    if (perception_.game.team_side) side = perception_.game.team_side;
  };
  for (int round = 0; round < kMaxInitRounds; ++round) {
    note(l.agent.receive(options.timeout_s));
    l.agent.receive_until_silent(options.sync_catch_up_s, 199, note);
    if (unum && side) break;
    protocol::EffectorCommand syn;
    syn.syn = true;
    send_agent(syn);
  }
  if (!unum || !side)
    throw std::runtime_error("ServerWorld: the server at " + l.agent.peer() + " gave the robot no number within " +
                             std::to_string(kMaxInitRounds) + " cycles (its team may be full, or its robot type over the "
                             "server's limits)");
  unum_ = *unum;
  side_ = *side;
  l.reader.set_robot(unum_, side_);
  // The monitor messages of those cycles (the server waits for us now), then a full state.
  for (;;) {
    try {
      l.reader.read(l.monitor.receive(0.05));
    } catch (const net::NetError& e) {
      if (e.kind() != net::NetErrorKind::Timeout) throw;
      break;
    }
  }
  trainer("(reqfullstate)");
  protocol::EffectorCommand idle;
  idle.syn = true;
  step(idle);
  if (!l.reader.has_robot())
    throw std::runtime_error("ServerWorld: robot " + std::to_string(unum_) + " is not in the monitor's scene at " +
                             l.monitor.peer());
}

ServerWorld::~ServerWorld() {
  try {
    trainer("(kill " + agent_selector().substr(7) + ")");  // "(kill (unum N) (team T))"
  } catch (...) {  // the server may be gone already
  }
}

std::string ServerWorld::agent_selector() const {
  return std::string("(agent (unum ") + std::to_string(unum_) + ") (team " +
         (side_ == protocol::TeamSide::Left ? "Left" : "Right") + ")";
}

void ServerWorld::trainer(std::string_view commands) { links_->monitor.send(commands); }

void ServerWorld::send_agent(const protocol::EffectorCommand& command) {
  std::string_view text;
  if (links_->writer.write(command, text)) throw std::runtime_error("ServerWorld: cannot write the agent's command");
  links_->agent.send(text);
}

void ServerWorld::receive_perception() { decode(links_->agent.receive()); }

void ServerWorld::decode(std::string_view frame) {
  if (const auto err = links_->decoder.decode(frame, perception_))
    throw std::runtime_error("ServerWorld: cannot decode a perception from " + links_->agent.peer() + " (byte " +
                             std::to_string(err.offset) + ": " + std::string(err.message) + "): " +
                             std::string(frame.substr(err.offset > 80 ? err.offset - 80 : 0, 160)));
}

void ServerWorld::read_truth() {
  Links& l = *links_;
  const double t = perception_.game.game_time_s;
  bool matched = false;
  for (;;) {
    std::string_view frame;
    try {
      // A server that has skipped a cycle once (monitor every 0.04 s) is waited for briefly.
      frame = l.monitor.receive(stale_ > 0 ? std::min(options_.monitor_wait_s, kSkippedCycleWait_s) : options_.monitor_wait_s);
    } catch (const net::NetError& e) {
      if (e.kind() != net::NetErrorKind::Timeout) throw;
      break;
    }
    if (!l.reader.read(frame)) continue;
    if (std::abs(l.reader.game_time_s() - t) < kTimeMatch_s) {
      matched = true;
      break;
    }
    if (l.reader.game_time_s() > t + kTimeMatch_s) break;  // a later cycle: the server is ahead
  }
  if (!matched) ++stale_;
  l.reader.fill(truth_);
  truth_.time_s = perception_.sim_time_s;
}

void ServerWorld::step(const protocol::EffectorCommand& command) {
  if (options_.exact_truth) trainer("(reqfullstate)");
  protocol::EffectorCommand c = command;
  c.syn = true;
  send_agent(c);
  receive_perception();
  read_truth();
}

void ServerWorld::place(double x_m, double y_m, double yaw_rad) {
  trainer("(time 0)(playMode PlayOn)");
  // (move ... ang): ang 0 faces +y, -90 faces +x (FACTS.md).
  const double ang_deg = rad_to_deg(yaw_rad) - 90.0;
  char move[160];
  const auto move_to = [&](double z_m) {
    std::snprintf(move, sizeof move, "%s (move %.6f %.6f %.6f %.4f))", agent_selector().c_str(), x_m, y_m, z_m,
                  ang_deg);
    trainer(move);
  };
  protocol::EffectorCommand c;
  const int hold = static_cast<int>(std::lround(kPlaceHold_s / kCycle_s));
  for (int i = 0; i < hold; ++i) {
    move_to(kHoldTorsoHeight_m);
    // A robot at rest is frozen by ODE's auto-disable, and teleports do not wake it (FACTS.md):
    // the first cycle's speeds are never all zero, which wakes it.
    for (std::size_t j = 0; j < model_.joint_count(); ++j)
      c.set_speed(joint_at(j), -kZeroPoseGain_1_s * perception_.joint_angle_rad[j] + (i == 0 ? kWakeSpeed_rad_s : 0.0));
    step(c);
  }
  // Joint speeds 0 (they persist on the server), two cycles for the latency, then down.
  for (std::size_t j = 0; j < model_.joint_count(); ++j) c.set_speed(joint_at(j), 0.0);
  for (int i = 0; i < 2; ++i) {
    move_to(kHoldTorsoHeight_m);
    step(c);
  }
  move_to(kZeroPoseTorsoHeight_m);
  step(c);
}

void ServerWorld::set_play_mode(protocol::PlayMode mode) {
  trainer("(playMode " + std::string(protocol::play_mode_name(mode)) + ")");
}

void ServerWorld::push_torso(const Eigen::Vector3d&) {
  throw std::runtime_error(
      "push_torso: a SimSpark server cannot push a robot (its trainer commands agent pos/move teleport it with the "
      "velocities zeroed, and it has no force or velocity command); run push scenarios on the embedded world");
}

void ServerWorld::place_ball(const Eigen::Vector3d& world_p_ball_m) {
  char ball[128];
  std::snprintf(ball, sizeof ball, "(ball (pos %.4f %.4f %.4f) (vel 0 0 0))", world_p_ball_m.x(), world_p_ball_m.y(),
                world_p_ball_m.z());
  trainer(ball);
}

}  // namespace strider::scenario
