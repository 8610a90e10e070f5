#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>

#include "allocation_counter.hpp"
#include "strider/sexp/sexp.hpp"

namespace strider::sexp {
namespace {

TEST(SexpWriter, WritesListsAtomsAndNumbers) {
  std::array<char, 128> buf{};
  Writer w(buf);
  w.open("HJ").space().open("n").atom("hj1").close().space().open("ax").number(-0.001, 2).close().close();
  w.open("beam").integer(-14).atom("9.2").close();
  const std::array<double, 3> v{0.0, -0.0, 9.81};
  w.list("a", v, 2);
  EXPECT_FALSE(w.overflowed());
  EXPECT_EQ(w.view(), "(HJ (n hj1) (ax -0.00))(beam -14 9.2)(a 0.00 -0.00 9.81)");
}

TEST(SexpWriter, FormatsLikePrintf) {
  // The reference is C's printf, which the server uses.
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> mag(-6.0, 6.0);
  std::array<char, 64> ours{};
  std::array<char, 512> ref{};
  for (int i = 0; i < 20000; ++i) {
    const double value = std::copysign(std::pow(10.0, mag(rng)), mag(rng));
    for (int decimals : {0, 1, 2, 3, 5, 9, 12}) {
      const std::size_t len = format_fixed(value, decimals, ours);
      std::snprintf(ref.data(), ref.size(), "%.*f", decimals, value);
      ASSERT_EQ(std::string_view(ours.data(), len), std::string_view(ref.data())) << value;
    }
  }
  // Halfway cases round as printf does (on the exact binary value).
  for (double value : {0.125, 0.375, 2.675, -0.005, 1.005, 1e15 + 0.5, -0.0, 0.0, 0.004999999, -0.0049999, 0.5, 1.5,
                       2.5, -2.5, 99.995, 1e8 - 0.005, 1e8 + 0.005, 123456.785, 0.000005, -0.000005}) {
    for (int decimals : {0, 2, 5}) {
      const std::size_t len = format_fixed(value, decimals, ours);
      std::snprintf(ref.data(), ref.size(), "%.*f", decimals, value);
      EXPECT_EQ(std::string_view(ours.data(), len), std::string_view(ref.data())) << value << " " << decimals;
    }
  }
  // Every two-decimal value the server prints for angles, and speeds at five decimals.
  for (int i = -36000; i <= 36000; ++i) {
    const double deg = i / 100.0;
    const std::size_t len = format_fixed(deg, 2, ours);
    std::snprintf(ref.data(), ref.size(), "%.2f", deg);
    ASSERT_EQ(std::string_view(ours.data(), len), std::string_view(ref.data()));
    const double speed = i * 1.7e-4;
    const std::size_t len5 = format_fixed(speed, 5, ours);
    std::snprintf(ref.data(), ref.size(), "%.5f", speed);
    ASSERT_EQ(std::string_view(ours.data(), len5), std::string_view(ref.data()));
  }
}

TEST(SexpWriter, StopsAtTheEndOfTheBuffer) {
  // The buffer is a window into a larger array whose tail must stay untouched.
  std::array<char, 32> storage{};
  storage.fill('#');
  Writer w(std::span<char>(storage.data(), 10));
  w.open("abc").number(12345.678, 3).close();  // 4 + 10 + 1 = 15 > 10
  EXPECT_TRUE(w.overflowed());
  EXPECT_LE(w.size(), 10u);
  for (std::size_t i = 10; i < storage.size(); ++i) EXPECT_EQ(storage[i], '#');
  w.clear();
  EXPECT_FALSE(w.overflowed());
  w.open("ok").close();
  EXPECT_EQ(w.view(), "(ok)");
}

TEST(SexpWriter, RoundTripsThroughTheReader) {
  std::array<char, 256> buf{};
  Writer w(buf);
  const std::array<double, 3> values{1.25, -3.5, 0.0};
  w.open("init").space().open("unum").integer(3).close().open("teamname").atom("Strider").close().close();
  w.list("v", values, 5);
  Document doc;
  ASSERT_TRUE(doc.parse(w.view()).ok());
  const Node init = doc.root().child(0);
  EXPECT_EQ(init.head(), "init");
  int unum = 0;
  ASSERT_TRUE(to_int(init.child(1).child(1), unum).ok());
  EXPECT_EQ(unum, 3);
  EXPECT_EQ(init.child(2).child(1).text(), "Strider");
  const Node v = doc.root().child(1);
  for (std::size_t i = 0; i < values.size(); ++i) {
    double d = 0.0;
    ASSERT_TRUE(to_double(v.child(i + 1), d).ok());
    EXPECT_EQ(d, values[i]);
  }
}

TEST(SexpWriter, DoesNotAllocate) {
  std::array<char, 256> buf{};
  const strider::testing::AllocationCounter counter;
  for (int i = 0; i < 100; ++i) {
    Writer w(buf);
    w.open("lle3").number(0.00861 * i, 5).close().open("syn").close();
    ASSERT_FALSE(w.overflowed());
  }
  EXPECT_EQ(counter.count(), 0u);
}

}  // namespace
}  // namespace strider::sexp
