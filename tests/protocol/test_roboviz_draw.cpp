// RoboViz's drawing commands: the 6-character numbers, each command read back by the tests' own
// reader of the protocol (tests/support/roboviz_reader.hpp), the buffer's refusals.

#include <gtest/gtest.h>

#include <array>
#include <limits>
#include <string>

#include "allocation_counter.hpp"
#include "roboviz_reader.hpp"
#include "strider/protocol/roboviz_draw.hpp"

namespace {

using namespace strider;
using protocol::DrawBuffer;
using protocol::DrawPoint;
using protocol::RgbColor;

std::string number(double v) {
  char text[6];
  protocol::write_draw_number(v, text);
  return std::string(text, 6);
}

std::vector<std::uint8_t> bytes_of(const DrawBuffer& b) { return {b.bytes().begin(), b.bytes().end()}; }

TEST(RobovizDraw, NumbersArePrintfsSixCharactersCut) {
  EXPECT_EQ(number(1.5), "1.5000");
  EXPECT_EQ(number(-12.345), "-12.34");
  EXPECT_EQ(number(0.0), "0.0000");
  EXPECT_EQ(number(-0.004), "-0.004");
  EXPECT_EQ(number(105.0), "105.00");
  EXPECT_EQ(number(-4.5), "-4.500");
  EXPECT_EQ(number(12345.6), "12345.");
  EXPECT_EQ(number(1e9), "99999.");  // clamped to what six characters hold
  EXPECT_EQ(number(-1e9), "-99999");
  EXPECT_EQ(number(std::numeric_limits<double>::quiet_NaN()), "0.0000");
}

TEST(RobovizDraw, EveryCommandReadsBackAsDrawn) {
  DrawBuffer b;
  ASSERT_TRUE(b.circle(1.25, -2.5, 0.15, 2, {1, 2, 3}, "strider.L3.world"));
  ASSERT_TRUE(b.line({0, 1, 2}, {-3.5, 4, 0.005}, 3, {10, 20, 30}, "g"));
  ASSERT_TRUE(b.point({-14.9, 9.9, 0}, 8, {255, 0, 128}, "g"));
  ASSERT_TRUE(b.sphere({0.5, 0.25, 0.042}, 0.05, {7, 8, 9}, "ball"));
  const std::array<DrawPoint, 4> square{{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}}};
  ASSERT_TRUE(b.polygon(square, {40, 200, 40}, 110, "walk"));
  ASSERT_TRUE(b.annotation({2, 3, 0.7}, "Walk SingleSupport", {255, 255, 255}, "skill"));
  ASSERT_TRUE(b.swap("strider.L3.world"));
  const auto c = strider::testing::read_draw_commands(bytes_of(b));
  ASSERT_EQ(c.size(), 7u);
  EXPECT_EQ((std::vector<double>{1.25, -2.5, 0.15, 2}), c[0].numbers);
  EXPECT_EQ((std::vector<int>{1, 2, 3}), c[0].bytes);
  EXPECT_EQ(c[0].group, "strider.L3.world");
  EXPECT_EQ((std::vector<double>{0, 1, 2, -3.5, 4, 0.005, 3}), c[1].numbers);
  EXPECT_EQ(c[2].kind, 1);
  EXPECT_EQ(c[2].shape, 2);
  EXPECT_EQ((std::vector<double>{-14.9, 9.9, 0, 8}), c[2].numbers);
  EXPECT_EQ((std::vector<int>{255, 0, 128}), c[2].bytes);
  EXPECT_EQ(c[3].shape, 3);
  EXPECT_EQ((std::vector<double>{0.5, 0.25, 0.042, 0.05}), c[3].numbers);
  EXPECT_EQ(c[4].shape, 4);
  EXPECT_EQ((std::vector<int>{4, 40, 200, 40, 110}), c[4].bytes);
  EXPECT_EQ((std::vector<double>{0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0}), c[4].numbers);
  EXPECT_EQ(c[4].group, "walk");
  EXPECT_EQ(c[5].kind, 2);
  EXPECT_EQ(c[5].text, "Walk SingleSupport");
  EXPECT_EQ((std::vector<double>{2, 3, 0.7}), c[5].numbers);
  EXPECT_EQ(c[5].group, "skill");
  EXPECT_EQ(c[6].kind, 0);
  EXPECT_EQ(c[6].shape, 0);
  EXPECT_EQ(c[6].group, "strider.L3.world");
}

TEST(RobovizDraw, ACommandThatDoesNotFitIsRefusedWholeAndTheBufferStaysReadable) {
  DrawBuffer b;
  std::size_t drawn = 0;
  while (b.line({0, 0, 0}, {1, 1, 1}, 1, {}, "strider.L1.walk")) ++drawn;
  const std::size_t per_line = 2 + 7 * 6 + 3 + std::string("strider.L1.walk").size() + 1;
  EXPECT_EQ(drawn, DrawBuffer::kCapacity / per_line);
  EXPECT_EQ(b.bytes().size(), drawn * per_line);
  EXPECT_EQ(strider::testing::read_draw_commands(bytes_of(b)).size(), drawn);
  b.clear();
  EXPECT_TRUE(b.empty());
  EXPECT_TRUE(b.swap("g"));
}

TEST(RobovizDraw, RefusesTextsWithANulAndPolygonsOutsideThreeTo255Vertices) {
  DrawBuffer b;
  EXPECT_FALSE(b.swap(std::string_view("a\0b", 3)));
  EXPECT_FALSE(b.annotation({}, std::string_view("x\0", 2), {}, "g"));
  const std::array<DrawPoint, 2> two{};
  EXPECT_FALSE(b.polygon(two, {}, 255, "g"));
  EXPECT_TRUE(b.empty());
}

TEST(RobovizDraw, DrawingDoesNotAllocate) {
  DrawBuffer b;
  const std::array<DrawPoint, 3> tri{{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}};
  const strider::testing::AllocationCounter counter;
  for (int k = 0; k < 10; ++k) {
    (void)b.circle(1, 2, 3, 4, {}, "g");
    (void)b.polygon(tri, {}, 100, "g");
    (void)b.annotation({}, "text", {}, "g");
    (void)b.swap("g");
  }
  EXPECT_EQ(counter.count(), 0u);
}

}  // namespace
