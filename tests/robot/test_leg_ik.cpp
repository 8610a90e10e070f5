// Leg IK against forward kinematics (robot/kinematics.hpp, an independent implementation):
// FK(IK(p)) = p over joint-space samples and a Cartesian grid of walk-like foot poses for every
// robot type, IK(FK(q)) = q, the documented nearest answer for unreachable targets, joint-limit
// clamping, never NaN, left/right mirror symmetry, FACTS.md's joint signs (incl. the server's own
// squat recording), and no heap allocation in the solve.
#include "strider/robot/arm_targets.hpp"
#include "strider/robot/kinematics.hpp"
#include "strider/robot/leg_ik.hpp"
#include "strider/robot/robot_model.hpp"
#include "strider/common/units.hpp"
#include "allocation_counter.hpp"
#include "strider_test_paths.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace strider::robot {
namespace {

constexpr double kPosTol_m = 1e-6;
constexpr double kRotTol_rad = 1e-6;

RobotModel load(int type) {
  return load_robot_model(strider::testing::source_dir() / "config/robots/nao.yaml", type);
}

double rotation_error(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  return Eigen::AngleAxisd(a.transpose() * b).angle();
}

Eigen::Matrix3d rpy(double roll, double pitch, double yaw) {
  return (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

// Mirror across the torso's sagittal (x-z) plane.
const Eigen::Matrix3d kMirror = Eigen::Vector3d(1, -1, 1).asDiagonal();

class LegIk : public ::testing::TestWithParam<int> {
 protected:
  void SetUp() override {
    model_ = load(GetParam());
    kin_ = make_kinematic_model(model_);
    legs_ = {make_leg_ik_model(model_, Side::Left), make_leg_ik_model(model_, Side::Right)};
    q_.fill(0.0);
  }
  const LegIkModel& leg(Side s) const { return legs_[s == Side::Left ? 0 : 1]; }
  // FK of one leg's angles (others zero): the sole frame.
  BodyPose sole(Side s, const LegAngles& a) {
    q_.fill(0.0);
    write_leg_angles(s, a, q_);
    forward_kinematics(kin_, q_, fk_);
    return fk_.sole(s);
  }
  LegAngles random_angles(Side s, std::mt19937& rng, double margin_rad = 0.0) const {
    LegAngles a{};
    for (std::size_t i = 0; i < 6; ++i)
      a[i] = std::uniform_real_distribution<double>(leg(s).lower_rad[i] + margin_rad,
                                                    leg(s).upper_rad[i] - margin_rad)(rng);
    return a;
  }

  RobotModel model_;
  KinematicModel kin_;
  std::array<LegIkModel, 2> legs_;
  JointArray<double> q_{};
  FkResult fk_;
};

// Random joint configurations over the whole joint-limit box: FK(IK(FK(q))) = FK(q), and the
// solver returns q itself (the branch choice is the robot's: knee flexed, |roll| < 90 deg).
TEST_P(LegIk, RoundTripOverTheJointSpace) {
  std::mt19937 rng(7 + GetParam());
  double worst_p = 0.0, worst_r = 0.0, worst_q = 0.0;
  for (const Side s : {Side::Left, Side::Right}) {
    for (int k = 0; k < 1500; ++k) {
      const LegAngles q = random_angles(s, rng);
      const BodyPose target = sole(s, q);
      const LegIkResult r = solve_leg_ik(leg(s), target.torso_R_body, target.torso_p_body_m);
      ASSERT_TRUE(r.status.exact()) << "sample " << k;
      const BodyPose got = sole(s, r.angles_rad);
      worst_p = std::max(worst_p, (got.torso_p_body_m - target.torso_p_body_m).norm());
      worst_r = std::max(worst_r, rotation_error(got.torso_R_body, target.torso_R_body));
      for (std::size_t i = 0; i < 6; ++i) worst_q = std::max(worst_q, std::abs(r.angles_rad[i] - q[i]));
    }
  }
  std::printf("type %d joint-space round trip: worst %.3g m, %.3g rad; joint error %.3g rad\n", GetParam(),
              worst_p, worst_r, worst_q);
  EXPECT_LT(worst_p, kPosTol_m);
  EXPECT_LT(worst_r, kRotTol_rad);
  EXPECT_LT(worst_q, 1e-6);
}

// A Cartesian grid of the foot poses a walk uses, about a crouched stance: forward +-6 cm,
// sideways +-4 cm, height 4 cm range, outward yaw 0..25 deg, roll and pitch within +-6 deg. The closed
// form solves every one exactly (FK of the unclamped angles is the target). Some corners are
// outside the joint limits (mostly a hip yaw-pitch above its +1 deg limit: hip roll and pitch
// together turn the foot in yaw, and SimSpark's yaw-pitch can only turn it outward; with 25 deg
// of yaw and the foot far back, the hip pitch's -25 deg; deep and far back, the ankle's 75 deg):
// those, and only those, are flagged and clamped. The inner grid (forward +-3 cm, sideways
// +-2 cm, height 2 cm range, any of the yaws, pitch/roll +-3 deg) must be feasible throughout.
TEST_P(LegIk, RoundTripOverAWalkGrid) {
  double worst_p = 0.0, worst_r = 0.0;
  int count = 0, clamped = 0;
  for (const Side s : {Side::Left, Side::Right}) {
    const double out = s == Side::Left ? 1.0 : -1.0;  // +y is outward for the left leg
    const double leg_length = leg(s).reach_max_m;
    const Eigen::Vector3d hip = leg(s).torso_p_hip_m;
    for (double dx : {-0.06, -0.03, 0.0, 0.03, 0.06})
      for (double dy : {-0.04, -0.02, 0.0, 0.02, 0.04})
        for (double dz : {0.0, 0.02, 0.04})
          for (double yaw_deg : {0.0, 12.5, 25.0})
            for (double roll_deg : {-6.0, -3.0, 3.0, 6.0})
              for (double pitch_deg : {-6.0, 0.0, 3.0}) {
                const Eigen::Vector3d p = hip + Eigen::Vector3d(0.02 + dx, dy, -(0.83 * leg_length + 0.045) + dz);
                const Eigen::Matrix3d R = rpy(deg_to_rad(roll_deg), deg_to_rad(pitch_deg), out * deg_to_rad(yaw_deg));
                const LegIkResult r = solve_leg_ik(leg(s), R, p);
                ASSERT_FALSE(r.status.reach_clamped);
                const bool inner = std::abs(dx) < 0.04 && std::abs(dy) < 0.03 && dz < 0.03 &&
                                   std::abs(roll_deg) < 4 && std::abs(pitch_deg) < 4;
                bool outside = false;
                for (std::size_t i = 0; i < 6; ++i)
                  outside = outside || r.unclamped_rad[i] < leg(s).lower_rad[i] || r.unclamped_rad[i] > leg(s).upper_rad[i];
                EXPECT_EQ(r.status.limit_clamped, outside);
                if (inner) {
                  EXPECT_FALSE(r.status.limit_clamped) << "dx " << dx << " dy " << dy << " dz " << dz << " yaw " << yaw_deg;
                }
                const BodyPose got = sole(s, r.unclamped_rad);
                worst_p = std::max(worst_p, (got.torso_p_body_m - p).norm());
                worst_r = std::max(worst_r, rotation_error(got.torso_R_body, R));
                ++count;
                clamped += r.status.limit_clamped ? 1 : 0;
              }
  }
  std::printf("type %d walk grid (%d poses, %d outside the joint limits): worst %.3g m, %.3g rad\n", GetParam(),
              count, clamped, worst_p, worst_r);
  EXPECT_LT(worst_p, kPosTol_m);
  EXPECT_LT(worst_r, kRotTol_rad);
}

// Too far: the documented answer keeps the orientation, puts the roll point on the ray from the
// hip centre through the requested one, with the ankle pitch point at exactly reach_max from the
// hip (the knee at its straightest allowed angle). Too near: the same at reach_min.
TEST_P(LegIk, UnreachableTargetsGiveTheDocumentedNearestPose) {
  std::mt19937 rng(11);
  for (const Side s : {Side::Left, Side::Right}) {
    const auto j = leg_joints(s);
    for (int k = 0; k < 200; ++k) {
      // A reachable pose with a random direction, then moved along the ray from the hip.
      LegAngles q = random_angles(s, rng, 0.05);
      q[3] = std::uniform_real_distribution<double>(-1.2, -0.3)(rng);
      const BodyPose base = sole(s, q);
      const Eigen::Vector3d hip = fk_.torso_p_anchor_m[index(j[0])];
      const Eigen::Vector3d roll = fk_.torso_p_anchor_m[index(j[5])];
      const bool far = k % 2 == 0;
      const double scale = far ? 2.0 : 0.05;
      const Eigen::Vector3d target_roll = hip + scale * (roll - hip);
      const Eigen::Vector3d target_p = base.torso_p_body_m + (target_roll - roll);
      const LegIkResult r = solve_leg_ik(leg(s), base.torso_R_body, target_p);
      ASSERT_TRUE(r.status.reach_clamped) << k;
      const BodyPose got = sole(s, r.angles_rad);
      const Eigen::Vector3d got_hip = fk_.torso_p_anchor_m[index(j[0])];
      const Eigen::Vector3d got_ankle = fk_.torso_p_anchor_m[index(j[4])];
      const Eigen::Vector3d got_roll = fk_.torso_p_anchor_m[index(j[5])];
      if (r.status.limit_clamped) continue;  // the orientation itself needed a clamped joint
      EXPECT_LT(rotation_error(got.torso_R_body, base.torso_R_body), kRotTol_rad) << k;
      const Eigen::Vector3d ray = (target_roll - hip).normalized();
      EXPECT_LT((got_roll - got_hip).cross(ray).norm(), kPosTol_m) << k;
      EXPECT_GT((got_roll - got_hip).dot(ray), 0.0) << k;
      EXPECT_NEAR((got_ankle - got_hip).norm(), far ? leg(s).reach_max_m : leg(s).reach_min_m, kPosTol_m) << k;
      EXPECT_NEAR(r.angles_rad[3], far ? std::min(leg(s).upper_rad[3], leg(s).knee_straight_rad) : leg(s).lower_rad[3],
                  1e-6) << k;
    }
  }
}

TEST_P(LegIk, JointLimitViolationsAreClampedAndReported) {
  // A right foot turned inwards by 20 deg needs a positive hip yaw-pitch (limit +1 deg).
  const Side s = Side::Right;
  const BodyPose zero = sole(s, LegAngles{});
  const Eigen::Vector3d p = zero.torso_p_body_m + Eigen::Vector3d(0, 0, 0.04);
  const LegIkResult r = solve_leg_ik(leg(s), rpy(0, 0, deg_to_rad(20)), p);
  EXPECT_TRUE(r.status.limit_clamped);
  EXPECT_FALSE(r.status.reach_clamped);
  EXPECT_DOUBLE_EQ(r.angles_rad[0], leg(s).upper_rad[0]);
  for (std::size_t i = 0; i < 6; ++i) {
    EXPECT_TRUE(std::isfinite(r.angles_rad[i]));
    EXPECT_GE(r.angles_rad[i], leg(s).lower_rad[i]);
    EXPECT_LE(r.angles_rad[i], leg(s).upper_rad[i]);
  }
}

TEST_P(LegIk, NeverNaN) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  const LegIkResult r = solve_leg_ik(leg(Side::Left), Eigen::Matrix3d::Identity(), Eigen::Vector3d(nan, 0, -0.3));
  EXPECT_TRUE(r.status.invalid_input);
  for (double a : r.angles_rad) EXPECT_TRUE(std::isfinite(a));
  // Degenerate but finite targets: at the hip centre, straight up, upside down, 1 km away.
  const Eigen::Vector3d hip = leg(Side::Left).torso_p_hip_m;
  const std::vector<std::pair<Eigen::Matrix3d, Eigen::Vector3d>> targets{
      {Eigen::Matrix3d::Identity(), hip},
      {Eigen::Matrix3d::Identity(), hip + Eigen::Vector3d(0, 0, 0.2)},
      {rpy(kPi, 0, 0), hip + Eigen::Vector3d(0, 0, -0.2)},
      {rpy(0, kPi / 2, 0), hip + Eigen::Vector3d(0.03, 0, -0.2)},
      {Eigen::Matrix3d::Identity(), Eigen::Vector3d(1000, -1000, 1000)},
  };
  for (const auto& [R, p] : targets) {
    for (const Side s : {Side::Left, Side::Right}) {
      const LegIkResult t = solve_leg_ik(leg(s), R, p);
      for (std::size_t i = 0; i < 6; ++i) {
        EXPECT_TRUE(std::isfinite(t.angles_rad[i]));
        EXPECT_GE(t.angles_rad[i], leg(s).lower_rad[i]);
        EXPECT_LE(t.angles_rad[i], leg(s).upper_rad[i]);
      }
    }
  }
  const LegIkResult u = solve_leg_ik(leg(Side::Right), Eigen::Matrix3d::Constant(inf), hip);
  EXPECT_TRUE(u.status.invalid_input);
}

// The mirror image of a right-leg target gives the left leg the same hip yaw-pitch, pitch and
// knee angles and the opposite roll angles (robot_model.hpp's mirror rule).
TEST_P(LegIk, LeftRightMirrorSymmetry) {
  std::mt19937 rng(3);
  double worst = 0.0;
  for (int k = 0; k < 500; ++k) {
    const LegAngles q = random_angles(Side::Right, rng);
    const BodyPose right = sole(Side::Right, q);
    const LegIkResult rr = solve_leg_ik(leg(Side::Right), right.torso_R_body, right.torso_p_body_m);
    const LegIkResult rl = solve_leg_ik(leg(Side::Left), kMirror * right.torso_R_body * kMirror,
                                        kMirror * right.torso_p_body_m);
    const std::array<double, 6> sign{1, -1, 1, 1, 1, -1};
    for (std::size_t i = 0; i < 6; ++i) {
      // Compare where both sides' limits allow the mirrored angle.
      if (rr.status.exact() && rl.status.exact())
        worst = std::max(worst, std::abs(rl.angles_rad[i] - sign[i] * rr.angles_rad[i]));
    }
  }
  EXPECT_LT(worst, 1e-9);
}

// FACTS.md / the squat program: raising the foot straight up flexes the knee (negative) with
// positive hip pitch and ankle pitch, nothing else.
TEST_P(LegIk, JointSignsFollowTheServerConventions) {
  for (const Side s : {Side::Left, Side::Right}) {
    const BodyPose zero = sole(s, LegAngles{});
    const Eigen::Matrix3d I = Eigen::Matrix3d::Identity();
    const LegIkResult up = solve_leg_ik(leg(s), I, zero.torso_p_body_m + Eigen::Vector3d(0, 0, 0.05));
    ASSERT_TRUE(up.status.exact());
    EXPECT_LT(up.angles_rad[3], -0.1);  // knee flexes negative
    EXPECT_GT(up.angles_rad[2], 0.05);  // hip pitch positive
    EXPECT_GT(up.angles_rad[4], 0.05);  // ankle pitch positive
    EXPECT_NEAR(up.angles_rad[0], 0.0, 1e-12);
    EXPECT_NEAR(up.angles_rad[1], 0.0, 1e-12);
    EXPECT_NEAR(up.angles_rad[5], 0.0, 1e-12);
    EXPECT_NEAR(up.angles_rad[2] + up.angles_rad[3] + up.angles_rad[4], 0.0, 1e-12);  // foot flat
    // Foot forward: more hip pitch. Foot to the robot's left: positive hip roll (FACTS.md).
    const Eigen::Vector3d crouch = zero.torso_p_body_m + Eigen::Vector3d(0, 0, 0.04);
    const LegIkResult fwd = solve_leg_ik(leg(s), I, crouch + Eigen::Vector3d(0.03, 0, 0));
    const LegIkResult mid = solve_leg_ik(leg(s), I, crouch);
    EXPECT_GT(fwd.angles_rad[2], mid.angles_rad[2]);
    const LegIkResult left = solve_leg_ik(leg(s), I, crouch + Eigen::Vector3d(0, 0.02, 0));
    EXPECT_GT(left.angles_rad[1], 0.0);
    EXPECT_NEAR(left.angles_rad[5], -left.angles_rad[1], 1e-12);  // sole kept level
    // Toes turned outward (left CCW, right CW): negative hip yaw-pitch on both legs.
    const double out = s == Side::Left ? 1.0 : -1.0;
    const LegIkResult yaw = solve_leg_ik(leg(s), rpy(0, 0, out * deg_to_rad(15)), crouch);
    ASSERT_TRUE(yaw.status.exact());
    EXPECT_LT(yaw.angles_rad[0], -0.1);
  }
}

// The server's squat recording (type 0 and 4): the recorded HJ angles -> FK -> IK gives them back.
TEST(LegIkRecorded, SquatAnglesOfTheRealServerComeBack) {
  for (const auto& [file, type] : std::vector<std::pair<std::string, int>>{
           {"squat_type0_k10.csv", 0}, {"squat_type4_k10.csv", 4}, {"step_gait_type0_k10.csv", 0}}) {
    const RobotModel model = load(type);
    const KinematicModel kin = make_kinematic_model(model);
    const std::array<LegIkModel, 2> legs{make_leg_ik_model(model, Side::Left), make_leg_ik_model(model, Side::Right)};
    std::ifstream in(strider::testing::simspark_dir() / "reference/dynamic" / file);
    ASSERT_TRUE(in) << file;
    std::string line;
    std::getline(in, line);
    std::vector<std::string> header;
    {
      std::stringstream ss(line);
      std::string h;
      while (std::getline(ss, h, ',')) header.push_back(h);
    }
    auto column = [&](std::string_view name) {
      for (std::size_t i = 0; i < header.size(); ++i)
        if (header[i] == name) return i;
      ADD_FAILURE() << "no column " << name;
      return std::size_t{0};
    };
    int rows = 0;
    double worst = 0.0, max_knee = 0.0;
    FkResult fk;
    while (std::getline(in, line)) {
      std::vector<std::string> c;
      std::stringstream ss(line);
      std::string f;
      while (std::getline(ss, f, ',')) c.push_back(f);
      JointArray<double> q{};
      q.fill(0.0);
      for (const Side s : {Side::Left, Side::Right})
        for (JointId jid : leg_joints(s)) q[index(jid)] = deg_to_rad(std::stod(c[column(names(jid).perceptor)]));
      forward_kinematics(kin, q, fk);
      for (const Side s : {Side::Left, Side::Right}) {
        const LegIkResult r = solve_leg_ik(legs[s == Side::Left ? 0 : 1], fk.sole(s).torso_R_body, fk.sole(s).torso_p_body_m);
        const auto j = leg_joints(s);
        for (std::size_t i = 0; i < 6; ++i) {
          const double expected = q[index(j[i])];
          // Angles just past a limit (the server's stops overshoot) come back clamped.
          const double clamped = std::clamp(expected, legs[s == Side::Left ? 0 : 1].lower_rad[i],
                                            legs[s == Side::Left ? 0 : 1].upper_rad[i]);
          worst = std::max(worst, std::abs(r.angles_rad[i] - clamped));
        }
        max_knee = std::max(max_knee, -q[index(j[3])]);
      }
      ++rows;
    }
    EXPECT_GT(rows, 500) << file;
    EXPECT_GT(max_knee, deg_to_rad(39.0)) << file;  // the recordings do flex the knees
    EXPECT_LT(worst, 1e-9) << file;
  }
}

TEST_P(LegIk, SolveDoesNotAllocate) {
  const BodyPose target = sole(Side::Left, LegAngles{0.0, 0.1, 0.4, -0.8, 0.4, -0.1});
  const strider::testing::AllocationCounter counter;
  double sink = 0.0;
  for (int k = 0; k < 100; ++k) sink += solve_leg_ik(leg(Side::Left), target.torso_R_body, target.torso_p_body_m).angles_rad[2];
  EXPECT_EQ(counter.count(), 0u);
  EXPECT_TRUE(std::isfinite(sink));
}

TEST_P(LegIk, ArmTargetsAreClampedToTheLimits) {
  const ArmTargetModel arms = make_arm_target_model(model_);
  JointArray<double> targets{};
  targets.fill(0.0);
  const ArmAngles left{deg_to_rad(150), deg_to_rad(30), deg_to_rad(-20), deg_to_rad(-45)};
  ArmTargetStatus st = set_arm_targets(arms, Side::Left, left, targets);
  EXPECT_TRUE(st.limit_clamped);
  EXPECT_NEAR(targets[index(JointId::LShoulderPitch)], deg_to_rad(120), 1e-12);
  EXPECT_NEAR(targets[index(JointId::LShoulderRoll)], deg_to_rad(30), 1e-12);
  st = set_arm_targets(arms, Side::Right, mirrored(left), targets);
  EXPECT_NEAR(targets[index(JointId::RShoulderRoll)], deg_to_rad(-30), 1e-12);
  EXPECT_NEAR(targets[index(JointId::RElbowYaw)], deg_to_rad(20), 1e-12);
  EXPECT_NEAR(targets[index(JointId::RElbowRoll)], deg_to_rad(45), 1e-12);
  // A left shoulder roll of -30 deg is outside [-1, 95] deg: clamped to -1.
  st = set_arm_targets(arms, Side::Left, ArmAngles{0, deg_to_rad(-30), 0, 0}, targets);
  EXPECT_TRUE(st.limit_clamped);
  EXPECT_NEAR(targets[index(JointId::LShoulderRoll)], deg_to_rad(-1), 1e-12);
  st = set_arm_targets(arms, Side::Left, ArmAngles{std::numeric_limits<double>::quiet_NaN(), 0, 0, 0}, targets);
  EXPECT_TRUE(st.invalid_input);
  EXPECT_NEAR(targets[index(JointId::LShoulderPitch)], 0.0, 1e-12);  // kept
}

INSTANTIATE_TEST_SUITE_P(AllTypes, LegIk, ::testing::Values(0, 1, 2, 3, 4));

}  // namespace
}  // namespace strider::robot
