// The support foot detector: thresholds and hysteresis as documented.
#include <gtest/gtest.h>

#include "strider/estimation/state_estimator.hpp"
#include "strider/estimation/support_detector.hpp"

namespace strider::estimation {
namespace {

SupportDetectorParams defaults() { return params::defaults<EstimatorParams>().support; }

TEST(SupportDetector, DefaultsKeepOffBelowOn) {
  const auto p = defaults();
  EXPECT_LT(p.contact_off_n, p.contact_on_n);
}

TEST(SupportDetector, ContactHasHysteresis) {
  const auto p = defaults();  // on 5 N, off 2 N
  SupportDetectorState s;
  EXPECT_FALSE(support_step(4.9, 20, p, s).left_contact);
  EXPECT_TRUE(support_step(5.0, 20, p, s).left_contact);
  EXPECT_TRUE(support_step(2.5, 20, p, s).left_contact);   // between off and on: stays
  EXPECT_FALSE(support_step(1.9, 20, p, s).left_contact);  // below off: ends
  EXPECT_FALSE(support_step(4.0, 20, p, s).left_contact);  // below on: does not begin
}

TEST(SupportDetector, StartsOnTheMoreLoadedFoot) {
  const auto p = defaults();
  SupportDetectorState s;
  EXPECT_EQ(support_step(10, 30, p, s).support, Side::Right);
  SupportDetectorState s2;
  EXPECT_EQ(support_step(30, 10, p, s2).support, Side::Left);
}

TEST(SupportDetector, DoubleSupportSwitchesOnlyPastTheMargin) {
  const auto p = defaults();  // margin 4 N
  SupportDetectorState s;
  EXPECT_EQ(support_step(22, 20, p, s).support, Side::Left);
  auto out = support_step(20, 23.9, p, s);
  EXPECT_EQ(out.support, Side::Left);
  EXPECT_FALSE(out.switched);
  out = support_step(20, 24.1, p, s);
  EXPECT_EQ(out.support, Side::Right);
  EXPECT_TRUE(out.switched);
  out = support_step(23, 20, p, s);  // left leads by 3 < 4: stays right
  EXPECT_EQ(out.support, Side::Right);
}

TEST(SupportDetector, SingleContactDecidesAndFlightKeepsTheLast) {
  const auto p = defaults();
  SupportDetectorState s;
  support_step(30, 30, p, s);
  EXPECT_EQ(support_step(0, 3, p, s).support, Side::Right);  // right still in contact (>= off)
  auto out = support_step(0, 0, p, s);
  EXPECT_TRUE(out.airborne);
  EXPECT_EQ(out.support, Side::Right);
  out = support_step(6, 0, p, s);
  EXPECT_EQ(out.support, Side::Left);
  EXPECT_FALSE(out.airborne);
}

}  // namespace
}  // namespace strider::estimation
