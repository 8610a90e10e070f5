// Forward kinematics and the two-mass split against independent references: the YAML's zero
// pose, Eigen's AngleAxis rotation of each subtree about its hinge, left/right mirror symmetry,
// FACTS.md's sign conventions, and a count of heap allocations in the FK call.
#include "strider/robot/kinematics.hpp"
#include "strider/robot/robot_model.hpp"
#include "strider/robot/two_mass.hpp"
#include "allocation_counter.hpp"
#include "strider_test_paths.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cmath>
#include <cstdio>
#include <new>
#include <random>

namespace strider::robot {
namespace {

constexpr double kTol = 1e-12;

RobotModel load(int type) {
  return load_robot_model(strider::testing::source_dir() / "config/robots/nao.yaml", type);
}

JointArray<double> zeros() {
  JointArray<double> q{};
  q.fill(0.0);
  return q;
}

// A random pose inside the joint limits.
JointArray<double> random_pose(const RobotModel& m, std::mt19937& rng) {
  JointArray<double> q = zeros();
  for (const Hinge& h : m.hinges) q[index(h.id)] = std::uniform_real_distribution<double>(h.lower_rad, h.upper_rad)(rng);
  return q;
}

// Is body b in the subtree moved by joint j (b == child or a descendant)? From the model's
// parent links, independently of the FK.
bool in_subtree(const RobotModel& m, BodyId b, JointId j) {
  std::optional<BodyId> cur = b;
  while (cur) {
    if (*cur == child_body(j)) return true;
    cur = m.body(*cur).parent;
  }
  return false;
}

void expect_pose_near(const BodyPose& a, const Eigen::Matrix3d& r, const Eigen::Vector3d& p, double tol,
                      const std::string& what) {
  EXPECT_LE((a.torso_R_body - r).cwiseAbs().maxCoeff(), tol) << what;
  EXPECT_LE((a.torso_p_body_m - p).norm(), tol) << what << ": (" << a.torso_p_body_m.transpose()
                                               << ") vs (" << p.transpose() << ")";
}

class Fk : public ::testing::TestWithParam<int> {
 protected:
  void SetUp() override {
    model_ = load(GetParam());
    kin_ = make_kinematic_model(model_);
  }
  RobotModel model_;
  KinematicModel kin_;
  FkResult fk_;
};

TEST_P(Fk, ZeroPoseIsTheYamlPositions) {
  forward_kinematics(kin_, zeros(), fk_);
  Eigen::Vector3d weighted = Eigen::Vector3d::Zero();
  for (const Body& b : model_.bodies) {
    expect_pose_near(fk_.body(b.id), Eigen::Matrix3d::Identity(), b.torso_p_body_m, kTol, b.name);
    weighted += b.mass_kg * b.torso_p_body_m;
  }
  for (const Hinge& h : model_.hinges) {
    EXPECT_LT((fk_.torso_p_anchor_m[index(h.id)] - h.torso_p_anchor_m).norm(), kTol);
    EXPECT_LT((fk_.torso_axis[index(h.id)] - h.axis).norm(), kTol);
  }
  EXPECT_LT((fk_.torso_p_com_m - weighted / model_.total_mass_kg).norm(), kTol);
  for (const Side s : {Side::Left, Side::Right})
    expect_pose_near(fk_.sole(s), Eigen::Matrix3d::Identity(), model_.foot(s).torso_p_sole_m, kTol, "sole");
}

// Moving one hinge from the zero pose rotates exactly its subtree about its anchor and axis.
TEST_P(Fk, OneHingeRotatesItsSubtreeFromZero) {
  for (const Hinge& h : model_.hinges) {
    for (const double angle : {0.3, -0.7}) {
      JointArray<double> q = zeros();
      q[index(h.id)] = angle;
      forward_kinematics(kin_, q, fk_);
      const Eigen::Matrix3d rot = Eigen::AngleAxisd(angle, h.axis).toRotationMatrix();
      for (const Body& b : model_.bodies) {
        const std::string what = std::string(names(h.id).label) + " -> " + b.name;
        if (in_subtree(model_, b.id, h.id)) {
          expect_pose_near(fk_.body(b.id), rot,
                           h.torso_p_anchor_m + rot * (b.torso_p_body_m - h.torso_p_anchor_m), 1e-12, what);
        } else {
          expect_pose_near(fk_.body(b.id), Eigen::Matrix3d::Identity(), b.torso_p_body_m, 1e-12, what);
        }
      }
    }
  }
}

// From any pose, changing one joint by d rotates its subtree by d about the hinge's current
// axis through its current anchor (both carried by the parent body).
TEST_P(Fk, OneHingeRotatesItsSubtreeFromAnyPose) {
  std::mt19937 rng(42 + GetParam());
  FkResult moved;
  for (int trial = 0; trial < 20; ++trial) {
    const JointArray<double> q = random_pose(model_, rng);
    forward_kinematics(kin_, q, fk_);
    for (const Hinge& h : model_.hinges) {
      const double d = 0.2;
      JointArray<double> q2 = q;
      q2[index(h.id)] += d;
      forward_kinematics(kin_, q2, moved);
      const BodyPose& parent = fk_.body(h.parent);
      const Eigen::Vector3d anchor =
          parent.torso_p_body_m + parent.torso_R_body * (h.torso_p_anchor_m - model_.body(h.parent).torso_p_body_m);
      const Eigen::Vector3d axis = parent.torso_R_body * h.axis;
      const Eigen::Matrix3d rot = Eigen::AngleAxisd(d, axis).toRotationMatrix();
      for (const Body& b : model_.bodies) {
        const BodyPose& before = fk_.body(b.id);
        const std::string what = std::string(names(h.id).label) + " -> " + b.name;
        if (in_subtree(model_, b.id, h.id)) {
          expect_pose_near(moved.body(b.id), rot * before.torso_R_body,
                           anchor + rot * (before.torso_p_body_m - anchor), 1e-12, what);
        } else {
          expect_pose_near(moved.body(b.id), before.torso_R_body, before.torso_p_body_m, 0.0, what);
        }
      }
    }
  }
}

// The mirror image (y -> -y) of a pose is the pose with left and right swapped, the pitch-type
// joints unchanged and the roll/yaw-type joints negated.
TEST_P(Fk, LeftRightMirrorSymmetry) {
  const auto sign = [](JointId j) {
    switch (j) {
      case JointId::HeadYaw:
      case JointId::LShoulderRoll: case JointId::RShoulderRoll:
      case JointId::LElbowYaw: case JointId::RElbowYaw:
      case JointId::LElbowRoll: case JointId::RElbowRoll:
      case JointId::LHipRoll: case JointId::RHipRoll:
      case JointId::LAnkleRoll: case JointId::RAnkleRoll:
        return -1.0;
      default:
        return 1.0;
    }
  };
  const auto mirror_body = [](BodyId b) {
    std::string n(name_of(b));
    if (n[0] == 'l') n[0] = 'r'; else if (n[0] == 'r') n[0] = 'l';
    return body_from_name(n).value_or(b);
  };
  const Eigen::Matrix3d m = Eigen::Vector3d(1, -1, 1).asDiagonal();
  std::mt19937 rng(7);
  FkResult mirrored;
  for (int trial = 0; trial < 50; ++trial) {
    JointArray<double> q = random_pose(model_, rng);
    JointArray<double> qm = zeros();
    for (const Hinge& h : model_.hinges) qm[index(mirror(h.id))] = sign(h.id) * q[index(h.id)];
    forward_kinematics(kin_, q, fk_);
    forward_kinematics(kin_, qm, mirrored);
    for (const Body& b : model_.bodies) {
      const BodyPose& p = fk_.body(b.id);
      expect_pose_near(mirrored.body(mirror_body(b.id)), m * p.torso_R_body * m, m * p.torso_p_body_m, 1e-12, b.name);
    }
    EXPECT_LT((mirrored.torso_p_com_m - m * fk_.torso_p_com_m).norm(), 1e-12);
  }
}

// FACTS.md's sign conventions.
TEST_P(Fk, JointSignConventions) {
  forward_kinematics(kin_, zeros(), fk_);
  const FkResult zero = fk_;
  const double a = 0.4;
  for (const Side s : {Side::Left, Side::Right}) {
    const auto leg = leg_joints(s);
    const BodyId shank = s == Side::Left ? BodyId::LShank : BodyId::RShank;
    const BodyId foot = s == Side::Left ? BodyId::LFoot : BodyId::RFoot;
    const BodyId lower_arm = s == Side::Left ? BodyId::LLowerArm : BodyId::RLowerArm;
    JointArray<double> q = zeros();

    // Hip pitch +: the thigh (and the knee below it) moves forward.
    q[index(leg[2])] = a;
    forward_kinematics(kin_, q, fk_);
    EXPECT_GT(fk_.body(shank).torso_p_body_m.x(), zero.body(shank).torso_p_body_m.x() + 0.05);

    // Knee -: flexes, the shank swings backwards.
    q = zeros();
    q[index(leg[3])] = -a;
    forward_kinematics(kin_, q, fk_);
    EXPECT_LT(fk_.body(foot).torso_p_body_m.x(), zero.body(foot).torso_p_body_m.x() - 0.03);

    // Ankle pitch +: lifts the toes (the foot's forward axis points up).
    q = zeros();
    q[index(leg[4])] = a;
    forward_kinematics(kin_, q, fk_);
    EXPECT_GT((fk_.body(foot).torso_R_body * Eigen::Vector3d::UnitX()).z(), 0.3);

    // Shoulder pitch +: raises the arm (0 = pointing forward).
    q = zeros();
    q[index(arm_joints(s)[0])] = a;
    forward_kinematics(kin_, q, fk_);
    EXPECT_GT(fk_.body(lower_arm).torso_p_body_m.z(), zero.body(lower_arm).torso_p_body_m.z() + 0.03);

    // Hip roll + on either leg: the foot moves to the robot's left relative to the torso, so with
    // the feet fixed the torso shifts to the robot's right.
    q = zeros();
    q[index(leg[1])] = a;
    forward_kinematics(kin_, q, fk_);
    EXPECT_GT(fk_.sole(s).torso_p_body_m.y(), zero.sole(s).torso_p_body_m.y() + 0.05);
  }
  // Both hip rolls + : the torso, seen from the (fixed) feet, is to their right.
  JointArray<double> q = zeros();
  q[index(JointId::LHipRoll)] = a;
  q[index(JointId::RHipRoll)] = a;
  forward_kinematics(kin_, q, fk_);
  const double feet_mid_y = 0.5 * (fk_.sole(Side::Left).torso_p_body_m.y() + fk_.sole(Side::Right).torso_p_body_m.y());
  EXPECT_LT(0.0 - feet_mid_y, -0.05);  // torso centre (y = 0) lies to the right of the feet
}

TEST_P(Fk, DoesNotAllocate) {
  std::mt19937 rng(3);
  const JointArray<double> q = random_pose(model_, rng);
  forward_kinematics(kin_, q, fk_);  // warm up
  const strider::testing::AllocationCounter counter;
  for (int i = 0; i < 100; ++i) {
    forward_kinematics(kin_, q, fk_);
    const TwoMassModel t = two_mass_model(kin_, fk_, Side::Left);
    EXPECT_GT(t.torso_mass_kg, 0.0);
  }
  EXPECT_EQ(counter.count(), 0u);
  // The counter works: an operator new call is counted.
  const strider::testing::AllocationCounter probe;
  void* p = ::operator new(16);
  ::operator delete(p);
  EXPECT_EQ(probe.count(), 1u);
}

// ---- Two-mass model (paper eq. (4)) ---------------------------------------------------------

TEST_P(Fk, TwoMassSplitAddsUpToTheWholeRobot) {
  std::mt19937 rng(11);
  for (int trial = 0; trial < 20; ++trial) {
    forward_kinematics(kin_, random_pose(model_, rng), fk_);
    for (const Side s : {Side::Left, Side::Right}) {
      const TwoMassModel t = two_mass_model(kin_, fk_, s);
      EXPECT_NEAR(t.torso_mass_kg + t.lower_body_mass_kg, 4.6071, 1e-12);
      // The two centres recombine to the whole-body COM.
      const Eigen::Vector3d recombined =
          (t.torso_mass_kg * t.sole_p_torso_com_m + t.lower_body_mass_kg * t.sole_p_lower_body_com_m) /
          (t.torso_mass_kg + t.lower_body_mass_kg);
      EXPECT_LT((recombined - t.sole_p_com_m).norm(), 1e-12);
      EXPECT_DOUBLE_EQ(t.z_c_m, t.sole_p_lower_body_com_m.z());
      EXPECT_DOUBLE_EQ(t.z_to_m, t.sole_p_torso_com_m.z());
      EXPECT_NEAR(t.torso_length_m, (t.sole_p_torso_com_m - t.sole_p_hip_pivot_m).norm(), 1e-12);
      // eq. (4): mu = (1 + alpha) / (1 + alpha beta) omega^2 with omega^2 = g / z_c is g over the
      // whole-body COM height (the two masses' ZMP is the whole robot's).
      if (t.z_c_m > 0.02) {
        const double mu = (1.0 + t.alpha()) / (1.0 + t.alpha() * t.beta()) * 9.81 / t.z_c_m;
        EXPECT_NEAR(mu, 9.81 / t.sole_p_com_m.z(), 1e-9 * std::abs(mu));
      }
    }
  }
}

// Torso mass: torso + neck + head + both arms, from the rsg's masses (FACTS.md).
TEST_P(Fk, TwoMassMassesAtZeroPose) {
  forward_kinematics(kin_, zeros(), fk_);
  const TwoMassModel t = two_mass_model(kin_, fk_, Side::Left);
  const double torso = 1.2171 + 0.05 + 0.35 + 2 * (0.07 + 0.15 + 0.035 + 0.2);
  EXPECT_NEAR(t.torso_mass_kg, torso, 1e-12);
  EXPECT_NEAR(t.lower_body_mass_kg, 4.6071 - torso, 1e-12);
  // At the zero pose the sole frame is the torso frame moved to the sole point: the heights are
  // the mass-weighted zero-pose z of each group minus the sole's z.
  double torso_z = 0.0;
  double lower_z = 0.0;
  for (const Body& b : model_.bodies) {
    const bool upper = b.id == BodyId::Torso || b.id == BodyId::Neck || b.id == BodyId::Head ||
                       b.name.find("arm") != std::string::npos || b.name.find("shoulder") != std::string::npos ||
                       b.name.find("elbow") != std::string::npos;
    (upper ? torso_z : lower_z) += b.mass_kg * b.torso_p_body_m.z();
  }
  const double sole_z = model_.foot(Side::Left).torso_p_sole_m.z();
  EXPECT_NEAR(t.z_to_m, torso_z / torso - sole_z, 1e-12);
  EXPECT_NEAR(t.z_c_m, lower_z / (4.6071 - torso) - sole_z, 1e-12);
  EXPECT_GT(t.z_to_m, t.z_c_m);
  EXPECT_GT(t.beta(), 1.0);
}

// Pitching the torso about the hips (both hip pitches by th, feet fixed) turns the vector from the
// hip pivot to the torso mass by th about the pitch axis, in the foot frame: l stays the same.
TEST_P(Fk, TorsoLengthIsTheRadiusOfTheTorsoPitchAboutTheHips) {
  forward_kinematics(kin_, zeros(), fk_);
  const TwoMassModel t0 = two_mass_model(kin_, fk_, Side::Left);
  const Eigen::Vector3d v0 = t0.sole_p_torso_com_m - t0.sole_p_hip_pivot_m;
  for (const double th : {0.1, 0.3, -0.2}) {
    JointArray<double> q = zeros();
    q[index(JointId::LHipPitch)] = th;
    q[index(JointId::RHipPitch)] = th;
    forward_kinematics(kin_, q, fk_);
    const TwoMassModel t = two_mass_model(kin_, fk_, Side::Left);
    EXPECT_NEAR(t.torso_length_m, t0.torso_length_m, 1e-12);
    // The legs turned by th about -y relative to the torso: the torso turned by -th about -y
    // (= +th about +y... i.e. forward lean for th > 0) relative to the feet.
    const Eigen::Vector3d expected = Eigen::AngleAxisd(-th, -Eigen::Vector3d::UnitY()) * v0;
    EXPECT_LT(((t.sole_p_torso_com_m - t.sole_p_hip_pivot_m) - expected).norm(), 1e-12);
    // The legs stay put in the foot frame (hip1 and hip2 sit on the pitch axis).
    EXPECT_LT((t.sole_p_lower_body_com_m - t0.sole_p_lower_body_com_m).norm(), 1e-12);
  }
}

INSTANTIATE_TEST_SUITE_P(AllTypes, Fk, ::testing::Values(0, 1, 2, 3, 4));

TEST(TwoMass, Type0ZeroPoseFigures) {
  const RobotModel m = load(0);
  const KinematicModel k = make_kinematic_model(m);
  FkResult fk;
  forward_kinematics(k, zeros(), fk);
  const TwoMassModel t = two_mass_model(k, fk, Side::Left);
  std::printf("type 0, zero pose, left sole: m_c %.4f kg, m_to %.4f kg, z_c %.5f m, z_to %.5f m, "
              "l %.5f m, alpha %.4f, beta %.4f, COM height %.5f m\n",
              t.lower_body_mass_kg, t.torso_mass_kg, t.z_c_m, t.z_to_m, t.torso_length_m, t.alpha(),
              t.beta(), t.sole_p_com_m.z());
  // Hand computation from FACTS.md's body table: torso-mass bodies' mass-weighted z
  // (1.2171*0 + 0.05*0.09 + 0.35*0.155 + 2*(0.07*0.075 + 0.15*0.075 + 0.035*0.084 + 0.2*0.084)) / 2.5271.
  const double zto = (0.05 * 0.09 + 0.35 * 0.155 + 2 * (0.07 * 0.075 + 0.15 * 0.075 + 0.035 * 0.084 + 0.2 * 0.084)) / 2.5271;
  EXPECT_NEAR(t.z_to_m, zto + 0.385, 1e-12);
  const double zc = 2 * (0.09 * -0.115 + 0.125 * -0.115 + 0.275 * -0.155 + 0.225 * -0.28 + 0.125 * -0.335 + 0.2 * -0.375) / 2.08;
  EXPECT_NEAR(t.z_c_m, zc + 0.385, 1e-12);
}

}  // namespace
}  // namespace strider::robot
