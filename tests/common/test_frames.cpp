#include <gtest/gtest.h>

#include "strider/common/frames.hpp"

namespace strider {
namespace {

// SimSpark's body frame: x right, y forward, z up. Strider's: x forward, y left, z up.
TEST(Frames, SimsparkRightIsRobotMinusY) {
  EXPECT_TRUE(from_simspark_body({1, 0, 0}).isApprox(Eigen::Vector3d(0, -1, 0)));
}
TEST(Frames, SimsparkForwardIsRobotPlusX) {
  EXPECT_TRUE(from_simspark_body({0, 1, 0}).isApprox(Eigen::Vector3d(1, 0, 0)));
}
TEST(Frames, SimsparkUpIsRobotUp) {
  EXPECT_TRUE(from_simspark_body({0, 0, 1}).isApprox(Eigen::Vector3d(0, 0, 1)));
}
TEST(Frames, RoundTripAndMatrixAgree) {
  const Eigen::Vector3d v(0.3, -1.2, 2.5);
  EXPECT_TRUE(to_simspark_body(from_simspark_body(v)).isApprox(v));
  EXPECT_TRUE((simspark_R_robot() * from_simspark_body(v)).isApprox(v));
}

}  // namespace
}  // namespace strider
