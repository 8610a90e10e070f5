// Walking to a pose: what the follower asks of the walk in each situation, and that following it
// in a kinematic model of the walk (the requested velocity integrated) ends on the pose.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "kinematic_walk.hpp"
#include "strider/behaviour/go_to_pose.hpp"

namespace strider::behaviour {
namespace {

using testing::advance;
using testing::at;

TEST(PoseFollower, StandsWhileThePoseIsUnsure) {
  PoseFollower f;
  world::WorldState s = at(0, 0, 0);
  s.localised = false;
  EXPECT_EQ(f.step(s, {5, 0, 0}).message.verb, walk::SteeringVerb::Stop);
  s = at(0, 0, 0);
  s.covariance = Eigen::Matrix3d::Identity();  // SD 1 m
  EXPECT_EQ(f.step(s, {5, 0, 0}).message.verb, walk::SteeringVerb::Stop);
}

TEST(PoseFollower, FarAwayItTurnsTowardsTheTargetAndWalksWhenFacingIt) {
  PoseFollower f;
  GoToPose g = f.step(at(0, 0, 0), {5, 0, 0});
  EXPECT_EQ(g.message.verb, walk::SteeringVerb::Walk);
  EXPECT_NEAR(g.message.vx_fraction, 1.0, 1e-12);
  EXPECT_NEAR(g.message.turn_rate_rad_s, 0.0, 1e-12);
  g = f.step(at(0, 0, 0), {0, 5, 0});  // to the left, 90 deg off: turn in place, left
  EXPECT_EQ(g.message.vx_fraction, 0.0);
  EXPECT_GT(g.message.turn_rate_rad_s, 0.5);
  g = f.step(at(0, 0, 0), {0, -5, 0});
  EXPECT_LT(g.message.turn_rate_rad_s, -0.5);
}

TEST(PoseFollower, NearATargetBehindItStepsBackAsFastAsItWouldStepForward) {
  // VX < 0 is a fraction of the walk's shorter backward step: the same metres per metre of error.
  GoToPoseParams p;
  PoseFollower f(p);
  const double ahead = f.step(at(0, 0, 0), {0.2, 0, 0}, 0.0).message.vx_fraction;
  const double behind = f.step(at(0, 0, 0), {-0.2, 0, 0}, 0.0).message.vx_fraction;
  EXPECT_NEAR(ahead, 0.2 * p.forward_gain_per_m, 1e-12);
  EXPECT_NEAR(behind, -0.2 * p.forward_gain_per_m * p.backward_vx_scale, 1e-12);
  EXPECT_EQ(f.step(at(0, 0, 0), {-0.9, 0, 0}, 0.0).message.vx_fraction, -1.0);  // the fastest backward
}

TEST(PoseFollower, OnTheSpotItTurnsToTheBallThenStands) {
  PoseFollower f;
  world::WorldState s = at(-5, 0, 0.0);
  s.ball_known = true;
  s.ball_p_m = {-5, 3};  // to the left
  GoToPose g = f.step(s, {-5, 0, 0});
  EXPECT_FALSE(g.arrived);
  EXPECT_GT(g.message.turn_rate_rad_s, 0.5);
  s.pose.theta_rad = std::numbers::pi / 2;
  g = f.step(s, {-5, 0, 0});
  EXPECT_TRUE(g.arrived);
  EXPECT_EQ(g.message.verb, walk::SteeringVerb::Stop);
}

TEST(PoseFollower, FollowingItInAKinematicWalkEndsOnThePose) {
  // The walk as a unicycle with a sideways component: 0.5 m/s at VX 1, 0.2 m/s at VY 1.
  for (const auto& start : {world::Pose2{0, 0, 0}, world::Pose2{-10, 6, 2.5}, world::Pose2{3, -4, -1.0}}) {
    PoseFollower f;
    world::WorldState s = at(start.x_m, start.y_m, start.theta_rad);
    const world::Pose2 target{-6, 2, 0.0};
    bool arrived = false;
    for (int c = 0; c < 50 * 120 && !arrived; ++c) {
      const GoToPose g = f.step(s, target);
      arrived = g.arrived;
      advance(s, g.message, 0.5, 0.2);
    }
    EXPECT_TRUE(arrived) << start.x_m;
    EXPECT_LT(std::hypot(s.pose.x_m - target.x_m, s.pose.y_m - target.y_m), 0.35);
    EXPECT_LT(std::abs(std::remainder(s.pose.theta_rad - target.theta_rad, 2 * std::numbers::pi)), 0.15);
  }
}

TEST(PoseFollower, ItWalksAroundAPlayerStandingInItsWay) {
  for (const double offset : {0.0, 0.2, -0.3}) {
    PoseFollower f;
    world::WorldState s = at(-8, 0, 0);
    world::TrackedPlayer& o = s.players[world::player_slot(false, 4)];
    o.known = true;
    o.p_m = {-5, offset};
    const world::Pose2 target{-2, 0, 0.0};
    double closest = 1e9;
    bool arrived = false;
    for (int c = 0; c < 50 * 60 && !arrived; ++c) {
      const GoToPose g = f.step(s, target, 0.0);
      arrived = g.arrived;
      advance(s, g.message, 0.5, 0.2);
      closest = std::min(closest, std::hypot(s.pose.x_m - o.p_m.x(), s.pose.y_m - o.p_m.y()));
    }
    EXPECT_TRUE(arrived) << offset;
    EXPECT_GT(closest, 0.4) << offset;
  }
}

}  // namespace
}  // namespace strider::behaviour
