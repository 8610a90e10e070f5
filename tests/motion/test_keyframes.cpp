// Keyframe files, their interpolation and mirroring; the fall detector's reading of the
// accelerometer; the shipped motion files.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "strider/common/params.hpp"
#include "strider/motion/keyframes.hpp"
#include "strider/motion/motion_stage.hpp"
#include "strider/robot/robot_model.hpp"
#include "strider_test_paths.hpp"

namespace strider::motion {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

const robot::RobotModel& model(int type = 0) {
  static const std::array<robot::RobotModel, 5> models = [] {
    std::array<robot::RobotModel, 5> m;
    for (int t = 0; t < 5; ++t)
      m[static_cast<std::size_t>(t)] =
          robot::load_robot_model(strider::testing::source_dir() / "config/robots/nao.yaml", t);
    return m;
  }();
  return models[static_cast<std::size_t>(type)];
}

const char* kTwoFrames = R"(
motion:
  servo_gain_per_s: 25
  frames:
    - duration_s: 0.4
      mirror: true
      joints_deg: {LHipPitch: 40, LHipRoll: 10, LShoulderPitch: -90}
    - duration_s: 0.2
      joints_deg: {RKnee: -60}
)";

std::string error_of(const std::string& yaml) {
  try {
    (void)parse_keyframe_motion(yaml, "m.yaml", model());
  } catch (const params::Error& e) {
    return e.what();
  }
  return "";
}

TEST(KeyframeFile, ParsesFramesInRadiansAndMirrorsTheLeftSide) {
  const KeyframeMotion m = parse_keyframe_motion(kTwoFrames, "two.yaml", model());
  EXPECT_EQ(m.name, "two");
  EXPECT_DOUBLE_EQ(m.servo_gain_per_s, 25.0);
  ASSERT_EQ(m.frames.size(), 2u);
  EXPECT_NEAR(m.duration_s(), 0.6, 1e-12);
  const Keyframe& f = m.frames[0];
  EXPECT_NEAR(f.target_rad[index(JointId::LHipPitch)], 40 * kDeg, 1e-12);
  EXPECT_NEAR(f.target_rad[index(JointId::RHipPitch)], 40 * kDeg, 1e-12);   // pitch keeps its sign
  EXPECT_NEAR(f.target_rad[index(JointId::RHipRoll)], -10 * kDeg, 1e-12);   // roll flips
  EXPECT_TRUE(f.sets[index(JointId::RShoulderPitch)]);
  EXPECT_FALSE(f.sets[index(JointId::LKnee)]);
  EXPECT_EQ(f.sets.count(), 6u);
  EXPECT_EQ(m.frames[1].sets.count(), 1u);  // no mirror: the right knee alone
}

TEST(KeyframeFile, BadFilesNameTheFileTheKeyAndTheRange) {
  EXPECT_EQ(error_of("motion: {servo_gain_per_s: 20, frames: [{duration_s: 0.2, joints_deg: {LKnee: 20}}]}"),
            "m.yaml: motion.frames[0].joints_deg.LKnee = 20 is outside LKnee's range [-130, 1] deg");
  EXPECT_EQ(error_of("motion: {servo_gain_per_s: 20, frames: [{duration_s: 9, joints_deg: {LKnee: -20}}]}"),
            "m.yaml: motion.frames[0].duration_s = 9 is outside [0.02, 5] s");
  EXPECT_EQ(error_of("motion: {servo_gain_per_s: 20, frames: [{duration_s: 0.2, joints_deg: {LKneee: -20}}]}"),
            "m.yaml: motion.frames[0].joints_deg.LKneee is not a joint (LHipPitch, RKnee, ...)");
  EXPECT_EQ(error_of("motion: {servo_gain_per_s: 20, frames: [{duration_s: 0.2, speed: 1, joints_deg: {}}]}"),
            "m.yaml: motion.frames[0].speed is not a known key");
  EXPECT_EQ(error_of("motion: {servo_gain_per_s: 20, frames: []}"),
            "m.yaml: motion.frames is missing (a list of frames)");
  EXPECT_EQ(error_of("motion: {servo_gain_per_s: 0, frames: [{duration_s: 0.2, joints_deg: {}}]}"),
            "m.yaml: motion.servo_gain_per_s = 0 is outside [1, 50] 1/s");
  EXPECT_EQ(error_of("motion: {servo_gain_per_s: 20, frames: [{duration_s: 0.2, stance: true}]}"),
            "m.yaml: motion.frames[0].stance needs the walk's standing posture (none was given)");
  EXPECT_EQ(error_of("motion: {servo_gain_per_s: 20, frames: [{duration_s: 0.2, mirror: maybe, joints_deg: {}}]}"),
            "m.yaml: motion.frames[0].mirror = maybe is not true or false");
  EXPECT_NE(error_of("motion: [").find("m.yaml:  is not valid YAML"), std::string::npos);
  EXPECT_THROW(load_keyframe_motion("/nonexistent/motion.yaml", model()), params::Error);
}

TEST(KeyframePlayer, CosineBlendsFromTheMeasuredAnglesAndHoldsUnsetJoints) {
  const KeyframeMotion m = parse_keyframe_motion(kTwoFrames, "two.yaml", model());
  JointArray<double> start{};
  start[index(JointId::LHipPitch)] = 0.2;
  start[index(JointId::RKnee)] = -0.1;
  start[index(JointId::HeadYaw)] = 0.3;
  KeyframePlayer p;
  p.start(m, start);
  EXPECT_DOUBLE_EQ(p.targets(0.0)[index(JointId::LHipPitch)], 0.2);
  // Halfway through the first frame the cosine blend is at one half.
  EXPECT_NEAR(p.targets(0.2)[index(JointId::LHipPitch)], 0.2 + 0.5 * (40 * kDeg - 0.2), 1e-12);
  // A quarter of the way: (1 - cos(pi/4)) / 2.
  EXPECT_NEAR(p.targets(0.1)[index(JointId::LHipPitch)], 0.2 + (1 - std::cos(std::numbers::pi / 4)) / 2 * (40 * kDeg - 0.2), 1e-12);
  EXPECT_DOUBLE_EQ(p.targets(0.2)[index(JointId::RKnee)], -0.1);    // not moved until its frame
  EXPECT_DOUBLE_EQ(p.targets(0.2)[index(JointId::HeadYaw)], 0.3);   // never moved
  // The second frame starts from the first's targets.
  EXPECT_NEAR(p.targets(0.5)[index(JointId::RKnee)], -0.1 + 0.5 * (-60 * kDeg + 0.1), 1e-12);
  EXPECT_NEAR(p.targets(0.5)[index(JointId::LHipPitch)], 40 * kDeg, 1e-12);
  EXPECT_FALSE(p.done(0.59));
  EXPECT_TRUE(p.done(0.61));
  EXPECT_NEAR(p.targets(5.0)[index(JointId::RKnee)], -60 * kDeg, 1e-12);
}

TEST(KeyframeMirror, MirroringTwiceGivesTheMotionBack) {
  const KeyframeMotion m = parse_keyframe_motion(kTwoFrames, "two.yaml", model());
  const KeyframeMotion once = mirrored(m);
  EXPECT_TRUE(once.frames[1].sets[index(JointId::LKnee)]);
  EXPECT_FALSE(once.frames[1].sets[index(JointId::RKnee)]);
  const KeyframeMotion twice = mirrored(once);
  for (std::size_t f = 0; f < m.frames.size(); ++f) {
    EXPECT_EQ(twice.frames[f].sets, m.frames[f].sets);
    for (std::size_t j = 0; j < kJointCount; ++j) EXPECT_DOUBLE_EQ(twice.frames[f].target_rad[j], m.frames[f].target_rad[j]);
  }
  EXPECT_EQ(mirror_sign(JointId::LShoulderRoll), -1);
  EXPECT_EQ(mirror_sign(JointId::RAnkleRoll), -1);
  EXPECT_EQ(mirror_sign(JointId::LHipYawPitch), 1);
  EXPECT_EQ(mirror_sign(JointId::LKnee), 1);
}

protocol::Perception at_rest(const Eigen::Vector3d& accel) {
  protocol::Perception p;
  p.has_accel = p.has_gyro = true;
  p.accel_m_s2 = accel;
  return p;
}

TEST(FallDetector, ReadsWhichSideTheRobotLiesOnFromTheAccelerometer) {
  const std::pair<Eigen::Vector3d, LyingOn> cases[] = {
      {{0, 0, 9.81}, LyingOn::None},   {{-9.81, 0, 0.5}, LyingOn::Front}, {{9.81, 0.5, 0}, LyingOn::Back},
      {{1, -9.81, 0}, LyingOn::Left},  {{0, 9.81, 1}, LyingOn::Right}};
  for (const auto& [accel, lying] : cases) {
    FallDetector d;
    for (int i = 0; i < 20; ++i) d.update(at_rest(accel), 0.02);
    EXPECT_EQ(d.lying_on(), lying) << accel.transpose();
    EXPECT_NEAR(d.tilt_rad(), std::acos(accel.z() / accel.norm()), 1e-9);
  }
  // The low-pass: one cycle of an impact does not make a fall.
  FallDetector d;
  for (int i = 0; i < 10; ++i) d.update(at_rest({0, 0, 9.81}), 0.02);
  d.update(at_rest({-30, 0, 0}), 0.02);
  EXPECT_FALSE(d.down());
}

TEST(FallDetector, SettledAfterTheGyroStaysLowLongEnough) {
  FallDetectorParams p;
  p.settled_time_s = 0.3;
  FallDetector d(p);
  protocol::Perception moving = at_rest({0, 0, 9.81});
  moving.gyro_rad_s = {2.0, 0, 0};
  d.update(moving, 0.02);
  EXPECT_FALSE(d.settled());
  for (int i = 0; i < 14; ++i) d.update(at_rest({0, 0, 9.81}), 0.02);
  EXPECT_FALSE(d.settled());  // 0.28 s
  d.update(at_rest({0, 0, 9.81}), 0.02);
  EXPECT_TRUE(d.settled());
  d.update(moving, 0.02);
  EXPECT_FALSE(d.settled());
}

TEST(ShippedMotions, LoadForEveryRobotType) {
  for (int t = 0; t < 5; ++t) {
    JointArray<double> stance{};
    stance[index(JointId::LKnee)] = -0.5;
    const MotionLibrary m = load_motion_library(strider::testing::source_dir() / "params", model(t), stance);
    EXPECT_DOUBLE_EQ(m.front.frames.back().target_rad[index(JointId::LKnee)], -0.5);  // ends in the stance
    EXPECT_GT(m.front.duration_s(), 0.5) << t;
    EXPECT_GT(m.back.duration_s(), 0.5) << t;
    EXPECT_EQ(m.side_right.frames.size(), m.side.frames.size());
    for (const KeyframeMotion& f : m.falls) EXPECT_GT(f.duration_s(), 0.1);
  }
}

}  // namespace
}  // namespace strider::motion
