#include <gtest/gtest.h>

#include <bit>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <random>
#include <memory>
#include <string>
#include <vector>

#include "allocation_counter.hpp"
#include "capture_files.hpp"
#include "strider/sexp/sexp.hpp"

namespace strider::sexp {
namespace {

TEST(SexpReader, ParsesAtomsAndNestedLists) {
  Document doc;
  const std::string_view text = "(time (now 12.34))(HJ (n hj1) (ax -0.00)) atom";
  ASSERT_TRUE(doc.parse(text).ok());
  const Node root = doc.root();
  ASSERT_EQ(root.size(), 3u);
  const Node time = root.child(0);
  EXPECT_TRUE(time.is_list());
  EXPECT_EQ(time.head(), "time");
  EXPECT_EQ(time.text(), "(time (now 12.34))");
  EXPECT_EQ(time.offset(), 0u);
  ASSERT_EQ(time.size(), 2u);
  const Node now = time.child(1);
  EXPECT_EQ(now.head(), "now");
  EXPECT_EQ(now.child(1).text(), "12.34");
  EXPECT_EQ(now.child(1).offset(), 11u);
  const Node hj = root.child(1);
  EXPECT_EQ(hj.offset(), 18u);
  EXPECT_EQ(hj.child(2).text(), "(ax -0.00)");
  const Node last = root.child(2);
  EXPECT_TRUE(last.is_atom());
  EXPECT_EQ(last.text(), "atom");
  EXPECT_EQ(last.head(), "");

  // Iteration visits the same children as child(i), in order.
  std::vector<std::string_view> heads;
  for (Node c : hj.children()) heads.push_back(c.is_list() ? c.head() : c.text());
  EXPECT_EQ(heads, (std::vector<std::string_view>{"HJ", "n", "ax"}));
}

TEST(SexpReader, NodesPointIntoTheBuffer) {
  Document doc;
  const std::string text = "(a (bb ccc))";
  ASSERT_TRUE(doc.parse(text).ok());
  const auto atom = doc.root().child(0).child(1).child(1).text();
  EXPECT_EQ(atom, "ccc");
  EXPECT_EQ(atom.data(), text.data() + 7);  // zero-copy: a view into the received bytes
}

TEST(SexpReader, EmptyListsAndWhitespace) {
  Document doc;
  ASSERT_TRUE(doc.parse(" \t(See )\r\n(syn)").ok());
  EXPECT_EQ(doc.root().size(), 2u);
  EXPECT_EQ(doc.root().child(0).size(), 1u);
  EXPECT_EQ(doc.root().child(1).head(), "syn");
  ASSERT_TRUE(doc.parse("(())").ok());
  EXPECT_EQ(doc.root().child(0).size(), 1u);
  EXPECT_TRUE(doc.root().child(0).child(0).empty());
  EXPECT_EQ(doc.root().child(0).head(), "");
}

struct BadCase {
  std::string text;
  ErrorCode code;
  std::size_t offset;
};

TEST(SexpReader, ErrorsCarryCodeAndOffset) {
  const std::vector<BadCase> cases = {
      {"", ErrorCode::Empty, 0},
      {"   \n ", ErrorCode::Empty, 0},
      {"(a b))", ErrorCode::Unbalanced, 5},
      {")", ErrorCode::Unbalanced, 0},
      {"(a (b c)", ErrorCode::Truncated, 8},
      {"(time (now 1", ErrorCode::Truncated, 12},
      {std::string("(a \0b)", 6), ErrorCode::NulByte, 3},
      {std::string("(ab\0)", 5), ErrorCode::NulByte, 3},
  };
  Document doc;
  for (const auto& c : cases) {
    const Error err = doc.parse(c.text);
    EXPECT_EQ(err.code, c.code) << c.text;
    EXPECT_EQ(err.offset, c.offset) << c.text;
    EXPECT_FALSE(err.message.empty());
    EXPECT_EQ(doc.node_count(), 0u) << "a failed parse leaves no nodes";
  }
}

TEST(SexpReader, DepthIsBounded) {
  Document doc(Limits{.max_depth = 4});
  EXPECT_TRUE(doc.parse("((((a))))").ok());
  const Error err = doc.parse("(((((a)))))");
  EXPECT_EQ(err.code, ErrorCode::TooDeep);
  EXPECT_EQ(err.offset, 4u);  // the fifth '('

  // Very deep input with the default limit: an error, not a stack overflow.
  Document deflt;
  const std::string deep(100000, '(');
  EXPECT_EQ(deflt.parse(deep).code, ErrorCode::TooDeep);
}

TEST(SexpReader, NodeCountIsBounded) {
  Document doc(Limits{.max_nodes = 5});
  EXPECT_TRUE(doc.parse("(a b c)").ok());  // root + list + 3 atoms
  const Error err = doc.parse("(a b c d)");
  EXPECT_EQ(err.code, ErrorCode::TooManyNodes);
  EXPECT_EQ(err.offset, 7u);
}

TEST(SexpReader, NeverReadsPastTheView) {
  // The buffer continues past the view; a correct reader stops at the view's end. The heap copy
  // of exactly the view's size lets AddressSanitizer catch any read past it.
  const std::string full = "(a (b c))";
  for (std::size_t len = 0; len <= full.size(); ++len) {
    auto exact = std::make_unique<char[]>(len == 0 ? 1 : len);
    std::copy_n(full.data(), len, exact.get());
    Document doc;
    const Error err = doc.parse(std::string_view(exact.get(), len));
    if (len == full.size()) {
      EXPECT_TRUE(err.ok());
    } else if (len == 0) {
      EXPECT_EQ(err.code, ErrorCode::Empty);
    } else {
      EXPECT_EQ(err.code, ErrorCode::Truncated) << len;
      EXPECT_EQ(err.offset, len);
    }
  }
}

TEST(SexpNumbers, ConvertsWholeAtomsOnly) {
  Document doc;
  ASSERT_TRUE(doc.parse("(v 95.93 -0.00 1e3 7 x 1.5x inf nan -7 2147483648 (l))").ok());
  const Node v = doc.root().child(0);
  double d = 0.0;
  ASSERT_TRUE(to_double(v.child(1), d).ok());
  EXPECT_EQ(d, 95.93);
  ASSERT_TRUE(to_double(v.child(2), d).ok());
  EXPECT_EQ(d, 0.0);
  EXPECT_TRUE(std::signbit(d)) << "-0.00 keeps its sign (the server's writer relies on it)";
  ASSERT_TRUE(to_double(v.child(3), d).ok());
  EXPECT_EQ(d, 1000.0);
  int i = 0;
  ASSERT_TRUE(to_int(v.child(4), i).ok());
  EXPECT_EQ(i, 7);
  for (std::size_t k : {5u, 6u, 7u, 8u}) {
    const Error err = to_double(v.child(k), d);
    EXPECT_EQ(err.code, ErrorCode::BadNumber) << v.child(k).text();
    EXPECT_EQ(err.offset, v.child(k).offset());
  }
  ASSERT_TRUE(to_int(v.child(9), i).ok());
  EXPECT_EQ(i, -7);
  EXPECT_EQ(to_int(v.child(10), i).code, ErrorCode::BadNumber) << "out of int range";
  EXPECT_EQ(to_int(v.child(1), i).code, ErrorCode::BadNumber) << "95.93 is not an integer";
  EXPECT_EQ(to_double(v.child(11), d).code, ErrorCode::NotAnAtom);
}

TEST(SexpNumbers, AgreesWithFromCharsBitForBit) {
  // The reader's fast decimal path must give exactly std::from_chars' value (and accept exactly
  // what it accepts), so that -0.00 and every rounding stay as the standard library has them.
  std::mt19937_64 rng(11);
  const auto digits = [&](int n) {
    std::string s;
    for (int i = 0; i < n; ++i) s += static_cast<char>('0' + rng() % 10);
    return s;
  };
  std::vector<std::string> cases = {"0", "-0", "-0.00", "0.00", "1.", ".5", "-.5", "-", ".", "-.", "00012.50",
                                    "123456789012345", "1234567890123456", "0.000000000000001", "9007199254740993",
                                    "1e5", "1E-3", "--1", "1-", "+1", "0x10", "1..2", "12a"};
  for (int i = 0; i < 200000; ++i) {
    std::string s;
    if (rng() % 2) s.push_back('-');
    s.append(digits(static_cast<int>(rng() % 10)));
    if (rng() % 4 != 0) {
      s.push_back('.');
      s.append(digits(static_cast<int>(rng() % 10)));
    }
    cases.push_back(std::move(s));
  }
  for (const auto& s : cases) {
    double expected = 0.0;
    const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), expected);
    const bool accepted = !s.empty() && ec == std::errc{} && ptr == s.data() + s.size() && std::isfinite(expected);
    double ours = 0.0;
    const Error err = parse_double(s, 0, ours);
    ASSERT_EQ(err.ok(), accepted) << "'" << s << "'";
    if (accepted) {
      ASSERT_EQ(std::bit_cast<std::uint64_t>(ours), std::bit_cast<std::uint64_t>(expected)) << "'" << s << "'";
    }
  }
}

TEST(SexpReader, ParsesEveryRecordedPerception) {
  Document doc;
  std::size_t lines = 0;
  for (const auto& file : strider::testing::perception_files()) {
    for (const auto& line : strider::testing::read_lines(file)) {
      const Error err = doc.parse(line);
      ASSERT_TRUE(err.ok()) << file << ": " << err.message << " at " << err.offset;
      // Every top-level expression is a named list.
      for (Node item : doc.root().children()) ASSERT_FALSE(item.head().empty());
      ++lines;
    }
  }
  EXPECT_GT(lines, 3000u);
}

TEST(SexpReader, NoAllocationOnceWarm) {
  std::vector<std::string> lines;
  for (const auto& file : strider::testing::perception_files())
    for (auto& line : strider::testing::read_lines(file)) lines.push_back(std::move(line));
  ASSERT_FALSE(lines.empty());
  Document doc;
  for (const auto& line : lines) ASSERT_TRUE(doc.parse(line).ok());  // warm up to the largest
  const strider::testing::AllocationCounter counter;
  std::size_t nodes = 0;
  for (const auto& line : lines) {
    const Error err = doc.parse(line);
    nodes += doc.node_count();
    if (!err.ok()) break;
  }
  EXPECT_EQ(counter.count(), 0u);
  EXPECT_GT(nodes, lines.size());
  // The counter itself works (or the test above could not fail).
  const strider::testing::AllocationCounter probe;
  auto p = std::make_unique<int>(1);
  EXPECT_EQ(probe.count(), 1u);
  EXPECT_EQ(*p, 1);
}

}  // namespace
}  // namespace strider::sexp
