// The estimator's step on synthetic inputs with known answers: the levelled support frame, the
// COM velocity of a uniformly moving COM, a support switch between differently turned feet, and
// no heap allocation per cycle.
#include <gtest/gtest.h>

#include "allocation_counter.hpp"
#include "strider/common/units.hpp"
#include "strider/estimation/state_estimator.hpp"

#include <Eigen/Geometry>

namespace strider::estimation {
namespace {

Eigen::Matrix3d rot(double angle, const Eigen::Vector3d& axis) {
  return Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix();
}

// A robot whose torso has the world attitude world_R_torso (yaw included), standing on two feet
// whose soles are given in the world, COM given in the world; everything static.
struct Scene {
  Eigen::Matrix3d world_R_torso = Eigen::Matrix3d::Identity();
  Eigen::Vector3d world_p_torso = Eigen::Vector3d(0, 0, 0.38);
  std::array<Eigen::Matrix3d, 2> world_R_foot{Eigen::Matrix3d::Identity(), Eigen::Matrix3d::Identity()};
  std::array<Eigen::Vector3d, 2> world_p_sole{Eigen::Vector3d(0.02, 0.055, 0), Eigen::Vector3d(0.02, -0.055, 0)};
  Eigen::Vector3d world_p_com = Eigen::Vector3d(0.01, 0.0, 0.27);
  double left_load_n = 22.0;
  double right_load_n = 22.0;

  EstimatorInput input(const Eigen::Vector3d& gyro = Eigen::Vector3d::Zero()) const {
    EstimatorInput in;
    in.torso_gyro_rad_s = gyro;
    in.has_gyro = true;
    in.torso_accel_m_s2 = world_R_torso.transpose() * Eigen::Vector3d(0, 0, kGravity_m_s2);
    in.has_accel = true;
    in.left_load_n = left_load_n;
    in.right_load_n = right_load_n;
    const Eigen::Matrix3d torso_R_world = world_R_torso.transpose();
    in.torso_p_com_m = torso_R_world * (world_p_com - world_p_torso);
    for (std::size_t f = 0; f < 2; ++f) {
      in.torso_R_foot[f] = torso_R_world * world_R_foot[f];
      in.torso_p_sole_m[f] = torso_R_world * (world_p_sole[f] - world_p_torso);
    }
    return in;
  }
  // The documented support frame of foot f: origin at its sole, z up, x its heading.
  Eigen::Vector3d support_p(std::size_t f, const Eigen::Vector3d& world_p) const {
    const Eigen::Vector3d x = world_R_foot[f].col(0);
    return rot(-std::atan2(x.y(), x.x()), Eigen::Vector3d::UnitZ()) * (world_p - world_p_sole[f]);
  }
};

TEST(StateEstimator, LevelledSupportFrameOfATiltedTurnedRobot) {
  Scene scene;
  // Torso yawed 40 deg, rolled 5 deg, pitched -7 deg; the left foot (support) yawed 25 deg and
  // itself rolled on its edge by 4 deg (the IMU, not the foot, levels the frame).
  scene.world_R_torso = rot(deg_to_rad(40), Eigen::Vector3d::UnitZ()) *
                        rot(deg_to_rad(5), Eigen::Vector3d::UnitX()) *
                        rot(deg_to_rad(-7), Eigen::Vector3d::UnitY());
  scene.world_R_foot[0] = rot(deg_to_rad(25), Eigen::Vector3d::UnitZ()) * rot(deg_to_rad(4), Eigen::Vector3d::UnitX());
  scene.left_load_n = 40.0;
  scene.right_load_n = 5.0;
  const auto params = params::defaults<EstimatorParams>();
  EstimatorWorkspace ws;
  const EstimatedState out = step(scene.input(), params, ws);
  ASSERT_TRUE(out.attitude_initialised);
  EXPECT_EQ(out.support_side, Side::Left);
  EXPECT_TRUE(out.support_p_com_m.isApprox(scene.support_p(0, scene.world_p_com), 1e-12));
  EXPECT_TRUE(out.support_p_torso_m.isApprox(scene.support_p(0, scene.world_p_torso), 1e-12));
  EXPECT_TRUE(out.support_p_swing_sole_m.isApprox(scene.support_p(0, scene.world_p_sole[1]), 1e-12));
  // support_R_torso maps torso vectors into the support frame: the torso's up axis there.
  const Eigen::Vector3d x = scene.world_R_foot[0].col(0);
  const Eigen::Matrix3d expected_R = rot(-std::atan2(x.y(), x.x()), Eigen::Vector3d::UnitZ()) * scene.world_R_torso;
  EXPECT_TRUE(out.support_R_torso.isApprox(expected_R, 1e-12));
}

TEST(StateEstimator, UniformCOMVelocityIsRecovered) {
  Scene scene;
  const Eigen::Vector3d velocity(0.2, -0.05, 0.01);  // world = support frame (feet not turned)
  const auto params = params::defaults<EstimatorParams>();
  EstimatorWorkspace ws;
  EstimatedState out;
  const Eigen::Vector3d start = scene.world_p_com;
  for (int k = 0; k < 100; ++k) {
    scene.world_p_com = start + velocity * (k * kCycle_s);
    out = step(scene.input(), params, ws);
  }
  EXPECT_TRUE(out.support_v_com_m_s.isApprox(velocity, 1e-9));
  EXPECT_TRUE(out.support_p_com_m.isApprox(scene.support_p(0, scene.world_p_com), 1e-12));
}

// The support moves from the left foot (yawed +20 deg) to the right foot (yawed -10 deg) while the
// COM moves uniformly: the velocity stays the true one, expressed in the new support frame.
TEST(StateEstimator, SupportSwitchKeepsTheVelocityContinuous) {
  Scene scene;
  scene.world_R_foot[0] = rot(deg_to_rad(20), Eigen::Vector3d::UnitZ());
  scene.world_R_foot[1] = rot(deg_to_rad(-10), Eigen::Vector3d::UnitZ());
  const Eigen::Vector3d world_velocity(0.1, -0.15, 0.0);
  const auto params = params::defaults<EstimatorParams>();
  EstimatorWorkspace ws;
  const Eigen::Vector3d start = scene.world_p_com;
  bool switched = false;
  for (int k = 0; k < 120; ++k) {
    scene.left_load_n = k < 60 ? 40.0 : 4.0;
    scene.right_load_n = k < 60 ? 5.0 : 41.0;
    scene.world_p_com = start + world_velocity * (k * kCycle_s);
    const EstimatedState out = step(scene.input(), params, ws);
    switched = switched || out.support_switched;
    if (k < 50) continue;  // start-up transient of the lag: 0.6^k
    const std::size_t f = out.support_side == Side::Left ? 0 : 1;
    EXPECT_EQ(f, k < 60 ? 0u : 1u);
    const Eigen::Vector3d x = scene.world_R_foot[f].col(0);
    const Eigen::Vector3d expected = rot(-std::atan2(x.y(), x.x()), Eigen::Vector3d::UnitZ()) * world_velocity;
    EXPECT_TRUE(out.support_v_com_m_s.isApprox(expected, 1e-9)) << "cycle " << k;
  }
  EXPECT_TRUE(switched);
}

TEST(StateEstimator, StepDoesNotAllocate) {
  Scene scene;
  const auto params = params::defaults<EstimatorParams>();
  EstimatorWorkspace ws;
  const EstimatorInput in = scene.input(Eigen::Vector3d(0.1, 0.2, -0.1));
  step(in, params, ws);
  const strider::testing::AllocationCounter counter;
  for (int k = 0; k < 100; ++k) step(in, params, ws);
  EXPECT_EQ(counter.count(), 0u);
}

}  // namespace
}  // namespace strider::estimation
