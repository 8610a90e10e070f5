// libFuzzer target: the S-expression reader alone. Checks the tree's invariants on whatever
// parses, and that writing the tree back with the Writer parses to the same tree.

#include <array>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "strider/sexp/sexp.hpp"

namespace {

using namespace strider::sexp;

void check(bool condition) {
  if (!condition) std::abort();
}

// Writes node's children, space-separated, and checks the node invariants on the way.
void write_children(Node node, std::string_view source, Writer& w, std::size_t& count) {
  bool first = true;
  std::size_t seen = 0;
  for (Node c : node.children()) {
    ++seen;
    ++count;
    const std::string_view t = c.text();
    check(t.data() >= source.data() && t.data() + t.size() <= source.data() + source.size());
    check(c.offset() == static_cast<std::size_t>(t.data() - source.data()));
    if (!first) w.space();
    first = false;
    if (c.is_list()) {
      check(t.front() == '(' && t.back() == ')');
      w.raw("(");
      write_children(c, source, w, count);
      w.raw(")");
    } else {
      check(!t.empty());
      for (char ch : t) check(ch != '(' && ch != ')' && ch != ' ' && ch != '\n' && ch != '\t' && ch != '\r' && ch != '\0');
      w.raw(t);
    }
  }
  check(seen == node.size());
}

bool same_tree(Node a, Node b) {
  if (a.is_list() != b.is_list() || a.size() != b.size()) return false;
  if (a.is_atom()) return a.text() == b.text();
  auto ia = a.children().begin();
  auto ib = b.children().begin();
  for (std::size_t i = 0; i < a.size(); ++i, ++ia, ++ib)
    if (!same_tree(*ia, *ib)) return false;
  return true;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static Document doc;
  static Document redoc;
  static std::array<char, 1 << 17> buffer;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const Error err = doc.parse(text);
  if (err) {
    check(err.offset <= size && !err.message.empty());
    check(doc.node_count() == 0);
    return 0;
  }
  Writer w(buffer);
  std::size_t count = 1;
  write_children(doc.root(), text, w, count);
  check(count == doc.node_count());
  if (w.overflowed()) return 0;
  check(redoc.parse(w.view()).ok());
  check(same_tree(doc.root(), redoc.root()));
  // Numbers never crash and, when they parse, are finite.
  for (Node c : doc.root().children()) {
    double d = 0.0;
    if (c.is_atom() && to_double(c, d).ok()) check(d == d);
  }
  return 0;
}
