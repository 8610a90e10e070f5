#include "strider/protocol/effector_reader.hpp"

#include "strider/common/units.hpp"

namespace strider::protocol {

namespace {

using sexp::Node;

// The atom children after the head, as numbers; false if any is not a number or not an atom.
template <std::size_t Count>
bool numbers(Node list, std::array<double, Count>& out) {
  if (list.size() != Count + 1) return false;
  for (std::size_t k = 0; k < Count; ++k)
    if (sexp::to_double(list.child(k + 1), out[k])) return false;
  return true;
}

bool read_scene(Node list, EffectorCommand& cmd) {
  if (list.size() < 2 || list.size() > 3 || list.child(1).is_list()) return false;
  SceneRequest scene;
  if (!scene.rsg_path.assign(list.child(1).text())) return false;
  if (list.size() == 3) {
    int type = 0;
    if (sexp::to_int(list.child(2), type)) return false;
    scene.robot_type = type;
  }
  cmd.scene = scene;
  return true;
}

bool read_init(Node list, EffectorCommand& cmd) {
  InitRequest init;
  bool first = true;
  for (Node f : list.children()) {
    if (first) {
      first = false;
      continue;
    }
    if (!f.is_list() || f.size() != 2 || f.child(1).is_list()) return false;
    if (f.head() == "unum") {
      if (sexp::to_int(f.child(1), init.unum)) return false;
    } else if (f.head() == "teamname") {
      if (!init.team_name.assign(f.child(1).text())) return false;
    } else {
      return false;
    }
  }
  cmd.init = init;
  return true;
}

}  // namespace

void read_effectors(Node root, EffectorCommand& cmd, EffectorReadCounters& counters) {
  cmd = EffectorCommand{};
  for (Node item : root.children()) {
    if (!item.is_list() || item.empty() || item.child(0).is_list()) {
      ++counters.unknown_effectors;
      continue;
    }
    const std::string_view name = item.head();
    bool ok = true;
    if (const auto joint = joint_from_effector(name)) {
      std::array<double, 1> v{};
      ok = numbers<1>(item, v);
      if (ok) cmd.set_speed(*joint, v[0]);
    } else if (name == "syn") {
      cmd.syn = true;
    } else if (name == "beam") {
      std::array<double, 3> v{};
      ok = numbers<3>(item, v);
      if (ok) cmd.beam = BeamRequest{v[0], v[1], deg_to_rad(v[2])};
    } else if (name == "say") {
      std::optional<SayText> say;
      if (item.size() == 2 && item.child(1).is_atom()) say = SayText::make(item.child(1).text());
      ok = say.has_value();
      if (ok) cmd.say = say;
    } else if (name == "scene") {
      ok = read_scene(item, cmd);
    } else if (name == "init") {
      ok = read_init(item, cmd);
    } else {
      ++counters.unknown_effectors;
    }
    if (!ok) ++counters.malformed;
  }
}

}  // namespace strider::protocol
