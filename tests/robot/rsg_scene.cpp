// The RSG evaluator of rsg_scene.hpp.
#include "rsg_scene.hpp"

#include <cctype>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace strider::testing::rsg {

// ---- Node ---------------------------------------------------------------------------------

std::vector<const Call*> Node::calls_of(std::string_view method) const {
  std::vector<const Call*> out;
  for (const auto& c : calls)
    if (c.method == method) out.push_back(&c);
  return out;
}

const Call& Node::call(std::string_view method) const {
  const auto all = calls_of(method);
  if (all.size() != 1)
    throw std::runtime_error("node " + type + " '" + name + "': expected one call of " +
                             std::string(method) + ", found " + std::to_string(all.size()));
  return *all.front();
}

double Node::number(std::string_view method, std::size_t i) const {
  const Call& c = call(method);
  if (i >= c.args.size())
    throw std::runtime_error("node " + type + " '" + name + "': " + std::string(method) +
                             " has no argument " + std::to_string(i));
  return to_number(c.args[i]);
}

std::vector<const Node*> Node::children_of(std::string_view child_type) const {
  std::vector<const Node*> out;
  for (const auto& c : children)
    if (c->type == child_type) out.push_back(c.get());
  return out;
}

const Node& Node::resolve(std::string_view path) const {
  const Node* n = this;
  std::size_t start = 0;
  while (start <= path.size()) {
    const std::size_t end = std::min(path.find('/', start), path.size());
    const std::string_view part = path.substr(start, end - start);
    if (part == "..") {
      if (!n->parent) throw std::runtime_error("path '" + std::string(path) + "' leaves the scene");
      n = n->parent;
    } else if (!part.empty()) {
      const Node* next = nullptr;
      for (const auto& c : n->children)
        if (c->name == part) next = c.get();
      if (!next) throw std::runtime_error("path '" + std::string(path) + "': no node '" + std::string(part) + "'");
      n = next;
    }
    start = end + 1;
  }
  return *n;
}

void Node::collect(std::string_view node_type, std::vector<const Node*>& out) const {
  if (type == node_type) out.push_back(this);
  for (const auto& c : children) c->collect(node_type, out);
}

double to_number(const std::string& text) {
  std::size_t used = 0;
  double v = 0.0;
  try {
    v = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != text.size() || text.empty()) throw std::runtime_error("not a number: '" + text + "'");
  return v;
}

// ---- S-expressions ------------------------------------------------------------------------
namespace {

struct Sexp {
  bool is_list = false;
  bool quoted = false;  // a "..." string atom
  std::string atom;
  std::vector<Sexp> items;
};

class Parser {
 public:
  Parser(std::string text, std::string file) : s_(std::move(text)), file_(std::move(file)) {}

  std::vector<Sexp> parse_all() {
    std::vector<Sexp> out;
    skip();
    while (i_ < s_.size()) {
      out.push_back(parse());
      skip();
    }
    return out;
  }

 private:
  [[noreturn]] void fail(const std::string& what) const {
    throw std::runtime_error(file_ + ": offset " + std::to_string(i_) + ": " + what);
  }
  void skip() {
    while (i_ < s_.size()) {
      if (std::isspace(static_cast<unsigned char>(s_[i_]))) {
        ++i_;
      } else if (s_[i_] == ';') {
        while (i_ < s_.size() && s_[i_] != '\n') ++i_;
      } else {
        break;
      }
    }
  }
  Sexp parse() {
    skip();
    if (i_ >= s_.size()) fail("unexpected end");
    Sexp e;
    if (s_[i_] == '(') {
      ++i_;
      e.is_list = true;
      skip();
      while (i_ < s_.size() && s_[i_] != ')') {
        e.items.push_back(parse());
        skip();
      }
      if (i_ >= s_.size()) fail("unbalanced '('");
      ++i_;
      return e;
    }
    if (s_[i_] == ')') fail("unexpected ')'");
    if (s_[i_] == '"') {
      const std::size_t end = s_.find('"', i_ + 1);
      if (end == std::string::npos) fail("unterminated string");
      e.quoted = true;
      e.atom = s_.substr(i_ + 1, end - i_ - 1);
      i_ = end + 1;
      return e;
    }
    const std::size_t start = i_;
    while (i_ < s_.size() && !std::isspace(static_cast<unsigned char>(s_[i_])) && s_[i_] != '(' &&
           s_[i_] != ')' && s_[i_] != '"' && s_[i_] != ';')
      ++i_;
    e.atom = s_.substr(start, i_ - start);
    return e;
  }

  std::string s_;
  std::string file_;
  std::size_t i_ = 0;
};

// ---- Ruby-like arithmetic -----------------------------------------------------------------
struct Value {
  double v = 0.0;
  bool is_int = false;
  std::string text;  // non-numeric values (true, false, names)
  bool numeric = true;
};

std::string format(const Value& x) {
  if (!x.numeric) return x.text;
  char buf[64];
  if (x.is_int) {
    std::snprintf(buf, sizeof buf, "%lld", static_cast<long long>(x.v));
    return buf;
  }
  std::snprintf(buf, sizeof buf, "%.17g", x.v);
  std::string s = buf;
  if (s.find_first_of(".eEn") == std::string::npos) s += ".0";  // keep it a float
  return s;
}

Value from_text(const std::string& t) {
  Value x;
  std::size_t used = 0;
  try {
    x.v = std::stod(t, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (!t.empty() && used == t.size()) {
    x.is_int = t.find_first_of(".eE") == std::string::npos;
    return x;
  }
  x.numeric = false;
  x.text = t;
  return x;
}

class Expression {
 public:
  Expression(const Environment& env, std::string_view text) : env_(env), s_(text) {}

  Value run() {
    Value v = expr();
    skip();
    if (i_ != s_.size()) fail("unexpected '" + std::string(s_.substr(i_)) + "'");
    return v;
  }

 private:
  [[noreturn]] void fail(const std::string& what) const {
    throw std::runtime_error("eval '" + std::string(s_) + "': " + what);
  }
  void skip() {
    while (i_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[i_]))) ++i_;
  }
  bool eat(char c) {
    skip();
    if (i_ < s_.size() && s_[i_] == c) {
      ++i_;
      return true;
    }
    return false;
  }
  static Value arith(const Value& a, const Value& b, char op, const Expression& self) {
    if (!a.numeric || !b.numeric) self.fail("arithmetic on a non-number");
    Value r;
    r.is_int = a.is_int && b.is_int;
    switch (op) {
      case '+': r.v = a.v + b.v; break;
      case '-': r.v = a.v - b.v; break;
      case '*': r.v = a.v * b.v; break;
      default:
        if (r.is_int) {
          if (b.v == 0.0) self.fail("integer division by zero");
          r.v = std::floor(a.v / b.v);  // Ruby's integer division floors
        } else {
          r.v = a.v / b.v;
        }
    }
    return r;
  }
  Value expr() {
    Value v = term();
    for (;;) {
      if (eat('+')) {
        v = arith(v, term(), '+', *this);
      } else if (eat('-')) {
        v = arith(v, term(), '-', *this);
      } else {
        return v;
      }
    }
  }
  Value term() {
    Value v = unary();
    for (;;) {
      if (eat('*')) {
        v = arith(v, unary(), '*', *this);
      } else if (eat('/')) {
        v = arith(v, unary(), '/', *this);
      } else {
        return v;
      }
    }
  }
  Value unary() {
    if (eat('-')) {
      Value v = unary();
      if (!v.numeric) fail("negation of a non-number");
      v.v = -v.v;
      return v;
    }
    if (eat('+')) return unary();
    return primary();
  }
  std::string quoted_key() {
    skip();
    if (i_ >= s_.size() || (s_[i_] != '\'' && s_[i_] != '"')) fail("expected a quoted key");
    const char q = s_[i_];
    const std::size_t end = s_.find(q, i_ + 1);
    if (end == std::string::npos) fail("unterminated key");
    std::string k(s_.substr(i_ + 1, end - i_ - 1));
    i_ = end + 1;
    return k;
  }
  Value primary() {
    skip();
    if (eat('(')) {
      Value v = expr();
      if (!eat(')')) fail("expected ')'");
      return v;
    }
    if (i_ >= s_.size()) fail("unexpected end");
    const char c = s_[i_];
    if (std::isdigit(static_cast<unsigned char>(c)) || c == '.') {
      const std::size_t start = i_;
      while (i_ < s_.size() && (std::isdigit(static_cast<unsigned char>(s_[i_])) || s_[i_] == '.')) ++i_;
      if (i_ < s_.size() && (s_[i_] == 'e' || s_[i_] == 'E')) {
        ++i_;
        if (i_ < s_.size() && (s_[i_] == '-' || s_[i_] == '+')) ++i_;
        while (i_ < s_.size() && std::isdigit(static_cast<unsigned char>(s_[i_]))) ++i_;
      }
      return from_text(std::string(s_.substr(start, i_ - start)));
    }
    if (std::isalpha(static_cast<unsigned char>(c)) || c == '_') {
      const std::size_t start = i_;
      while (i_ < s_.size() && (std::isalnum(static_cast<unsigned char>(s_[i_])) || s_[i_] == '_' || s_[i_] == '.')) ++i_;
      const std::string id(s_.substr(start, i_ - start));
      if (id == "NaoType") {
        if (!eat('[')) fail("expected '[' after NaoType");
        const Value type = expr();
        if (!eat(']') || !eat('[')) fail("expected ']['");
        const std::string key = quoted_key();
        if (!eat(']')) fail("expected ']'");
        if (!type.numeric || !type.is_int) fail("NaoType index must be an integer");
        const auto row = env_.types.find(static_cast<int>(type.v));
        if (row == env_.types.end()) fail("no robot type " + format(type));
        const auto col = row->second.find(key);
        if (col == row->second.end()) fail("no column '" + key + "'");
        if (col->second.empty()) fail("column '" + key + "' is empty for type " + format(type));
        return from_text(col->second);
      }
      if (id == "true" || id == "false") return from_text(id);
      const auto k = env_.constants.find(id);
      if (k == env_.constants.end()) fail("unknown name '" + id + "'");
      return from_text(k->second);
    }
    fail(std::string("unexpected '") + c + "'");
  }

  const Environment& env_;
  std::string_view s_;
  std::size_t i_ = 0;
};

// ---- Scene evaluation ---------------------------------------------------------------------
class Importer {
 public:
  explicit Importer(const Environment& env) : env_(env) {}

  void import(const std::string& file, const std::vector<std::string>& args, Node& into, int depth) {
    if (depth > 16) throw std::runtime_error("importScene nested too deeply at " + file);
    const std::filesystem::path path = env_.rsg_dir / std::filesystem::path(file).filename();
    std::ifstream in(path);
    if (!in) throw std::runtime_error("cannot open " + path.string());
    std::stringstream ss;
    ss << in.rdbuf();
    const auto top = Parser(ss.str(), path.string()).parse_all();
    if (top.size() != 2 || !top[0].is_list || top[0].items.empty() || top[0].items[0].atom != "RSG" ||
        !top[1].is_list)
      throw std::runtime_error(path.string() + ": expected (RSG 0 1) ( ... )");
    Scope scope{file, args, {}, false};
    for (const auto& item : top[1].items) content(item, scope, into, depth);
  }

 private:
  struct Scope {
    std::string file;
    std::vector<std::string> args;
    std::map<std::string, std::string> vars;
    bool templ_seen;
  };

  [[noreturn]] static void fail(const Scope& s, const std::string& what) {
    throw std::runtime_error(s.file + ": " + what);
  }

  std::string value(const Sexp& e, const Scope& s) const {
    if (!e.is_list) {
      if (!e.quoted && !e.atom.empty() && e.atom[0] == '$') {
        const auto it = s.vars.find(e.atom);
        if (it == s.vars.end()) fail(s, "undefined variable " + e.atom);
        return it->second;
      }
      return e.atom;
    }
    if (e.items.empty() || e.items[0].is_list) fail(s, "expected (eval ...) or (join ...)");
    const std::string& head = e.items[0].atom;
    if (head == "eval") {
      std::string text;
      for (std::size_t i = 1; i < e.items.size(); ++i) text += value(e.items[i], s) + " ";
      return format(Expression(env_, text).run());
    }
    if (head == "join") {
      std::string text;
      for (std::size_t i = 1; i < e.items.size(); ++i) text += value(e.items[i], s);
      return text;
    }
    fail(s, "unknown expression (" + head + " ...)");
  }

  void content(const Sexp& e, Scope& s, Node& node, int depth) {
    if (!e.is_list || e.items.empty() || e.items[0].is_list)
      fail(s, "expected a command list, got '" + e.atom + "'");
    const std::string& head = e.items[0].atom;
    if (head == "templ") {
      if (e.items.size() - 1 != s.args.size())
        fail(s, "templ takes " + std::to_string(e.items.size() - 1) + " arguments, got " +
                    std::to_string(s.args.size()));
      for (std::size_t i = 1; i < e.items.size(); ++i) s.vars[e.items[i].atom] = s.args[i - 1];
      s.templ_seen = true;
    } else if (head == "def") {
      if (e.items.size() != 3) fail(s, "(def $name value)");
      s.vars[e.items[1].atom] = value(e.items[2], s);
    } else if (head == "nd") {
      if (e.items.size() < 2) fail(s, "(nd Type ...)");
      auto child = std::make_unique<Node>();
      child->type = e.items[1].atom;
      child->parent = &node;
      for (std::size_t i = 2; i < e.items.size(); ++i) content(e.items[i], s, *child, depth);
      node.children.push_back(std::move(child));
    } else if (head == "importScene") {
      if (e.items.size() < 2) fail(s, "(importScene file ...)");
      std::vector<std::string> args;
      for (std::size_t i = 2; i < e.items.size(); ++i) args.push_back(value(e.items[i], s));
      import(value(e.items[1], s), args, node, depth + 1);
    } else if (head == "switch") {
      if (e.items.size() < 2) fail(s, "(switch $v (case ...) ...)");
      const std::string v = value(e.items[1], s);
      for (std::size_t i = 2; i < e.items.size(); ++i) {
        const Sexp& branch = e.items[i];
        if (!branch.is_list || branch.items.empty()) fail(s, "bad switch branch");
        if (value(branch.items[0], s) != v) continue;
        for (std::size_t k = 1; k < branch.items.size(); ++k) content(branch.items[k], s, node, depth);
      }
    } else {
      Call c;
      c.method = head;
      for (std::size_t i = 1; i < e.items.size(); ++i) c.args.push_back(value(e.items[i], s));
      if (head == "setName" && !c.args.empty()) node.name = c.args[0];
      node.calls.push_back(std::move(c));
    }
    (void)depth;
  }

  const Environment& env_;
};

}  // namespace

TypeTable read_type_table(const std::filesystem::path& csv) {
  std::ifstream in(csv);
  if (!in) throw std::runtime_error("cannot open " + csv.string());
  const auto split = [](const std::string& line) {
    std::vector<std::string> out;
    std::string cell;
    std::stringstream ss(line);
    while (std::getline(ss, cell, ',')) out.push_back(cell);
    if (!line.empty() && line.back() == ',') out.emplace_back();
    return out;
  };
  std::string line;
  if (!std::getline(in, line)) throw std::runtime_error(csv.string() + ": empty");
  const auto header = split(line);
  TypeTable table;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    const auto cells = split(line);
    if (cells.size() != header.size())
      throw std::runtime_error(csv.string() + ": row '" + line + "' has " +
                               std::to_string(cells.size()) + " cells, header " +
                               std::to_string(header.size()));
    auto& row = table[std::stoi(cells[0])];
    for (std::size_t i = 0; i < header.size(); ++i) row[header[i]] = cells[i];
  }
  return table;
}

std::unique_ptr<Node> load_scene(const Environment& env, const std::string& file,
                                 const std::vector<std::string>& args) {
  auto root = std::make_unique<Node>();
  root->type = "(root)";
  Importer(env).import(file, args, *root, 0);
  return root;
}

std::string evaluate_expression(const Environment& env, std::string_view expression) {
  return format(Expression(env, expression).run());
}

}  // namespace strider::testing::rsg
