#include "strider/protocol/perception_decoder.hpp"

#include <cstddef>
#include <optional>

#include "strider/common/frames.hpp"
#include "strider/common/units.hpp"

namespace strider::protocol {

namespace {

using sexp::Error;
using sexp::ErrorCode;
using sexp::kOk;
using sexp::Node;

// A known perceptor whose fields are not the expected shape.
constexpr Error malformed(std::size_t offset, std::string_view message) {
  return Error{ErrorCode::Malformed, offset, message};
}
constexpr Error missing(std::size_t offset, std::string_view message) { return malformed(offset, message); }

// (name ...) sub-list of node with the given head, searched among children 1..n.
bool find_field(Node list, std::string_view name, Node& field) {
  bool first = true;
  for (Node c : list.children()) {
    if (first) {
      first = false;
      continue;
    }
    if (c.is_list() && c.head() == name) {
      field = c;
      return true;
    }
  }
  return false;
}

// Reads the numbers at children [1, 1 + count) of a field like (rt 1 2 3).
template <std::size_t Count>
Error read_numbers(Node field, std::array<double, Count>& out) {
  if (field.size() != Count + 1) return missing(field.offset(), "wrong number of values");
  std::size_t k = 0;
  bool first = true;
  for (Node c : field.children()) {
    if (first) {
      first = false;
      continue;
    }
    if (const auto err = sexp::to_double(c, out[k++])) return err;
  }
  return kOk;
}

Error read_vector_field(Node list, std::string_view name, std::array<double, 3>& out,
                        std::string_view missing_message) {
  Node field;
  if (!find_field(list, name, field)) return missing(list.offset(), missing_message);
  return read_numbers<3>(field, out);
}

Eigen::Vector3d to_vec(const std::array<double, 3>& v) { return {v[0], v[1], v[2]}; }

// The atom value of (n NAME).
Error read_name(Node list, std::string_view& name) {
  Node field;
  if (!find_field(list, "n", field) || field.size() != 2 || field.child(1).is_list())
    return missing(list.offset(), "missing (n NAME)");
  name = field.child(1).text();
  return kOk;
}

Error read_polar(Node pol, Polar& out) {
  if (!pol.is_list() || pol.head() != "pol") return missing(pol.offset(), "expected (pol d h v)");
  std::array<double, 3> v{};
  if (const auto err = read_numbers<3>(pol, v)) return err;
  out.distance_m = v[0];
  out.horizontal_rad = deg_to_rad(v[1]);
  out.vertical_rad = deg_to_rad(v[2]);
  return kOk;
}

// An object with one polar child: (F1L (pol d h v)) or (B (pol d h v)).
Error read_single_polar(Node obj, Polar& out) {
  if (obj.size() != 2) return missing(obj.offset(), "expected one (pol d h v)");
  return read_polar(obj.child(1), out);
}

void reset(Perception& p) {
  p.has_time = false;
  p.has_game_state = false;
  p.game = GameState{};
  p.has_gyro = false;
  p.has_accel = false;
  p.joint_angle_rad.fill(0.0);
  p.joint_present.fill(false);
  for (auto& f : p.foot) f.contact = false;
  auto& v = p.vision;
  v.present = false;
  v.landmark_seen.fill(false);
  v.ball_seen = false;
  v.player_count = 0;
  v.line_count = 0;
  v.order_count = 0;
  v.order_overflowed = false;
  v.overflow_count = 0;
  p.heard_count = 0;
  p.world_p_torso_m.reset();
  p.world_yaw_rad.reset();
  p.counters = DecodeCounters{};
}

void push_order(Vision& v, SeenKind kind, std::size_t index) {
  if (v.order_overflowed) return;
  if (v.order_count == kMaxSeenItems) {
    v.order_overflowed = true;
    v.order_count = 0;
    return;
  }
  v.order[v.order_count++] = SeenRef{kind, static_cast<std::uint8_t>(index)};
}

Error decode_time(Node list, Perception& p) {
  Node now;
  if (!find_field(list, "now", now) || now.size() != 2) return missing(list.offset(), "missing (now T)");
  if (const auto err = sexp::to_double(now.child(1), p.sim_time_s)) return err;
  p.has_time = true;
  return kOk;
}

Error decode_game_state(Node list, Perception& p) {
  GameState& g = p.game;
  bool first = true;
  for (Node f : list.children()) {
    if (first) {
      first = false;
      continue;
    }
    if (!f.is_list() || f.size() != 2 || f.child(1).is_list()) {
      ++p.counters.unknown_names;
      continue;
    }
    const std::string_view key = f.head();
    const Node value = f.child(1);
    if (key == "t") {
      if (const auto err = sexp::to_double(value, g.game_time_s)) return err;
    } else if (key == "pm") {
      g.play_mode = play_mode_from_name(value.text());
      if (g.play_mode == PlayMode::Unknown) ++p.counters.unknown_names;
    } else if (key == "sl") {
      if (const auto err = sexp::to_int(value, g.score_left)) return err;
    } else if (key == "sr") {
      if (const auto err = sexp::to_int(value, g.score_right)) return err;
    } else if (key == "unum") {
      int unum = 0;
      if (const auto err = sexp::to_int(value, unum)) return err;
      g.unum = unum;
    } else if (key == "team") {
      if (value.text() == "left") {
        g.team_side = TeamSide::Left;
      } else if (value.text() == "right") {
        g.team_side = TeamSide::Right;
      } else {
        return malformed(value.offset(), "team side must be left or right");
      }
    } else {
      ++p.counters.unknown_names;
    }
  }
  p.has_game_state = true;
  return kOk;
}

// The joint of an HJ name (hj1 hj2, laj1-4, raj1-4, llj1-7, rlj1-7) without a table search.
std::optional<JointId> joint_from_hj_name(std::string_view n) {
  if (n.size() == 3 && n[0] == 'h' && n[1] == 'j') {
    if (n[2] == '1') return JointId::HeadYaw;
    if (n[2] == '2') return JointId::HeadPitch;
    return std::nullopt;
  }
  if (n.size() != 4 || n[2] != 'j' || n[3] < '1' || n[3] > '7') return std::nullopt;
  const auto d = static_cast<std::size_t>(n[3] - '1');
  const bool left = n[0] == 'l';
  if (!left && n[0] != 'r') return std::nullopt;
  if (n[1] == 'a') {
    if (d >= 4) return std::nullopt;
    return joint_at(index(left ? JointId::LShoulderPitch : JointId::RShoulderPitch) + d);
  }
  if (n[1] != 'l') return std::nullopt;
  if (d == 6) return left ? JointId::LToe : JointId::RToe;
  return joint_at(index(left ? JointId::LHipYawPitch : JointId::RHipYawPitch) + d);
}

// The (key value) fields of a perceptor such as (HJ (n hj1) (ax 1.00)), in one pass.
template <typename OnField>
Error for_each_field(Node list, OnField&& on_field) {
  bool first = true;
  for (Node f : list.children()) {
    if (first) {
      first = false;
      continue;
    }
    if (!f.is_list()) continue;
    if (const auto err = on_field(f.head(), f)) return err;
  }
  return kOk;
}

Error decode_hinge(Node list, Perception& p) {
  std::string_view name;
  bool has_ax = false;
  double deg = 0.0;
  const auto err = for_each_field(list, [&](std::string_view key, Node f) -> Error {
    if (key == "n" && f.size() == 2 && f.child(1).is_atom()) {
      name = f.child(1).text();
    } else if (key == "ax") {
      if (f.size() != 2) return missing(f.offset(), "expected (ax DEG)");
      has_ax = true;
      return sexp::to_double(f.child(1), deg);
    }
    return kOk;
  });
  if (err) return err;
  if (name.empty()) return missing(list.offset(), "missing (n NAME)");
  if (!has_ax) return missing(list.offset(), "missing (ax DEG)");
  const auto joint = joint_from_hj_name(name);
  if (!joint) {
    ++p.counters.unknown_joints;
    return kOk;
  }
  p.joint_angle_rad[index(*joint)] = deg_to_rad(deg);
  p.joint_present[index(*joint)] = true;
  return kOk;
}

Error decode_force(Node list, Perception& p) {
  std::string_view name;
  if (const auto err = read_name(list, name)) return err;
  std::array<double, 3> c{}, f{};
  if (const auto err = read_vector_field(list, "c", c, "missing (c x y z)")) return err;
  if (const auto err = read_vector_field(list, "f", f, "missing (f x y z)")) return err;
  for (std::size_t i = 0; i < kFootSensorCount; ++i) {
    if (kFootSensorNames[i] == name) {
      FootContact& fc = p.foot[i];
      fc.contact = true;
      fc.foot_p_contact_m = from_simspark_body(to_vec(c));
      fc.force_n = from_simspark_body(to_vec(f));
      return kOk;
    }
  }
  ++p.counters.unknown_names;
  return kOk;
}

Error decode_mypos(Node list, Perception& p) {
  std::array<double, 3> v{};
  if (const auto err = read_numbers<3>(list, v)) return err;
  p.world_p_torso_m = to_vec(v);
  return kOk;
}

Error decode_myorien(Node list, Perception& p) {
  std::array<double, 1> v{};
  if (const auto err = read_numbers<1>(list, v)) return err;
  p.world_yaw_rad = deg_to_rad(v[0]);
  return kOk;
}

Error decode_player(Node obj, Perception& p) {
  Vision& v = p.vision;
  if (v.player_count >= kMaxSeenPlayers) {
    ++v.overflow_count;
    ++p.counters.dropped;
    return kOk;
  }
  SeenPlayer& pl = v.players[v.player_count];
  pl.team.clear();
  pl.id.reset();
  pl.part_seen.fill(false);
  bool first = true;
  for (Node f : obj.children()) {
    if (first) {
      first = false;
      continue;
    }
    if (!f.is_list() || f.size() < 2) {
      ++p.counters.unknown_names;
      continue;
    }
    const std::string_view key = f.head();
    if (key == "team") {
      if (f.child(1).is_list()) return missing(f.offset(), "expected (team NAME)");
      if (!pl.team.assign(f.child(1).text())) ++p.counters.truncated_texts;
    } else if (key == "id") {
      int id = 0;
      if (const auto err = sexp::to_int(f.child(1), id)) return err;
      pl.id = id;
    } else {
      bool known = false;
      for (std::size_t b = 0; b < kBodyPartCount; ++b) {
        if (kBodyPartNames[b] == key) {
          if (const auto err = read_single_polar(f, pl.part[b])) return err;
          pl.part_seen[b] = true;
          known = true;
          break;
        }
      }
      if (!known) ++p.counters.unknown_names;
    }
  }
  push_order(v, SeenKind::Player, v.player_count);
  ++v.player_count;
  return kOk;
}

// One object of a See: (B ...), (L ...), (P ...), a landmark, mypos, myorien.
Error decode_seen(Node obj, std::string_view name, Perception& p) {
  Vision& v = p.vision;
  if (name == "B") {
    if (const auto err = read_single_polar(obj, v.ball)) return err;
    v.ball_seen = true;
    push_order(v, SeenKind::Ball, 0);
  } else if (name == "L") {
    if (obj.size() != 3) return missing(obj.offset(), "expected (L (pol ...) (pol ...))");
    if (v.line_count >= kMaxSeenLines) {
      ++v.overflow_count;
      ++p.counters.dropped;
      return kOk;
    }
    SeenLine& line = v.lines[v.line_count];
    if (const auto err = read_polar(obj.child(1), line.begin)) return err;
    if (const auto err = read_polar(obj.child(2), line.end)) return err;
    push_order(v, SeenKind::Line, v.line_count);
    ++v.line_count;
  } else if (name == "P") {
    if (const auto err = decode_player(obj, p)) return err;
  } else if (name == "mypos") {
    if (const auto err = decode_mypos(obj, p)) return err;
  } else if (name == "myorien") {
    if (const auto err = decode_myorien(obj, p)) return err;
  } else {
    bool known = false;
    for (std::size_t i = 0; i < kLandmarkCount; ++i) {
      if (kLandmarkNames[i] == name) {
        if (const auto err = read_single_polar(obj, v.landmark[i])) return err;
        v.landmark_seen[i] = true;
        push_order(v, SeenKind::Landmark, i);
        known = true;
        break;
      }
    }
    if (!known) ++p.counters.unknown_names;
  }
  return kOk;
}

Error decode_vision(Node list, Perception& p) {
  Vision& v = p.vision;
  v.present = true;
  bool first = true;
  for (Node obj : list.children()) {
    if (first) {
      first = false;
      continue;
    }
    if (!obj.is_list()) {
      ++p.counters.unknown_names;
      continue;
    }
    const std::string_view name = obj.head();
    if (const Error err = decode_seen(obj, name, p); err) {
      if (err.code != sexp::ErrorCode::BadNumber) return err;
      ++p.counters.bad_seen_numbers;  // this object only: it is not marked seen
    }
  }
  return kOk;
}

// (hear TEAM TIME self|DIR MESSAGE) (0.7.x), or the older (hear TIME self|DIR MESSAGE).
Error decode_hear(Node list, Perception& p) {
  const std::size_t n = list.size();
  if (n != 4 && n != 5) return missing(list.offset(), "expected (hear [TEAM] TIME self|DIR MESSAGE)");
  for (Node c : list.children())
    if (c.is_list()) return missing(c.offset(), "hear takes atoms only");
  if (p.heard_count >= kMaxHeard) {
    ++p.counters.dropped;
    return kOk;
  }
  HeardMessage& h = p.heard[p.heard_count];
  std::size_t k = 1;
  h.team.clear();
  if (n == 5 && !h.team.assign(list.child(k++).text())) ++p.counters.truncated_texts;
  if (const auto err = sexp::to_double(list.child(k++), h.game_time_s)) return err;
  const Node dir = list.child(k++);
  if (dir.text() == "self") {
    h.direction_rad.reset();
  } else {
    double deg = 0.0;
    if (const auto err = sexp::to_double(dir, deg)) return err;
    h.direction_rad = deg_to_rad(deg);
  }
  if (!h.message.assign(list.child(k).text())) ++p.counters.truncated_texts;
  ++p.heard_count;
  return kOk;
}

}  // namespace

Error decode_perception(Node root, Perception& p) {
  reset(p);
  for (Node item : root.children()) {
    if (!item.is_list()) return missing(item.offset(), "expected a perceptor list, found an atom");
    const std::string_view name = item.head();
    Error err = kOk;
    if (name == "HJ") {
      err = decode_hinge(item, p);
    } else if (name == "FRP") {
      err = decode_force(item, p);
    } else if (name == "time") {
      err = decode_time(item, p);
    } else if (name == "GS") {
      err = decode_game_state(item, p);
    } else if (name == "GYR") {
      std::array<double, 3> rt{};
      err = read_vector_field(item, "rt", rt, "missing (rt x y z)");
      if (!err) {
        p.gyro_rad_s = from_simspark_body({deg_to_rad(rt[0]), deg_to_rad(rt[1]), deg_to_rad(rt[2])});
        p.has_gyro = true;
      }
    } else if (name == "ACC") {
      std::array<double, 3> a{};
      err = read_vector_field(item, "a", a, "missing (a x y z)");
      if (!err) {
        p.accel_m_s2 = from_simspark_body(to_vec(a));
        p.has_accel = true;
      }
    } else if (name == "See") {
      err = decode_vision(item, p);
    } else if (name == "hear") {
      err = decode_hear(item, p);
    } else if (name == "mypos") {
      err = decode_mypos(item, p);
    } else if (name == "myorien") {
      err = decode_myorien(item, p);
    } else {
      ++p.counters.unknown_perceptors;
    }
    if (err) return err;
  }
  return kOk;
}

}  // namespace strider::protocol
