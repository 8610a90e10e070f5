#pragma once
// The parameter schema: every parameter of Strider is declared once, next to the plain struct
// that holds it, with its key, unit, default, bounds and one line of meaning. The same
// declaration loads and validates a YAML file at start-up, writes a default file and prints the
// documentation (`strider-agent --describe-params`). Inside the tick the code reads the plain
// struct; nothing is ever looked up by string there.
//
// Declaring a struct: write a free function `declare_params(params::Block&, T&)` in T's
// namespace (found by argument-dependent lookup) that opens the file's top-level block and
// declares each member:
//
//   struct ZmpParams { double double_support_s = 0; };
//   struct WalkParams { double step_duration_s = 0; double max_turn_rad = 0; ZmpParams zmp; };
//   inline void declare_params(params::Block& root, WalkParams& p) {
//     params::Block walk = root.block("walk", "Walking engine.");
//     walk.real("step_duration_s", p.step_duration_s,
//               {.unit = params::kSeconds, .def = 0.3, .min = 0.05, .max = 1.0, .doc = "One step."});
//     walk.real("max_turn_deg", p.max_turn_rad,   // file in degrees, struct in radians
//               {.unit = params::kDegrees, .def = 20, .min = 0, .max = 45, .doc = "Turn per step."});
//     params::Block zmp = walk.block("zmp", "ZMP planner.");
//     zmp.real("double_support_s", p.zmp.double_support_s, {...});
//   }
//   WalkParams p = params::load<WalkParams>("params/walk.yaml");  // throws params::Error
//
// Units: a key names its unit with a suffix (`_s`, `_m`, `_rad`, `_deg`, `_rad_s`, ...), checked
// when the schema is declared. Bounds and defaults are written in the file's unit; a value in
// degrees is converted to radians once, at load, so every struct member is SI.
//
// Errors: an unknown key, a missing key, a duplicate key, a value of the wrong type or out of
// range, an unreadable file or malformed YAML throw params::Error whose message names the file,
// the key path, the value and what is allowed, e.g.
//   params/walk.yaml: walk.step_duration_s = 3.5 is outside [0.05, 1.0] s
// A mistake in a declaration itself (a key without its unit suffix, a default out of its own
// bounds, a key declared twice) throws std::logic_error.

#include <array>
#include <cstddef>
#include <filesystem>
#include <functional>
#include <initializer_list>
#include <memory>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "strider/common/joints.hpp"

namespace strider::params {

// A parameter's unit: the key suffix that names it, the symbol printed in messages and the
// factor that converts a value in this unit to the SI value stored in the struct.
struct Unit {
  std::string_view suffix;  // key ends with "_" + suffix; empty: unitless, no suffix required
  std::string_view symbol;  // printed after ranges, e.g. "s", "deg", "rad/s"
  double to_si = 1.0;       // struct value = file value * to_si
};

inline constexpr Unit kUnitless{"", "", 1.0};
inline constexpr Unit kSeconds{"s", "s", 1.0};
inline constexpr Unit kMeters{"m", "m", 1.0};
inline constexpr Unit kRadians{"rad", "rad", 1.0};
inline constexpr Unit kDegrees{"deg", "deg", 0.017453292519943295};  // pi / 180
inline constexpr Unit kRadPerSecond{"rad_s", "rad/s", 1.0};
inline constexpr Unit kDegPerSecond{"deg_s", "deg/s", 0.017453292519943295};
inline constexpr Unit kPerSecond{"per_s", "1/s", 1.0};
inline constexpr Unit kMetersPerSecond{"m_s", "m/s", 1.0};
inline constexpr Unit kKilograms{"kg", "kg", 1.0};
inline constexpr Unit kNewtons{"n", "N", 1.0};
inline constexpr Unit kNewtonMeters{"nm", "N m", 1.0};
inline constexpr Unit kHertz{"hz", "Hz", 1.0};

// The error every validation failure throws; what() is one line, ready to print.
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Declaration records, written with designated initializers. Bounds are inclusive and, like
// the default, in the file's unit.
struct Real {
  Unit unit = kUnitless;
  double def = 0.0;
  double min = 0.0;
  double max = 0.0;
  std::string_view doc;
};

struct Int {
  long long def = 0;
  long long min = 0;
  long long max = 0;
  std::string_view doc;
};

struct Bool {
  bool def = false;
  std::string_view doc;
};

struct Text {
  std::string_view def;
  std::string_view doc;
  bool allow_empty = false;
};

// A fixed-size list of reals, all with the same unit and bounds; `def` has exactly N entries.
struct Reals {
  Unit unit = kUnitless;
  std::vector<double> def;
  double min = 0.0;
  double max = 0.0;
  std::string_view doc;
};

// A map from joint label (kJointNames[..].label, e.g. "LHipPitch") to a real, one entry for
// each of the 24 joints. `def` is indexed by JointId; bounds are common to all joints.
struct JointReals {
  Unit unit = kUnitless;
  JointArray<double> def{};
  double min = 0.0;
  double max = 0.0;
  std::string_view doc;
};

template <typename E>
struct Choice {
  std::string_view name;
  E value;
};

namespace detail {
struct Node;
}  // namespace detail

// A block of keys (a YAML map). Cheap handle onto a node of a Schema; valid while it lives.
class Block {
 public:
  explicit Block(detail::Node* node) : node_(node) {}

  Block block(std::string_view key, std::string_view doc);
  // Declares the block `key` through T's own `declare_block(Block&, T&)` (found by ADL).
  template <typename T>
  void block(std::string_view key, T& dest, std::string_view doc) {
    Block b = block(key, doc);
    declare_block(b, dest);
  }

  void real(std::string_view key, double& dest, const Real& spec);
  void integer(std::string_view key, int& dest, const Int& spec);
  void boolean(std::string_view key, bool& dest, const Bool& spec);
  void text(std::string_view key, std::string& dest, const Text& spec);

  template <std::size_t N>
  void reals(std::string_view key, std::array<double, N>& dest, const Reals& spec) {
    reals_impl(key, dest.data(), N, spec);
  }

  void joints(std::string_view key, JointArray<double>& dest, const JointReals& spec);

  template <typename E>
  void choice(std::string_view key, E& dest, std::initializer_list<Choice<E>> choices, E def,
              std::string_view doc) {
    choice(key, dest, std::span<const Choice<E>>(choices.begin(), choices.size()), def, doc);
  }
  template <typename E>
  void choice(std::string_view key, E& dest, std::span<const Choice<E>> choices, E def, std::string_view doc) {
    std::vector<std::string> names;
    std::vector<E> values;
    std::size_t def_index = choices.size();
    for (const Choice<E>& c : choices) {
      if (c.value == def) def_index = values.size();
      names.emplace_back(c.name);
      values.push_back(c.value);
    }
    choice_impl(key, std::move(names), def_index, doc,
                [&dest, values = std::move(values)](std::size_t i) { dest = values[i]; });
  }

 private:
  void reals_impl(std::string_view key, double* dest, std::size_t n, const Reals& spec);
  void choice_impl(std::string_view key, std::vector<std::string> names, std::size_t def_index,
                   std::string_view doc, std::function<void(std::size_t)> set);

  detail::Node* node_;
};

// A tree of declarations bound to the members of one struct instance.
class Schema {
 public:
  Schema();
  ~Schema();
  Schema(const Schema&) = delete;
  Schema& operator=(const Schema&) = delete;

  Block root();

  // Stores every default (converted to SI) into the bound members.
  void apply_defaults() const;
  // Parses, validates and stores every value; throws Error. `source` names the text in messages.
  void load_file(const std::filesystem::path& file) const;
  void load_string(std::string_view yaml, std::string_view source) const;

  // A complete YAML file holding every default, each key commented with its meaning and range.
  std::string default_yaml() const;
  // Human-readable documentation: one line per key (path, type, default, range, unit, meaning).
  std::string describe() const;

 private:
  std::unique_ptr<detail::Node> root_;
};

template <typename T>
T load(const std::filesystem::path& file) {
  T out{};
  Schema schema;
  Block root = schema.root();
  declare_params(root, out);
  schema.load_file(file);
  return out;
}

template <typename T>
T load_string(std::string_view yaml, std::string_view source) {
  T out{};
  Schema schema;
  Block root = schema.root();
  declare_params(root, out);
  schema.load_string(yaml, source);
  return out;
}

template <typename T>
T defaults() {
  T out{};
  Schema schema;
  Block root = schema.root();
  declare_params(root, out);
  schema.apply_defaults();
  return out;
}

template <typename T>
std::string default_yaml() {
  T scratch{};
  Schema schema;
  Block root = schema.root();
  declare_params(root, scratch);
  return schema.default_yaml();
}

template <typename T>
std::string describe() {
  T scratch{};
  Schema schema;
  Block root = schema.root();
  declare_params(root, scratch);
  return schema.describe();
}

// Writes default_yaml<T>() to `file`; throws Error if it cannot be written.
void write_text_file(const std::filesystem::path& file, std::string_view text);

template <typename T>
void write_defaults(const std::filesystem::path& file) {
  write_text_file(file, default_yaml<T>());
}

}  // namespace strider::params
