#include "strider/sexp/sexp.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <limits>
#include <system_error>

namespace strider::sexp {

namespace {

constexpr bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }
constexpr bool is_delimiter(char c) { return is_space(c) || c == '(' || c == ')' || c == '\0'; }

}  // namespace

// ---------------------------------------------------------------------------------------------
// Node

bool Node::is_list() const { return doc_->nodes_[index_].list; }

std::string_view Node::text() const {
  const auto& e = doc_->nodes_[index_];
  return doc_->text_.substr(e.offset, e.length);
}

std::size_t Node::offset() const { return doc_->nodes_[index_].offset; }

std::size_t Node::size() const { return doc_->nodes_[index_].child_count; }

std::string_view Node::head() const {
  if (!is_list() || empty()) return {};
  const Node first(doc_, index_ + 1);
  return first.is_atom() ? first.text() : std::string_view{};
}

Node Node::child(std::size_t i) const {
  std::uint32_t at = index_ + 1;
  for (std::size_t k = 0; k < i; ++k) at += doc_->nodes_[at].subtree;
  return Node(doc_, at);
}

Node::Iterator& Node::Iterator::operator++() {
  index_ += doc_->nodes_[index_].subtree;
  --remaining_;
  return *this;
}

Node::Range Node::children() const {
  const auto count = doc_->nodes_[index_].child_count;
  return {Iterator(doc_, index_ + 1, count), Iterator(doc_, index_ + 1, 0)};
}

// ---------------------------------------------------------------------------------------------
// Document

Document::Document(Limits limits) : limits_(limits) {
  limits_.max_depth = std::clamp<std::size_t>(limits_.max_depth, 1, kMaxDepthCap);
  limits_.max_nodes = std::clamp<std::size_t>(limits_.max_nodes, 1, std::numeric_limits<std::uint32_t>::max() / 2);
  limits_.max_bytes = std::min<std::size_t>(limits_.max_bytes, std::numeric_limits<std::uint32_t>::max() / 2);
  nodes_.reserve(std::min<std::size_t>(limits_.max_nodes, 1024));
}

Error Document::fail(ErrorCode code, std::size_t offset, std::string_view message) {
  nodes_.clear();
  text_ = {};
  return Error{code, offset, message};
}

Error Document::parse(std::string_view text) {
  nodes_.clear();
  text_ = text;
  if (text.size() > limits_.max_bytes)
    return fail(ErrorCode::TooLarge, limits_.max_bytes, "message larger than the reader's byte limit");

  // Node 0: the root pseudo-list holding the top-level expressions.
  nodes_.push_back({0, static_cast<std::uint32_t>(text.size()), 1, 0, true});
  // open[d]: index of the list open at depth d (open[0] is the root).
  std::array<std::uint32_t, kMaxDepthCap + 1> open{};
  std::size_t depth = 0;

  const std::size_t n = text.size();
  std::size_t i = 0;
  while (i < n) {
    const char c = text[i];
    if (is_space(c)) {
      ++i;
      continue;
    }
    if (c == '\0') return fail(ErrorCode::NulByte, i, "NUL byte in the message");
    if (c == ')') {
      if (depth == 0) return fail(ErrorCode::Unbalanced, i, "unbalanced ')': no list is open");
      auto& list = nodes_[open[depth]];
      list.length = static_cast<std::uint32_t>(i + 1 - list.offset);
      list.subtree = static_cast<std::uint32_t>(nodes_.size() - open[depth]);
      --depth;
      ++i;
      continue;
    }
    if (nodes_.size() >= limits_.max_nodes)
      return fail(ErrorCode::TooManyNodes, i, "more nodes than the reader's node limit");
    ++nodes_[open[depth]].child_count;
    if (c == '(') {
      if (depth + 1 > limits_.max_depth)
        return fail(ErrorCode::TooDeep, i, "lists nested deeper than the reader's depth limit");
      open[++depth] = static_cast<std::uint32_t>(nodes_.size());
      nodes_.push_back({static_cast<std::uint32_t>(i), 0, 1, 0, true});
      ++i;
      continue;
    }
    const std::size_t start = i;
    while (i < n && !is_delimiter(text[i])) ++i;
    nodes_.push_back({static_cast<std::uint32_t>(start), static_cast<std::uint32_t>(i - start), 1, 0, false});
  }
  if (depth != 0) return fail(ErrorCode::Truncated, n, "message ends inside a list (missing ')')");
  if (nodes_[0].child_count == 0) return fail(ErrorCode::Empty, 0, "empty message");
  nodes_[0].subtree = static_cast<std::uint32_t>(nodes_.size());
  return kOk;
}

// ---------------------------------------------------------------------------------------------
// Numbers

Error parse_double(std::string_view text, std::size_t offset, double& out) {
  double v = 0.0;
  const char* first = text.data();
  const char* last = first + text.size();
  const auto [ptr, ec] = std::from_chars(first, last, v, std::chars_format::general);
  if (text.empty() || ec != std::errc{} || ptr != last || !std::isfinite(v))
    return Error{ErrorCode::BadNumber, offset, "not a finite decimal number"};
  out = v;
  return kOk;
}

Error parse_int(std::string_view text, std::size_t offset, int& out) {
  int v = 0;
  const char* first = text.data();
  const char* last = first + text.size();
  const auto [ptr, ec] = std::from_chars(first, last, v, 10);
  if (text.empty() || ec != std::errc{} || ptr != last)
    return Error{ErrorCode::BadNumber, offset, "not an integer"};
  out = v;
  return kOk;
}

Error to_double(Node atom, double& out) {
  if (atom.is_list()) return Error{ErrorCode::NotAnAtom, atom.offset(), "a number was expected, found a list"};
  return parse_double(atom.text(), atom.offset(), out);
}

Error to_int(Node atom, int& out) {
  if (atom.is_list()) return Error{ErrorCode::NotAnAtom, atom.offset(), "an integer was expected, found a list"};
  return parse_int(atom.text(), atom.offset(), out);
}

// ---------------------------------------------------------------------------------------------
// Writer

std::size_t format_fixed(double value, int decimals, std::span<char> out) {
  decimals = std::clamp(decimals, 0, 17);
  const auto [ptr, ec] =
      std::to_chars(out.data(), out.data() + out.size(), value, std::chars_format::fixed, decimals);
  if (ec != std::errc{}) return 0;
  return static_cast<std::size_t>(ptr - out.data());
}

bool Writer::put(std::string_view text) {
  if (overflow_) return false;
  if (text.size() > buf_.size() - size_) {
    overflow_ = true;
    return false;
  }
  std::copy(text.begin(), text.end(), buf_.begin() + static_cast<std::ptrdiff_t>(size_));
  size_ += text.size();
  return true;
}

Writer& Writer::open(std::string_view name) {
  if (put("(")) put(name);
  return *this;
}

Writer& Writer::close() {
  put(")");
  return *this;
}

Writer& Writer::space() {
  put(" ");
  return *this;
}

Writer& Writer::atom(std::string_view text) {
  if (put(" ")) put(text);
  return *this;
}

Writer& Writer::raw(std::string_view text) {
  put(text);
  return *this;
}

Writer& Writer::number(double value, int decimals) {
  // Finite values of up to 1e308 with 17 decimals fit 330 chars.
  std::array<char, 352> tmp{};
  tmp[0] = ' ';
  const std::size_t len = format_fixed(value, decimals, std::span(tmp).subspan(1));
  if (len == 0) {
    overflow_ = true;
    return *this;
  }
  put(std::string_view(tmp.data(), len + 1));
  return *this;
}

Writer& Writer::integer(long long value) {
  std::array<char, 24> tmp{};
  tmp[0] = ' ';
  const auto [ptr, ec] = std::to_chars(tmp.data() + 1, tmp.data() + tmp.size(), value);
  if (ec != std::errc{}) {
    overflow_ = true;
    return *this;
  }
  put(std::string_view(tmp.data(), static_cast<std::size_t>(ptr - tmp.data())));
  return *this;
}

Writer& Writer::list(std::string_view name, std::span<const double> values, int decimals) {
  open(name);
  for (double v : values) number(v, decimals);
  return close();
}

}  // namespace strider::sexp
