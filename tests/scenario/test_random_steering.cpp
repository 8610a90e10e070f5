// Random steering: the endless generator and the fixed sequence draw the same segments, the
// distribution is the documented one, and segment_at finds the segment in force.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "strider/common/units.hpp"
#include "strider/scenario/random_steering.hpp"

namespace strider::scenario {
namespace {

TEST(RandomSteering, TheGeneratorAndTheSequenceDrawTheSameSegments) {
  std::mt19937_64 rng(11);
  const std::vector<SteeringSegment> seq = random_steering_sequence(rng, 60.0, 2.0, 5.0);
  RandomSteering gen(2.0, 5.0);
  gen.reset(11);
  ASSERT_GE(seq.size(), 12u);  // 60 s of 2-5 s segments
  for (std::size_t i = 0; i + 1 < seq.size(); ++i) {
    const SteeringSegment g = gen.next();
    EXPECT_EQ(g.t0_s, seq[i].t0_s) << i;
    EXPECT_EQ(g.t1_s, seq[i].t1_s) << i;
    EXPECT_EQ(g.message, seq[i].message) << i;
    EXPECT_GE(g.t1_s - g.t0_s, 2.0);
    EXPECT_LE(g.t1_s - g.t0_s, 5.0);
  }
  EXPECT_EQ(seq.back().t1_s, 60.0);  // the last one cut at the end
  // at() walks the same sequence.
  gen.reset(11);
  for (const SteeringSegment& g : seq) EXPECT_EQ(gen.at(0.5 * (g.t0_s + g.t1_s)), g.message);
  for (const SteeringSegment& g : seq) EXPECT_EQ(segment_at(seq, 0.5 * (g.t0_s + g.t1_s)).message, g.message);
  EXPECT_EQ(segment_at(seq, -1.0).t0_s, 0.0);
  EXPECT_EQ(segment_at(seq, 100.0).t1_s, 60.0);
}

TEST(RandomSteering, MessagesCoverTheWalksRangeInTheDocumentedShares) {
  std::mt19937_64 rng(3);
  const int n = 20000;
  int stops = 0, sideways = 0, turning = 0, walks = 0;
  for (int i = 0; i < n; ++i) {
    const walk::SteeringMessage m = random_steering_message(rng);
    if (m.verb == walk::SteeringVerb::Stop) {
      ++stops;
      continue;
    }
    ++walks;
    EXPECT_GE(m.vx_fraction, -0.3);
    EXPECT_LE(m.vx_fraction, 1.0);
    EXPECT_LE(std::abs(m.vy_fraction), 1.0);
    EXPECT_LE(std::abs(m.turn_rate_rad_s), deg_to_rad(90.0) + 1e-12);
    sideways += m.vy_fraction != 0.0;
    turning += m.turn_rate_rad_s != 0.0;
  }
  EXPECT_NEAR(stops / double(n), 0.1, 0.01);
  EXPECT_NEAR(sideways / double(walks), 0.3, 0.015);
  EXPECT_NEAR(turning / double(walks), 0.6, 0.015);
  EXPECT_THROW(RandomSteering(0.0, 1.0), std::invalid_argument);
  EXPECT_THROW(random_steering_sequence(rng, 1.0, 3.0, 2.0), std::invalid_argument);
}

}  // namespace
}  // namespace strider::scenario
