#include "strider/sexp/sexp.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <limits>
#include <system_error>

namespace strider::sexp {

namespace {

// Character classes of the reader.
enum class CharClass : std::uint8_t { Atom, Space, Open, Close, Nul };

constexpr std::array<CharClass, 256> make_classes() {
  std::array<CharClass, 256> t{};
  t.fill(CharClass::Atom);
  t[static_cast<unsigned char>(' ')] = CharClass::Space;
  t[static_cast<unsigned char>('\t')] = CharClass::Space;
  t[static_cast<unsigned char>('\n')] = CharClass::Space;
  t[static_cast<unsigned char>('\r')] = CharClass::Space;
  t[static_cast<unsigned char>('(')] = CharClass::Open;
  t[static_cast<unsigned char>(')')] = CharClass::Close;
  t[0] = CharClass::Nul;
  return t;
}
constexpr std::array<CharClass, 256> kClass = make_classes();

constexpr CharClass class_of(char c) { return kClass[static_cast<unsigned char>(c)]; }

constexpr std::size_t kInitialNodes = 4096;  // a 2 KB perception has about 700

}  // namespace

// ---------------------------------------------------------------------------------------------
// Document

Document::Document(Limits limits) : limits_(limits) {
  limits_.max_depth = std::clamp<std::size_t>(limits_.max_depth, 1, kMaxDepthCap);
  limits_.max_nodes = std::clamp<std::size_t>(limits_.max_nodes, 1, std::numeric_limits<std::uint32_t>::max() / 2);
  limits_.max_bytes = std::min<std::size_t>(limits_.max_bytes, std::numeric_limits<std::uint32_t>::max() / 2);
  nodes_.resize(std::min(limits_.max_nodes, kInitialNodes) + 1);
  nodes_[0] = {0, 0, 1, 0, true};
}

Error Document::fail(ErrorCode code, std::size_t offset, std::string_view message) {
  count_ = 0;
  text_ = {};
  nodes_[0] = {0, 0, 1, 0, true};  // root() stays valid: an empty list
  return Error{code, offset, message};
}

Error Document::parse(std::string_view text) {
  count_ = 0;
  text_ = text;
  if (text.size() > limits_.max_bytes)
    return fail(ErrorCode::TooLarge, limits_.max_bytes, "message larger than the reader's byte limit");
  // Every node but the root starts at a byte of its own, so text.size() + 1 nodes always fit.
  const std::size_t needed = std::min(text.size(), limits_.max_nodes) + 1;
  if (nodes_.size() < needed) nodes_.resize(needed);

  detail::Entry* const nodes = nodes_.data();
  const std::uint32_t max_nodes = static_cast<std::uint32_t>(limits_.max_nodes);
  const std::size_t max_depth = limits_.max_depth;
  // Node 0: the root pseudo-list holding the top-level expressions.
  nodes[0] = {0, static_cast<std::uint32_t>(text.size()), 1, 0, true};
  std::uint32_t count = 1;
  // open[d]: index of the list open at depth d (open[0] is the root).
  std::array<std::uint32_t, kMaxDepthCap + 1> open;
  open[0] = 0;
  std::size_t depth = 0;

  const char* const begin = text.data();
  const char* const end = begin + text.size();
  const char* p = begin;
  while (p < end) {
    switch (class_of(*p)) {
      case CharClass::Space:
        ++p;
        break;
      case CharClass::Close: {
        if (depth == 0) return fail(ErrorCode::Unbalanced, static_cast<std::size_t>(p - begin), "unbalanced ')': no list is open");
        detail::Entry& list = nodes[open[depth]];
        list.length = static_cast<std::uint32_t>(p + 1 - begin) - list.offset;
        list.subtree = count - open[depth];
        --depth;
        ++p;
        break;
      }
      case CharClass::Open:
        if (count >= max_nodes) return fail(ErrorCode::TooManyNodes, static_cast<std::size_t>(p - begin), "more nodes than the reader's node limit");
        if (depth + 1 > max_depth)
          return fail(ErrorCode::TooDeep, static_cast<std::size_t>(p - begin), "lists nested deeper than the reader's depth limit");
        ++nodes[open[depth]].child_count;
        open[++depth] = count;
        nodes[count++] = {static_cast<std::uint32_t>(p - begin), 0, 1, 0, true};
        ++p;
        break;
      case CharClass::Nul:
        return fail(ErrorCode::NulByte, static_cast<std::size_t>(p - begin), "NUL byte in the message");
      case CharClass::Atom: {
        if (count >= max_nodes) return fail(ErrorCode::TooManyNodes, static_cast<std::size_t>(p - begin), "more nodes than the reader's node limit");
        const char* const start = p;
        do ++p;
        while (p < end && class_of(*p) == CharClass::Atom);
        ++nodes[open[depth]].child_count;
        nodes[count++] = {static_cast<std::uint32_t>(start - begin), static_cast<std::uint32_t>(p - start), 1, 0, false};
        break;
      }
    }
  }
  if (depth != 0) return fail(ErrorCode::Truncated, text.size(), "message ends inside a list (missing ')')");
  if (nodes[0].child_count == 0) return fail(ErrorCode::Empty, 0, "empty message");
  nodes[0].subtree = count;
  count_ = count;
  return kOk;
}

// ---------------------------------------------------------------------------------------------
// Numbers

namespace {

constexpr std::array<double, 16> kPow10{1e0, 1e1, 1e2,  1e3,  1e4,  1e5,  1e6,  1e7,
                                        1e8, 1e9, 1e10, 1e11, 1e12, 1e13, 1e14, 1e15};
constexpr int kFastDigits = 15;  // 10^15 < 2^53: the mantissa is exact in a double

// [-]digits[.digits] with at most 15 digits: m / 10^k with m and 10^k exact doubles, so one
// IEEE division gives the correctly rounded value, the same as std::from_chars. False for
// anything else (the caller falls back to std::from_chars).
bool fast_decimal(const char* p, const char* end, double& out) {
  const bool negative = p < end && *p == '-';
  if (negative) ++p;
  std::uint64_t m = 0;
  int digits = 0;
  int fraction = 0;
  while (p < end && *p >= '0' && *p <= '9' && digits <= kFastDigits) {
    m = m * 10 + static_cast<std::uint64_t>(*p - '0');
    ++digits;
    ++p;
  }
  if (p < end && *p == '.') {
    ++p;
    while (p < end && *p >= '0' && *p <= '9' && digits <= kFastDigits) {
      m = m * 10 + static_cast<std::uint64_t>(*p - '0');
      ++digits;
      ++fraction;
      ++p;
    }
  }
  if (p != end || digits == 0 || digits > kFastDigits) return false;
  const double v = static_cast<double>(m) / kPow10[static_cast<std::size_t>(fraction)];
  out = negative ? -v : v;
  return true;
}

}  // namespace

Error parse_double(std::string_view text, std::size_t offset, double& out) {
  const char* first = text.data();
  const char* last = first + text.size();
  if (fast_decimal(first, last, out)) return kOk;
  double v = 0.0;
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

namespace {

// printf("%.*f") for moderate values without the general algorithm: scaled = |value| * 10^d is
// then below 1e10, so it is within 2e-6 of the exact product and rounds the same way unless it
// lies within 1e-5 of a halfway point (those go to std::to_chars, exact like printf).
constexpr double kFastScaledLimit = 1e10;
constexpr double kTieMargin = 1e-5;
constexpr int kFastDecimals = 9;

std::size_t fast_fixed(double value, int decimals, std::span<char> out) {
  if (decimals > kFastDecimals || !std::isfinite(value)) return 0;
  const double scaled = std::abs(value) * kPow10[static_cast<std::size_t>(decimals)];
  if (!(scaled < kFastScaledLimit)) return 0;
  const double whole = std::floor(scaled);
  const double fraction = scaled - whole;
  if (std::abs(fraction - 0.5) <= kTieMargin) return 0;
  const auto n = static_cast<std::uint64_t>(whole) + (fraction > 0.5 ? 1u : 0u);
  const auto scale = static_cast<std::uint64_t>(kPow10[static_cast<std::size_t>(decimals)]);
  std::array<char, 40> tmp;
  std::size_t len = 0;
  if (std::signbit(value)) tmp[len++] = '-';  // printf keeps the sign of a value that rounds to 0
  const auto [ptr, ec] = std::to_chars(tmp.data() + len, tmp.data() + tmp.size(), n / scale);
  if (ec != std::errc{}) return 0;
  len = static_cast<std::size_t>(ptr - tmp.data());
  if (decimals > 0) {
    tmp[len++] = '.';
    std::uint64_t frac = n % scale;
    for (int i = decimals - 1; i >= 0; --i) {
      tmp[len + static_cast<std::size_t>(i)] = static_cast<char>('0' + frac % 10);
      frac /= 10;
    }
    len += static_cast<std::size_t>(decimals);
  }
  if (len > out.size()) return 0;
  std::copy_n(tmp.data(), len, out.data());
  return len;
}

}  // namespace

std::size_t format_fixed(double value, int decimals, std::span<char> out) {
  decimals = std::clamp(decimals, 0, 17);
  if (const std::size_t len = fast_fixed(value, decimals, out)) return len;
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
  std::array<char, 352> tmp;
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
