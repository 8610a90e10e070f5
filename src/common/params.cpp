// The parameter schema (see include/strider/common/params.hpp). yaml-cpp stays in this file.

#include "strider/common/params.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <charconv>
#include <climits>
#include <fstream>
#include <sstream>

namespace strider::params {
namespace detail {

enum class Kind { Block, Real, Int, Bool, Text, Choice, Reals, Joints };

struct Node {
  std::string key;
  Kind kind = Kind::Block;
  std::string doc;
  Unit unit = kUnitless;
  double min = 0.0;  // Real, Reals, Joints (file unit)
  double max = 0.0;
  long long imin = 0;  // Int
  long long imax = 0;
  std::vector<double> real_def;  // Real: 1 value, Reals: N, Joints: kJointCount (file unit)
  long long int_def = 0;
  bool bool_def = false;
  std::string text_def;
  bool allow_empty = false;
  std::vector<std::string> choice_names;
  std::size_t choice_def = 0;

  double* real_dest = nullptr;  // Real: 1, Reals: real_def.size(), Joints: kJointCount
  int* int_dest = nullptr;
  bool* bool_dest = nullptr;
  std::string* text_dest = nullptr;
  std::function<void(std::size_t)> choice_set;

  std::vector<std::unique_ptr<Node>> children;  // Block
};

}  // namespace detail

namespace {

using detail::Kind;
using detail::Node;

// Shortest text that reads back to the same double, with a ".0" on integral values.
std::string fmt_real(double v) {
  char buf[64];
  const auto res = std::to_chars(buf, buf + sizeof buf, v);
  std::string s(buf, res.ptr);
  if (s.find_first_of(".eEn") == std::string::npos) s += ".0";  // 'n': inf / nan
  return s;
}

std::string unit_suffix_text(const Unit& u) {
  return u.symbol.empty() ? std::string() : " " + std::string(u.symbol);
}

std::string range_text(double lo, double hi, const Unit& u) {
  return "[" + fmt_real(lo) + ", " + fmt_real(hi) + "]" + unit_suffix_text(u);
}

std::string int_range_text(long long lo, long long hi) {
  return "[" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
}

std::string join(const std::vector<std::string>& items) {
  std::string out;
  for (const auto& s : items) {
    if (!out.empty()) out += ", ";
    out += s;
  }
  return out;
}

std::vector<std::string> child_keys(const Node& n) {
  std::vector<std::string> keys;
  if (n.kind == Kind::Joints) {
    for (const auto& jn : kJointNames) keys.emplace_back(jn.label);
  } else {
    for (const auto& c : n.children) keys.push_back(c->key);
  }
  return keys;
}

std::string child_path(const std::string& parent, std::string_view key) {
  return parent.empty() ? std::string(key) : parent + "." + std::string(key);
}

// What a value looks like in a message: the scalar as written, or a short flow rendering.
std::string value_text(const YAML::Node& y) {
  if (!y.IsDefined() || y.IsNull()) return "(empty)";
  if (y.IsScalar()) return y.Scalar();
  YAML::Emitter e;
  e << YAML::Flow << y;
  std::string s = e.c_str();
  if (s.size() > 60) s = s.substr(0, 57) + "...";
  return s;
}

// The value of `key` in the map `y`; an undefined node if absent (or if `y` is empty).
YAML::Node lookup(const YAML::Node& y, const std::string& key) {
  if (y.IsMap()) return y[key];
  YAML::Node map(YAML::NodeType::Map);
  const YAML::Node& cmap = map;
  return cmap[key];
}

std::string quote(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (static_cast<unsigned char>(c) < 0x20) {
      static constexpr char kHex[] = "0123456789abcdef";
      out += "\\x";
      out += kHex[(static_cast<unsigned char>(c) >> 4) & 0xf];
      out += kHex[static_cast<unsigned char>(c) & 0xf];
    } else {
      out += c;
    }
  }
  return out + "\"";
}

// "real in [0.05, 1.0] s, default 0.3" and the like: what a key accepts.
std::string accepts_text(const Node& n) {
  switch (n.kind) {
    case Kind::Block: return "block of keys: " + join(child_keys(n));
    case Kind::Real: return "real in " + range_text(n.min, n.max, n.unit) + ", default " + fmt_real(n.real_def[0]);
    case Kind::Int:
      return "integer in " + int_range_text(n.imin, n.imax) + ", default " + std::to_string(n.int_def);
    case Kind::Bool: return std::string("boolean, default ") + (n.bool_def ? "true" : "false");
    case Kind::Text: return "string, default " + quote(n.text_def);
    case Kind::Choice: return "one of {" + join(n.choice_names) + "}, default " + n.choice_names[n.choice_def];
    case Kind::Reals:
      return "list of " + std::to_string(n.real_def.size()) + " reals, each in " + range_text(n.min, n.max, n.unit);
    case Kind::Joints: return "one real per joint label, each in " + range_text(n.min, n.max, n.unit);
  }
  return "";
}

// ---- declaration checks (programming errors in a declare_params function) ----

bool valid_key(std::string_view key) {
  if (key.empty()) return false;
  return std::all_of(key.begin(), key.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_';
  });
}

Node* add_child(Node* parent, std::string_view key, Kind kind, const Unit& unit, std::string_view doc) {
  const std::string k(key);
  if (!valid_key(key)) throw std::logic_error("parameter key '" + k + "' is not [A-Za-z0-9_]+");
  for (const auto& c : parent->children)
    if (c->key == key) throw std::logic_error("parameter key '" + k + "' declared twice in block '" + parent->key + "'");
  if (!unit.suffix.empty()) {
    const std::string want = "_" + std::string(unit.suffix);
    if (k.size() <= want.size() || k.compare(k.size() - want.size(), want.size(), want) != 0)
      throw std::logic_error("parameter key '" + k + "' in " + std::string(unit.symbol) + " must end with '" + want + "'");
  }
  if (doc.empty()) throw std::logic_error("parameter key '" + k + "' has no meaning (doc)");
  auto node = std::make_unique<Node>();
  node->key = k;
  node->kind = kind;
  node->unit = unit;
  node->doc = std::string(doc);
  parent->children.push_back(std::move(node));
  return parent->children.back().get();
}

void check_real_bounds(const Node& n) {
  if (!(n.min <= n.max)) throw std::logic_error("parameter '" + n.key + "': bounds are not ordered");
  for (double d : n.real_def)
    if (!(d >= n.min && d <= n.max))
      throw std::logic_error("parameter '" + n.key + "': default " + fmt_real(d) + " is outside " +
                             range_text(n.min, n.max, n.unit));
}

// ---- loading ----

class Loader {
 public:
  explicit Loader(std::string_view source) : source_(source) {}

  [[noreturn]] void fail(const std::string& msg) const { throw Error(source_ + ": " + msg); }

  void load_block(const Node& n, const YAML::Node& y, const std::string& path) const {
    if (y.IsDefined() && !y.IsNull() && !y.IsMap()) {
      if (path.empty()) fail("the file is not a block of keys (expected keys: " + join(child_keys(n)) + ")");
      fail(path + " = " + value_text(y) + " is not a block of keys (expected keys: " + join(child_keys(n)) + ")");
    }
    const std::vector<std::string> allowed = child_keys(n);
    std::vector<std::string> seen;
    if (y.IsMap()) {
      for (const auto& kv : y) {
        if (!kv.first.IsScalar()) fail("a key in " + (path.empty() ? std::string("the file") : path) + " is not a plain name");
        const std::string& key = kv.first.Scalar();
        const std::string p = child_path(path, key);
        if (std::find(allowed.begin(), allowed.end(), key) == allowed.end())
          fail("unknown key " + p + " (allowed " + (path.empty() ? std::string("at the top level") : "in " + path) +
               ": " + join(allowed) + ")");
        if (std::find(seen.begin(), seen.end(), key) != seen.end()) fail("duplicate key " + p);
        seen.push_back(key);
      }
    }
    if (n.kind == Kind::Joints) {
      for (std::size_t i = 0; i < kJointCount; ++i) {
        const std::string key(kJointNames[i].label);
        const std::string p = child_path(path, key);
        const YAML::Node v = lookup(y, key);
        if (!v.IsDefined()) fail("missing key " + p + " (real in " + range_text(n.min, n.max, n.unit) + ", default " +
                     fmt_real(n.real_def[i]) + ")");
        n.real_dest[i] = load_real(n, v, p, i) * n.unit.to_si;
      }
      return;
    }
    for (const auto& c : n.children) {
      const std::string p = child_path(path, c->key);
      const YAML::Node v = lookup(y, c->key);
      if (!v.IsDefined()) fail("missing key " + p + " (" + accepts_text(*c) + ": " + c->doc + ")");
      load_node(*c, v, p);
    }
  }

 private:
  double load_real(const Node& n, const YAML::Node& y, const std::string& path, std::size_t def_index) const {
    double v = 0.0;
    if (!y.IsScalar() || !YAML::convert<double>::decode(y, v))
      fail(path + " = " + value_text(y) + " is not a number (expected a real in " + range_text(n.min, n.max, n.unit) +
           ", default " + fmt_real(n.real_def[def_index]) + ")");
    if (!(v >= n.min && v <= n.max)) fail(path + " = " + value_text(y) + " is outside " + range_text(n.min, n.max, n.unit));
    return v;
  }

  void load_node(const Node& n, const YAML::Node& y, const std::string& path) const {
    switch (n.kind) {
      case Kind::Block:
      case Kind::Joints: load_block(n, y, path); return;
      case Kind::Real: *n.real_dest = load_real(n, y, path, 0) * n.unit.to_si; return;
      case Kind::Int: {
        long long v = 0;
        if (!y.IsScalar() || !YAML::convert<long long>::decode(y, v))
          fail(path + " = " + value_text(y) + " is not an integer (expected an integer in " +
               int_range_text(n.imin, n.imax) + ")");
        if (v < n.imin || v > n.imax) fail(path + " = " + value_text(y) + " is outside " + int_range_text(n.imin, n.imax));
        *n.int_dest = static_cast<int>(v);
        return;
      }
      case Kind::Bool: {
        bool v = false;
        if (!y.IsScalar() || !YAML::convert<bool>::decode(y, v))
          fail(path + " = " + value_text(y) + " is not a boolean (expected true or false)");
        *n.bool_dest = v;
        return;
      }
      case Kind::Text: {
        if (!y.IsScalar()) fail(path + " = " + value_text(y) + " is not a string");
        if (y.Scalar().empty() && !n.allow_empty) fail(path + " is empty (expected a non-empty string)");
        *n.text_dest = y.Scalar();
        return;
      }
      case Kind::Choice: {
        if (y.IsScalar()) {
          const auto it = std::find(n.choice_names.begin(), n.choice_names.end(), y.Scalar());
          if (it != n.choice_names.end()) {
            n.choice_set(static_cast<std::size_t>(it - n.choice_names.begin()));
            return;
          }
        }
        fail(path + " = " + value_text(y) + " is not one of {" + join(n.choice_names) + "}");
      }
      case Kind::Reals: {
        const std::size_t count = n.real_def.size();
        if (!y.IsSequence())
          fail(path + " = " + value_text(y) + " is not a list (expected " + std::to_string(count) + " reals, each in " +
               range_text(n.min, n.max, n.unit) + ")");
        if (y.size() != count)
          fail(path + " = " + value_text(y) + " has " + std::to_string(y.size()) + " entries, expected " +
               std::to_string(count) + " (each in " + range_text(n.min, n.max, n.unit) + ")");
        for (std::size_t i = 0; i < count; ++i)
          n.real_dest[i] = load_real(n, y[i], path + "[" + std::to_string(i) + "]", i) * n.unit.to_si;
        return;
      }
    }
  }

  std::string source_;
};

void apply_node_defaults(const Node& n) {
  switch (n.kind) {
    case Kind::Block:
      for (const auto& c : n.children) apply_node_defaults(*c);
      return;
    case Kind::Real:
    case Kind::Reals:
    case Kind::Joints:
      for (std::size_t i = 0; i < n.real_def.size(); ++i) n.real_dest[i] = n.real_def[i] * n.unit.to_si;
      return;
    case Kind::Int: *n.int_dest = static_cast<int>(n.int_def); return;
    case Kind::Bool: *n.bool_dest = n.bool_def; return;
    case Kind::Text: *n.text_dest = n.text_def; return;
    case Kind::Choice: n.choice_set(n.choice_def); return;
  }
}

// ---- writing ----

void write_node(const Node& n, int depth, std::ostringstream& out) {
  const std::string indent(static_cast<std::size_t>(depth) * 2, ' ');
  out << indent << "# " << n.doc;
  if (n.kind != Kind::Block) out << " (" << accepts_text(n) << ")";
  out << "\n" << indent << n.key << ":";
  switch (n.kind) {
    case Kind::Block:
      out << "\n";
      for (const auto& c : n.children) write_node(*c, depth + 1, out);
      return;
    case Kind::Joints:
      out << "\n";
      for (std::size_t i = 0; i < kJointCount; ++i)
        out << indent << "  " << kJointNames[i].label << ": " << fmt_real(n.real_def[i]) << "\n";
      return;
    case Kind::Real: out << " " << fmt_real(n.real_def[0]) << "\n"; return;
    case Kind::Int: out << " " << n.int_def << "\n"; return;
    case Kind::Bool: out << " " << (n.bool_def ? "true" : "false") << "\n"; return;
    case Kind::Text: out << " " << quote(n.text_def) << "\n"; return;
    case Kind::Choice: out << " " << n.choice_names[n.choice_def] << "\n"; return;
    case Kind::Reals: {
      out << " [";
      for (std::size_t i = 0; i < n.real_def.size(); ++i) out << (i ? ", " : "") << fmt_real(n.real_def[i]);
      out << "]\n";
      return;
    }
  }
}

void describe_node(const Node& n, const std::string& path, std::ostringstream& out) {
  const std::string p = child_path(path, n.key);
  if (n.kind == Kind::Block) {
    out << p << "  (block)\n    " << n.doc << "\n";
    for (const auto& c : n.children) describe_node(*c, p, out);
    return;
  }
  out << p << "  (" << accepts_text(n) << ")\n    " << n.doc << "\n";
  if (n.kind == Kind::Joints) {
    out << "    defaults:";
    for (std::size_t i = 0; i < kJointCount; ++i)
      out << (i % 6 == 0 ? "\n      " : " ") << kJointNames[i].label << " " << fmt_real(n.real_def[i])
          << (i + 1 < kJointCount ? "," : "");
    out << "\n";
  }
}

}  // namespace

// ---- Block ----

Block Block::block(std::string_view key, std::string_view doc) {
  return Block(add_child(node_, key, Kind::Block, kUnitless, doc));
}

void Block::real(std::string_view key, double& dest, const Real& spec) {
  Node* n = add_child(node_, key, Kind::Real, spec.unit, spec.doc);
  n->min = spec.min;
  n->max = spec.max;
  n->real_def = {spec.def};
  n->real_dest = &dest;
  check_real_bounds(*n);
}

void Block::integer(std::string_view key, int& dest, const Int& spec) {
  Node* n = add_child(node_, key, Kind::Int, kUnitless, spec.doc);
  if (spec.min < INT_MIN || spec.max > INT_MAX || spec.min > spec.max || spec.def < spec.min || spec.def > spec.max)
    throw std::logic_error("parameter '" + n->key + "': bad bounds or default");
  n->imin = spec.min;
  n->imax = spec.max;
  n->int_def = spec.def;
  n->int_dest = &dest;
}

void Block::boolean(std::string_view key, bool& dest, const Bool& spec) {
  Node* n = add_child(node_, key, Kind::Bool, kUnitless, spec.doc);
  n->bool_def = spec.def;
  n->bool_dest = &dest;
}

void Block::text(std::string_view key, std::string& dest, const Text& spec) {
  Node* n = add_child(node_, key, Kind::Text, kUnitless, spec.doc);
  if (spec.def.empty() && !spec.allow_empty) throw std::logic_error("parameter '" + n->key + "': empty default");
  n->text_def = std::string(spec.def);
  n->allow_empty = spec.allow_empty;
  n->text_dest = &dest;
}

void Block::reals_impl(std::string_view key, double* dest, std::size_t count, const Reals& spec) {
  Node* n = add_child(node_, key, Kind::Reals, spec.unit, spec.doc);
  if (spec.def.size() != count)
    throw std::logic_error("parameter '" + n->key + "': " + std::to_string(spec.def.size()) + " defaults for " +
                           std::to_string(count) + " entries");
  n->min = spec.min;
  n->max = spec.max;
  n->real_def = spec.def;
  n->real_dest = dest;
  check_real_bounds(*n);
}

void Block::joints(std::string_view key, JointArray<double>& dest, const JointReals& spec) {
  Node* n = add_child(node_, key, Kind::Joints, spec.unit, spec.doc);
  n->min = spec.min;
  n->max = spec.max;
  n->real_def.assign(spec.def.begin(), spec.def.end());
  n->real_dest = dest.data();
  check_real_bounds(*n);
}

void Block::choice_impl(std::string_view key, std::vector<std::string> names, std::size_t def_index,
                        std::string_view doc, std::function<void(std::size_t)> set) {
  Node* n = add_child(node_, key, Kind::Choice, kUnitless, doc);
  if (def_index >= names.size()) throw std::logic_error("parameter '" + n->key + "': default is not a choice");
  for (const auto& name : names)
    if (!valid_key(name)) throw std::logic_error("parameter '" + n->key + "': choice '" + name + "' is not [A-Za-z0-9_]+");
  n->choice_names = std::move(names);
  n->choice_def = def_index;
  n->choice_set = std::move(set);
}

// ---- Schema ----

Schema::Schema() : root_(std::make_unique<Node>()) { root_->doc = "top level"; }
Schema::~Schema() = default;

Block Schema::root() { return Block(root_.get()); }

void Schema::apply_defaults() const { apply_node_defaults(*root_); }

void Schema::load_string(std::string_view yaml, std::string_view source) const {
  const Loader loader(source);
  YAML::Node doc;
  try {
    doc = YAML::Load(std::string(yaml));
  } catch (const YAML::Exception& e) {
    loader.fail("line " + std::to_string(e.mark.line + 1) + ", column " + std::to_string(e.mark.column + 1) +
                ": YAML syntax error: " + e.msg);
  }
  try {
    loader.load_block(*root_, doc, "");
  } catch (const YAML::Exception& e) {
    loader.fail(std::string("YAML error: ") + e.what());
  }
}

void Schema::load_file(const std::filesystem::path& file) const {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw Error(file.string() + ": cannot open the file for reading");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw Error(file.string() + ": cannot read the file");
  load_string(text.str(), file.string());
}

std::string Schema::default_yaml() const {
  std::ostringstream out;
  out << "# Strider parameters, written from their schema: every key is required.\n";
  for (const auto& c : root_->children) write_node(*c, 0, out);
  return out.str();
}

std::string Schema::describe() const {
  std::ostringstream out;
  for (const auto& c : root_->children) describe_node(*c, "", out);
  return out.str();
}

void write_text_file(const std::filesystem::path& file, std::string_view text) {
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  if (!out) throw Error(file.string() + ": cannot open the file for writing");
  out.write(text.data(), static_cast<std::streamsize>(text.size()));
  out.close();
  if (!out) throw Error(file.string() + ": cannot write the file");
}

}  // namespace strider::params
