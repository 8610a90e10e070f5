#pragma once
// A monitor client as one is written for the real rcssserver3d (RoboViz and the league's
// harnesses work this way), deliberately independent of Strider's own code: its own
// S-expression reader, a scene tree built from the full state (RSG), updates (RDS) applied by
// walking the same tree in parallel, world matrices as products of the ancestors' SLT, and each
// robot's torso found as the transform whose child holds models/naobody<type>.obj, named by
// that mesh's resetMaterials (matNum<unum> matLeft|matRight).

#include <array>
#include <cctype>
#include <cstdlib>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace monitor_client {

struct Sexp {
  bool is_atom = false;
  std::string atom;
  std::vector<Sexp> list;
};

// Parses a sequence of top-level expressions; throws on unbalanced input.
inline std::vector<Sexp> parse_all(std::string_view text) {
  std::vector<Sexp> top;
  std::vector<Sexp> stack;
  std::size_t i = 0;
  const auto push = [&](Sexp e) {
    if (stack.empty())
      top.push_back(std::move(e));
    else
      stack.back().list.push_back(std::move(e));
  };
  while (i < text.size()) {
    const char c = text[i];
    if (std::isspace(static_cast<unsigned char>(c))) {
      ++i;
    } else if (c == '(') {
      stack.emplace_back();
      ++i;
    } else if (c == ')') {
      if (stack.empty()) throw std::runtime_error("unbalanced ')'");
      Sexp e = std::move(stack.back());
      stack.pop_back();
      push(std::move(e));
      ++i;
    } else {
      std::size_t j = i;
      while (j < text.size() && text[j] != '(' && text[j] != ')' && !std::isspace(static_cast<unsigned char>(text[j]))) ++j;
      Sexp a;
      a.is_atom = true;
      a.atom = std::string(text.substr(i, j - i));
      push(std::move(a));
      i = j;
    }
  }
  if (!stack.empty()) throw std::runtime_error("unbalanced '('");
  return top;
}

struct Node {
  std::string kind;                        // TRF, Light, StaticMesh, SMN (full state)
  std::optional<Eigen::Matrix4f> slt;      // local matrix, column-major as sent
  std::string load;                        // mesh name and parameters
  std::vector<std::string> materials;      // resetMaterials or sMat
  std::vector<Node> children;
};

struct Scene {
  std::map<std::string, std::vector<std::string>> header;  // e.g. "play_mode" -> {"0"}
  std::vector<Node> roots;
};

inline Eigen::Matrix4f read_slt(const Sexp& e) {
  if (e.list.size() != 17) throw std::runtime_error("SLT needs 16 numbers");
  Eigen::Matrix4f m;
  for (int k = 0; k < 16; ++k) m.data()[k] = std::strtof(e.list[static_cast<std::size_t>(k) + 1].atom.c_str(), nullptr);
  return m;
}

inline bool is_nd(const Sexp& e) { return !e.is_atom && !e.list.empty() && e.list[0].is_atom && e.list[0].atom == "nd"; }

inline Node read_node(const Sexp& e) {
  Node n;
  for (std::size_t k = 1; k < e.list.size(); ++k) {
    const Sexp& item = e.list[k];
    if (item.is_atom) {
      n.kind = item.atom;
      continue;
    }
    if (is_nd(item)) {
      n.children.push_back(read_node(item));
      continue;
    }
    if (item.list.empty() || !item.list[0].is_atom) continue;
    const std::string& head = item.list[0].atom;
    if (head == "SLT") {
      n.slt = read_slt(item);
    } else if (head == "load") {
      for (std::size_t q = 1; q < item.list.size(); ++q) n.load += (q > 1 ? " " : "") + item.list[q].atom;
    } else if (head == "resetMaterials" || head == "sMat") {
      for (std::size_t q = 1; q < item.list.size(); ++q) n.materials.push_back(item.list[q].atom);
    }
  }
  return n;
}

// Splits a monitor message into its header, its scene tag (RSG or RDS) and its scene list.
inline void split_message(std::string_view msg, std::vector<Sexp>& header, std::string& tag, Sexp& scene) {
  const std::vector<Sexp> top = parse_all(msg);
  if (top.size() != 3) throw std::runtime_error("monitor message needs header, tag and scene");
  header = top[0].list;
  if (top[1].list.empty()) throw std::runtime_error("empty tag");
  tag = top[1].list[0].atom;
  scene = top[2];
}

inline void read_header(const std::vector<Sexp>& header, Scene& s) {
  for (const Sexp& p : header) {
    if (p.is_atom || p.list.empty()) continue;
    std::vector<std::string> values;
    for (std::size_t k = 1; k < p.list.size(); ++k) values.push_back(p.list[k].atom);
    s.header[p.list[0].atom] = values;
  }
}

inline Scene read_full_state(std::string_view msg) {
  std::vector<Sexp> header;
  std::string tag;
  Sexp scene;
  split_message(msg, header, tag, scene);
  if (tag != "RSG") throw std::runtime_error("full state must be RSG, got " + tag);
  Scene s;
  read_header(header, s);
  for (const Sexp& e : scene.list) s.roots.push_back(read_node(e));
  return s;
}

inline void apply_node(Node& n, const Sexp& e) {
  std::size_t child = 0;
  for (std::size_t k = 1; k < e.list.size(); ++k) {
    const Sexp& item = e.list[k];
    if (item.is_atom) continue;
    if (is_nd(item)) {
      if (child >= n.children.size()) throw std::runtime_error("update has more children than the scene");
      apply_node(n.children[child++], item);
    } else if (!item.list.empty() && item.list[0].is_atom && item.list[0].atom == "SLT") {
      n.slt = read_slt(item);
    }
  }
  if (child != n.children.size()) throw std::runtime_error("update has fewer children than the scene");
}

inline int count_slt(std::string_view msg) {
  int n = 0;
  for (std::size_t p = msg.find("(SLT"); p != std::string_view::npos; p = msg.find("(SLT", p + 1)) ++n;
  return n;
}

// Applies an RDS update; returns the number of SLT matrices it carried.
inline int apply_update(Scene& s, std::string_view msg) {
  std::vector<Sexp> header;
  std::string tag;
  Sexp scene;
  split_message(msg, header, tag, scene);
  if (tag != "RDS") throw std::runtime_error("update must be RDS, got " + tag);
  read_header(header, s);
  if (scene.list.size() != s.roots.size()) throw std::runtime_error("update has a different number of roots");
  for (std::size_t k = 0; k < scene.list.size(); ++k) apply_node(s.roots[k], scene.list[k]);
  return count_slt(msg);
}

struct RobotView {
  std::string mesh;             // models/naobody<type>.obj
  std::optional<int> unum;      // from matNum<unum>
  std::string team;             // matLeft / matRight
  Eigen::Matrix4f world_T_torso = Eigen::Matrix4f::Identity();
  std::vector<Eigen::Matrix4f> world_T_bodies;  // every transform child of the robot's Space, in order
};

inline void find_robots(const Node& n, const Eigen::Matrix4f& parent, const Node* space, const Eigen::Matrix4f& space_world,
                        std::vector<RobotView>& out) {
  const Eigen::Matrix4f world = parent * n.slt.value_or(Eigen::Matrix4f::Identity());
  for (const Node& c : n.children) {
    for (const Node& g : c.children) {
      if (g.load.rfind("models/naobody", 0) != 0) continue;
      RobotView r;
      r.mesh = g.load;
      for (const std::string& m : g.materials) {
        if (m.rfind("matNum", 0) == 0) r.unum = std::atoi(m.c_str() + 6);
        if (m == "matLeft" || m == "matRight") r.team = m;
      }
      r.world_T_torso = world;
      if (space != nullptr)
        for (const Node& body : space->children) r.world_T_bodies.push_back(space_world * body.slt.value_or(Eigen::Matrix4f::Identity()));
      out.push_back(r);
    }
  }
  for (const Node& c : n.children) find_robots(c, world, &n, world, out);
}

inline std::vector<RobotView> find_robots(const Scene& s) {
  std::vector<RobotView> out;
  for (const Node& n : s.roots) find_robots(n, Eigen::Matrix4f::Identity(), nullptr, Eigen::Matrix4f::Identity(), out);
  return out;
}

// The ball's centre (world frame): the transform whose mesh is models/soccerball.obj.
inline std::optional<Eigen::Vector3f> find_ball(const Node& n, const Eigen::Matrix4f& parent) {
  const Eigen::Matrix4f world = parent * n.slt.value_or(Eigen::Matrix4f::Identity());
  for (const Node& c : n.children)
    if (c.load == "models/soccerball.obj") return Eigen::Vector3f(world.block<3, 1>(0, 3));
  for (const Node& c : n.children)
    if (const auto b = find_ball(c, world)) return b;
  return std::nullopt;
}

inline std::optional<Eigen::Vector3f> find_ball(const Scene& s) {
  for (const Node& n : s.roots)
    if (const auto b = find_ball(n, Eigen::Matrix4f::Identity())) return b;
  return std::nullopt;
}

}  // namespace monitor_client
