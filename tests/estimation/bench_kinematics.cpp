// One cycle's kinematics: forward kinematics (every body) + whole-body COM + both legs' IK, and
// its parts; plus one estimator step (FK included). Run a Release build:
//   bench_kinematics --benchmark_repetitions=20 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include "strider/common/units.hpp"
#include "strider/estimation/state_estimator.hpp"
#include "strider/robot/kinematics.hpp"
#include "strider/robot/leg_ik.hpp"
#include "strider/robot/robot_model.hpp"
#include "strider_test_paths.hpp"

#include <Eigen/Geometry>

#include <cmath>

namespace {

using namespace strider;

struct Setup {
  robot::RobotModel model = robot::load_robot_model(testing::source_dir() / "config/robots/nao.yaml", 0);
  robot::KinematicModel kin = robot::make_kinematic_model(model);
  robot::LegIkModel left = robot::make_leg_ik_model(model, Side::Left);
  robot::LegIkModel right = robot::make_leg_ik_model(model, Side::Right);
  JointArray<double> q{};
  Setup() {
    q.fill(0.0);
    for (const Side s : {Side::Left, Side::Right}) {
      const auto j = leg_joints(s);
      q[index(j[2])] = deg_to_rad(25);
      q[index(j[3])] = deg_to_rad(-50);
      q[index(j[4])] = deg_to_rad(25);
    }
    q[index(JointId::LShoulderPitch)] = deg_to_rad(-80);
    q[index(JointId::RShoulderPitch)] = deg_to_rad(-80);
  }
};

// A walk-like variation of the pose and of the foot targets from cycle to cycle.
double phase(long k) { return std::sin(0.1 * static_cast<double>(k)); }

void BM_FkComAndBothLegsIk(benchmark::State& state) {
  Setup s;
  robot::FkResult fk;
  long k = 0;
  for (auto _ : state) {
    const double a = phase(k++);
    JointArray<double> q = s.q;
    q[index(JointId::LHipRoll)] = 0.05 * a;
    q[index(JointId::RHipRoll)] = 0.05 * a;
    robot::forward_kinematics(s.kin, q, fk);  // every body's pose and the COM
    const Eigen::Vector3d shift(0.02 * a, 0.01 * a, 0.01 * a);
    const Eigen::Matrix3d yaw = Eigen::AngleAxisd(0.1 * a, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    const robot::LegIkResult l =
        robot::solve_leg_ik(s.left, yaw * fk.sole(Side::Left).torso_R_body, fk.sole(Side::Left).torso_p_body_m + shift);
    const robot::LegIkResult r =
        robot::solve_leg_ik(s.right, fk.sole(Side::Right).torso_R_body, fk.sole(Side::Right).torso_p_body_m - shift);
    benchmark::DoNotOptimize(fk.torso_p_com_m);
    benchmark::DoNotOptimize(l);
    benchmark::DoNotOptimize(r);
  }
}
BENCHMARK(BM_FkComAndBothLegsIk);

void BM_ForwardKinematicsAndCom(benchmark::State& state) {
  Setup s;
  robot::FkResult fk;
  long k = 0;
  for (auto _ : state) {
    JointArray<double> q = s.q;
    q[index(JointId::LHipRoll)] = 0.05 * phase(k++);
    robot::forward_kinematics(s.kin, q, fk);
    benchmark::DoNotOptimize(fk.torso_p_com_m);
  }
}
BENCHMARK(BM_ForwardKinematicsAndCom);

void BM_OneLegIk(benchmark::State& state) {
  Setup s;
  robot::FkResult fk;
  robot::forward_kinematics(s.kin, s.q, fk);
  const robot::BodyPose sole = fk.sole(Side::Left);
  long k = 0;
  for (auto _ : state) {
    const Eigen::Vector3d p = sole.torso_p_body_m + Eigen::Vector3d(0.02, 0.01, 0.01) * phase(k++);
    const robot::LegIkResult r = robot::solve_leg_ik(s.left, sole.torso_R_body, p);
    benchmark::DoNotOptimize(r);
  }
}
BENCHMARK(BM_OneLegIk);

void BM_EstimatorStepWithFk(benchmark::State& state) {
  Setup s;
  robot::FkResult fk;
  const estimation::EstimatorParams params = params::defaults<estimation::EstimatorParams>();
  estimation::EstimatorWorkspace ws;
  protocol::Perception p;
  p.has_gyro = p.has_accel = true;
  p.accel_m_s2 = Eigen::Vector3d(0.1, 0.0, 9.8);
  p.joint_angle_rad = s.q;
  p.joint_present.fill(true);
  p.foot_contact(protocol::FootSensor::LeftFoot) = {true, Eigen::Vector3d::Zero(), Eigen::Vector3d(0, 0, 20)};
  p.foot_contact(protocol::FootSensor::RightFoot) = {true, Eigen::Vector3d::Zero(), Eigen::Vector3d(0, 0, 25)};
  long k = 0;
  for (auto _ : state) {
    p.gyro_rad_s = Eigen::Vector3d(0.1, -0.2, 0.05) * phase(k++);
    const estimation::EstimatedState out = estimation::step(estimation::make_estimator_input(s.kin, p, fk), params, ws);
    benchmark::DoNotOptimize(out.support_p_com_m);
  }
}
BENCHMARK(BM_EstimatorStepWithFk);

}  // namespace

BENCHMARK_MAIN();
