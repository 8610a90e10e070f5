// Parsing of trainer commands (the World-independent half of trainer.hpp), following the
// server's TrainerCommandParser: each top-level list is a predicate; its arguments are found by
// name among its sub-lists ((unum 1), (team Left), (pos x y z)), not by position.

#include <array>
#include <string_view>

#include "strider/common/units.hpp"
#include "strider/sim/trainer.hpp"

namespace strider::sim {
namespace {

using protocol::TeamSide;

// The sub-list of a predicate whose name is `name` (the server's Predicate::FindParameter).
std::optional<sexp::Node> find_parameter(const sexp::Node& predicate, std::string_view name) {
  bool first = true;
  for (const sexp::Node n : predicate.children()) {
    if (first) {  // the predicate's own name
      first = false;
      continue;
    }
    if (n.is_list() && n.head() == name) return n;
  }
  return std::nullopt;
}

// `count` numbers after the name of a sub-list, starting at child `from`.
template <std::size_t N>
bool read_numbers(const sexp::Node& list, std::size_t from, std::array<double, N>& out) {
  if (list.size() < from + N) return false;
  for (std::size_t i = 0; i < N; ++i) {
    const sexp::Node atom = list.child(from + i);
    if (!atom.is_atom() || sexp::to_double(atom, out[i])) return false;
  }
  return true;
}

std::optional<Eigen::Vector3d> read_vector(const std::optional<sexp::Node>& param) {
  std::array<double, 3> v{};
  if (!param || !read_numbers(*param, 1, v)) return std::nullopt;
  return Eigen::Vector3d(v[0], v[1], v[2]);
}

std::optional<int> read_int_parameter(const sexp::Node& predicate, std::string_view name) {
  const auto p = find_parameter(predicate, name);
  int v = 0;
  if (!p || p->size() < 2 || !p->child(1).is_atom() || sexp::to_int(p->child(1), v)) return std::nullopt;
  return v;
}

// The first argument of a predicate as an atom: (playMode PlayOn) -> "PlayOn".
std::optional<std::string_view> first_atom(const sexp::Node& predicate) {
  if (predicate.size() < 2 || !predicate.child(1).is_atom()) return std::nullopt;
  return predicate.child(1).text();
}

// The server's team index map: Left, Right and None (None names no robot).
std::optional<TeamSide> team_from_name(std::string_view name) {
  if (name == "Left") return TeamSide::Left;
  if (name == "Right") return TeamSide::Right;
  return std::nullopt;
}

// (unum N) (team T): both are needed to name a robot.
std::optional<TrainerAgent> read_agent(const sexp::Node& predicate) {
  const auto unum = read_int_parameter(predicate, "unum");
  const auto team = find_parameter(predicate, "team");
  if (!unum || !team || team->size() < 2 || !team->child(1).is_atom()) return std::nullopt;
  const auto side = team_from_name(team->child(1).text());
  if (!side) return std::nullopt;
  return TrainerAgent{*unum, *side};
}

// Parses one predicate. Returns false if it is a known command with bad arguments.
bool parse_agent(const sexp::Node& p, std::vector<TrainerCommand>& out) {
  const auto agent = read_agent(p);
  if (!agent) return false;
  AgentCommand c;
  c.agent = *agent;
  if (const auto pos = find_parameter(p, "pos")) {
    c.pos_world_p_torso_m = read_vector(pos);
    if (!c.pos_world_p_torso_m) return false;  // the server stops at a bad pos
  }
  bool ok = true;
  if (const auto move = find_parameter(p, "move")) {
    std::array<double, 4> v{};
    if (read_numbers(*move, 1, v)) {
      c.move_world_p_torso_m = Eigen::Vector3d(v[0], v[1], v[2]);
      // Trainer angle: 0 faces +y, -90 faces +x; heading: 0 faces +x.
      c.move_heading_rad = deg_to_rad(v[3] + 90.0);
    } else {
      ok = false;  // pos (already parsed) still applies, as on the server
    }
  }
  if (c.pos_world_p_torso_m || c.move_world_p_torso_m || ok) out.emplace_back(c);
  return ok;
}

bool parse_ball(const sexp::Node& p, std::vector<TrainerCommand>& out) {
  BallCommand c;
  bool ok = true;
  if (const auto pos = find_parameter(p, "pos")) {
    c.world_p_ball_m = read_vector(pos);
    ok = c.world_p_ball_m.has_value();
  }
  if (ok) {
    if (const auto vel = find_parameter(p, "vel")) {
      c.world_v_ball_m_s = read_vector(vel);
      ok = c.world_v_ball_m_s.has_value();
    }
  }
  if (c.world_p_ball_m || c.world_v_ball_m_s) out.emplace_back(c);
  return ok;
}

bool parse_play_mode(const sexp::Node& p, std::vector<TrainerCommand>& out) {
  const auto name = first_atom(p);
  if (!name) return false;
  const protocol::PlayMode mode = protocol::play_mode_from_name(*name);
  if (mode == protocol::PlayMode::Unknown) return false;
  out.emplace_back(PlayModeCommand{mode});
  return true;
}

bool parse_kick_off(const sexp::Node& p, std::vector<TrainerCommand>& out) {
  const auto name = first_atom(p);
  if (!name) return false;
  if (*name == "None") {
    out.emplace_back(KickOffCommand{TeamSide::Left});
    return true;
  }
  const auto side = team_from_name(*name);
  if (!side) return false;
  out.emplace_back(KickOffCommand{*side});
  return true;
}

bool parse_kill(const sexp::Node& p, std::vector<TrainerCommand>& out) {
  const auto agent = read_agent(p);  // without both, the server kills the selected robot: none here
  if (!agent) return false;
  out.emplace_back(KillCommand{*agent});
  return true;
}

bool parse_time(const sexp::Node& p, std::vector<TrainerCommand>& out) {
  double t = 0.0;
  if (p.size() < 2 || !p.child(1).is_atom() || sexp::to_double(p.child(1), t) || t < 0.0) return false;
  out.emplace_back(GameTimeCommand{t});
  return true;
}

bool parse_score(const sexp::Node& p, std::vector<TrainerCommand>& out) {
  const auto left = read_int_parameter(p, "left");
  const auto right = read_int_parameter(p, "right");
  if (!left || !right || *left < 0 || *right < 0) return false;
  out.emplace_back(ScoreCommand{*left, *right});
  return true;
}

}  // namespace

void parse_trainer_message(std::string_view message, sexp::Document& doc, std::vector<TrainerCommand>& out,
                           TrainerCounters& counters) {
  out.clear();
  if (const sexp::Error e = doc.parse(message); e) {
    if (e.code != sexp::ErrorCode::Empty) ++counters.malformed_messages;
    return;
  }
  for (const sexp::Node p : doc.root().children()) {
    if (!p.is_list()) {
      ++counters.unknown_commands;
      continue;
    }
    const std::string_view name = p.head();
    const std::size_t before = out.size();
    bool known = true;
    bool ok = true;
    if (name == "agent") {
      ok = parse_agent(p, out);
    } else if (name == "ball") {
      ok = parse_ball(p, out);
    } else if (name == "playMode") {
      ok = parse_play_mode(p, out);
    } else if (name == "kickOff") {
      ok = parse_kick_off(p, out);
    } else if (name == "dropBall") {
      out.emplace_back(DropBallCommand{});
    } else if (name == "kill") {
      ok = parse_kill(p, out);
    } else if (name == "reqfullstate") {
      out.emplace_back(RequestFullStateCommand{});
    } else if (name == "time") {
      ok = parse_time(p, out);
    } else if (name == "score") {
      ok = parse_score(p, out);
    } else if (name == "killsim") {
      out.emplace_back(KillSimCommand{});
    } else {
      known = false;
    }
    if (!known) {
      ++counters.unknown_commands;
    } else if (!ok) {
      ++counters.rejected_commands;
    }
    counters.commands += static_cast<std::uint32_t>(out.size() - before);
  }
}

}  // namespace strider::sim
