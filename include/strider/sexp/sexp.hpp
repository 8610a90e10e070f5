#pragma once
// S-expressions as SimSpark speaks them: a message is a sequence of lists such as
// `(time (now 12.34))(HJ (n hj1) (ax -0.00))`.
//
// Reading is zero-copy: a Document parses a buffer into a flat array of nodes that refer to the
// buffer by offset (the buffer must outlive the Document's use). The node storage is kept across
// messages, so once it has grown to the size of the largest message nothing is allocated.
// Errors are returned (never thrown) with the byte offset and a fixed message.
//
// Writing: Writer appends `(name v v v)` pieces into a caller-provided buffer, never allocating;
// running out of space sets a flag and stops writing (nothing is written past the end).

#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>
#include <vector>

namespace strider::sexp {

enum class ErrorCode : std::uint8_t {
  None,
  Empty,         // no expression (empty or only whitespace)
  Unbalanced,    // a ')' with no open list
  Truncated,     // the input ends inside a list
  TooDeep,       // lists nested deeper than Limits::max_depth
  TooManyNodes,  // more nodes than Limits::max_nodes
  TooLarge,      // input larger than Limits::max_bytes
  NulByte,       // a NUL byte in the input
  BadNumber,     // an atom that is not the number asked for
  NotAnAtom,     // a number was asked of a list
  Malformed,     // well-formed text, but not the shape the vocabulary expects (decoders)
};

struct Error {
  ErrorCode code = ErrorCode::None;
  std::size_t offset = 0;        // byte offset into the parsed buffer
  std::string_view message = {};  // static text, e.g. "unbalanced ')': no list is open"

  constexpr bool ok() const { return code == ErrorCode::None; }
  constexpr explicit operator bool() const { return !ok(); }  // true when there is an error
};

inline constexpr Error kOk{};

struct Limits {
  std::size_t max_depth = 16;         // nesting of lists (perceptions use 4)
  std::size_t max_nodes = 1u << 16;   // atoms + lists per message
  std::size_t max_bytes = 1u << 24;   // offsets are 32-bit; this bounds a message well below
};

inline constexpr std::size_t kMaxDepthCap = 64;  // Limits::max_depth is clamped to this

class Document;

namespace detail {
// One parsed node, stored in pre-order: a list's children follow it; the next sibling of node i is
// node i + subtree.
struct Entry {
  std::uint32_t offset;       // first byte
  std::uint32_t length;       // bytes
  std::uint32_t subtree;      // nodes in this subtree, itself included
  std::uint32_t child_count;  // lists only
  bool list;
};
}  // namespace detail

// One node of a parsed document (an atom or a list); a cheap handle, valid while the Document
// and its buffer are unchanged.
class Node {
 public:
  Node() = default;
  bool is_list() const { return e_->list; }
  bool is_atom() const { return !e_->list; }
  // Atom: its text. List: the source text from '(' to ')' inclusive.
  std::string_view text() const { return {text_ + e_->offset, e_->length}; }
  std::size_t offset() const { return e_->offset; }  // byte offset of the node in the buffer
  std::size_t size() const { return e_->child_count; }  // number of children (0 for an atom)
  bool empty() const { return e_->child_count == 0; }
  // The first child if it is an atom (a list's "name"), else an empty view.
  std::string_view head() const {
    if (!e_->list || e_->child_count == 0 || e_[1].list) return {};
    return {text_ + e_[1].offset, e_[1].length};
  }
  // Child i (i < size()); O(i).
  Node child(std::size_t i) const {
    const detail::Entry* at = e_ + 1;
    for (std::size_t k = 0; k < i; ++k) at += at->subtree;
    return Node(at, text_);
  }

  class Iterator {
   public:
    Iterator(const detail::Entry* at, const char* text, std::uint32_t remaining)
        : at_(at), text_(text), remaining_(remaining) {}
    Node operator*() const { return Node(at_, text_); }
    Iterator& operator++() {
      at_ += at_->subtree;
      --remaining_;
      return *this;
    }
    bool operator==(const Iterator& o) const { return remaining_ == o.remaining_; }

   private:
    const detail::Entry* at_;
    const char* text_;
    std::uint32_t remaining_;
  };
  struct Range {
    Iterator b, e;
    Iterator begin() const { return b; }
    Iterator end() const { return e; }
  };
  Range children() const { return {Iterator(e_ + 1, text_, e_->child_count), Iterator(e_ + 1, text_, 0)}; }

 private:
  friend class Document;
  Node(const detail::Entry* e, const char* text) : e_(e), text_(text) {}
  const detail::Entry* e_ = nullptr;
  const char* text_ = nullptr;
};

class Document {
 public:
  explicit Document(Limits limits = {});

  // Parses text (which must stay alive while nodes are used). On error the document is empty.
  // Allocates only when text could hold more nodes than any message parsed before.
  Error parse(std::string_view text);

  // The whole message as a list of its top-level expressions (valid after a successful parse).
  Node root() const { return Node(nodes_.data(), text_.data()); }
  std::string_view source() const { return text_; }
  std::size_t node_count() const { return count_; }
  std::size_t capacity() const { return nodes_.size(); }
  const Limits& limits() const { return limits_; }

 private:
  Error fail(ErrorCode code, std::size_t offset, std::string_view message);

  Limits limits_;
  std::string_view text_;
  std::vector<detail::Entry> nodes_;  // storage, sized up front; count_ are in use
  std::size_t count_ = 0;
};

// Number conversion of an atom: the whole atom, finite values only, decimal. Results are those of
// std::from_chars (correctly rounded); plain decimals of up to 15 digits take an exact fast path.
Error to_double(Node atom, double& out);
Error to_int(Node atom, int& out);
Error parse_double(std::string_view text, std::size_t offset, double& out);
Error parse_int(std::string_view text, std::size_t offset, int& out);

// Appends S-expression text into a fixed buffer. Once a piece does not fit, overflowed() is set,
// that piece and every later call write nothing, and the content is incomplete.
class Writer {
 public:
  explicit Writer(std::span<char> buffer) : buf_(buffer) {}

  Writer& open(std::string_view name);     // "(name"
  Writer& close();                         // ")"
  Writer& space();                         // " "
  Writer& atom(std::string_view text);     // " text"
  Writer& number(double value, int decimals);  // " %.{decimals}f" (C printf rounding)
  Writer& integer(long long value);        // " 123"
  Writer& raw(std::string_view text);      // text as is
  // "(name v v v)" with each value as %.{decimals}f.
  Writer& list(std::string_view name, std::span<const double> values, int decimals);

  std::string_view view() const { return {buf_.data(), size_}; }
  std::size_t size() const { return size_; }
  bool overflowed() const { return overflow_; }
  void clear() { size_ = 0; overflow_ = false; }

 private:
  bool put(std::string_view text);
  std::span<char> buf_;
  std::size_t size_ = 0;
  bool overflow_ = false;
};

// Formats value like C's printf("%.*f", decimals, value) into out (no allocation); returns the
// characters written, or 0 if out is too small. decimals in [0, 17].
std::size_t format_fixed(double value, int decimals, std::span<char> out);

}  // namespace strider::sexp
