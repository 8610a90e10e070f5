#pragma once
// Test support: a small evaluator of SimSpark's RSG scene language, enough to read the server's
// NAO model files (../shared/simspark/rsg/) and check Strider's robot description against them.
// Not product code.
//
// Supported: comments `;`, `(RSG 0 1)` headers, `(templ $a ...)` (binds the importScene
// arguments), `(def $x value)`, `(eval ...)` (the arguments are joined with spaces and computed:
// numbers with Ruby's int/float rules, + - * / and parentheses, unary signs,
// `NaoType[<type>]['<column>']` looked up in robot_types.csv, and named constants such as
// `Nao.UseTexture` from the environment), `(join ...)`, `(switch $v (true ...) (false ...))`,
// `(importScene file args...)` (file resolved by its name in the rsg directory; each import has
// its own variables), `(nd Type (method args...) (nd ...) ...)`.

#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace strider::testing::rsg {

struct Call {
  std::string method;
  std::vector<std::string> args;  // evaluated
};

struct Node {
  std::string type;   // "Transform", "RigidBody", "HingeJoint", ...; "(root)" for the root
  std::string name;   // the argument of setName, "" if none
  std::vector<Call> calls;
  std::vector<std::unique_ptr<Node>> children;
  Node* parent = nullptr;

  // All calls of one method, in order.
  std::vector<const Call*> calls_of(std::string_view method) const;
  // The only call of a method (throws if there is none or several).
  const Call& call(std::string_view method) const;
  bool has_call(std::string_view method) const { return !calls_of(method).empty(); }
  // Numeric argument i of the only call of method.
  double number(std::string_view method, std::size_t i) const;
  // Direct children of a type.
  std::vector<const Node*> children_of(std::string_view child_type) const;
  // A relative scene-graph path from this node ("../sphereBody", "../../body/boxBody"):
  // ".." goes to the parent, a name to the child of that name. Throws if not found.
  const Node& resolve(std::string_view path) const;
  // Every node of a type in this subtree (depth first, document order).
  void collect(std::string_view node_type, std::vector<const Node*>& out) const;
};

// robot_types.csv: type -> column -> text.
using TypeTable = std::map<int, std::map<std::string, std::string>>;
TypeTable read_type_table(const std::filesystem::path& csv);

struct Environment {
  std::filesystem::path rsg_dir;                  // where importScene finds files (by name)
  TypeTable types;                                // NaoType[...]
  std::map<std::string, std::string> constants;   // e.g. {"Nao.UseTexture", "false"}
};

// Evaluates file (a name in env.rsg_dir) with the template arguments args and returns the scene.
std::unique_ptr<Node> load_scene(const Environment& env, const std::string& file,
                                 const std::vector<std::string>& args);

// Evaluates one `(eval ...)` text, e.g. "1 * 0.098" -> "0.098" (exposed for tests).
std::string evaluate_expression(const Environment& env, std::string_view expression);

double to_number(const std::string& text);

}  // namespace strider::testing::rsg
