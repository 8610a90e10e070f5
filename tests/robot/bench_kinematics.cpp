// Forward kinematics (all bodies, anchors, axes, COM, soles) and the two-mass split, per call.
#include "strider/robot/kinematics.hpp"
#include "strider/robot/two_mass.hpp"
#include "strider_test_paths.hpp"

#include <benchmark/benchmark.h>

#include <random>

namespace {

using namespace strider;
using namespace strider::robot;

void BM_ForwardKinematics(benchmark::State& state) {
  const RobotModel model =
      load_robot_model(strider::testing::source_dir() / "config/robots/nao.yaml", static_cast<int>(state.range(0)));
  const KinematicModel kin = make_kinematic_model(model);
  FkResult fk;
  std::mt19937 rng(1);
  JointArray<double> q{};
  for (const Hinge& h : model.hinges)
    q[index(h.id)] = std::uniform_real_distribution<double>(h.lower_rad, h.upper_rad)(rng);
  for (auto _ : state) {
    q[index(JointId::LKnee)] += 1e-9;  // a new pose each call
    forward_kinematics(kin, q, fk);
    benchmark::DoNotOptimize(fk.torso_p_com_m);
  }
}
BENCHMARK(BM_ForwardKinematics)->Arg(0)->Arg(4);

void BM_ForwardKinematicsAndTwoMass(benchmark::State& state) {
  const RobotModel model = load_robot_model(strider::testing::source_dir() / "config/robots/nao.yaml", 0);
  const KinematicModel kin = make_kinematic_model(model);
  FkResult fk;
  JointArray<double> q{};
  q.fill(0.1);
  for (auto _ : state) {
    q[index(JointId::LKnee)] += 1e-9;
    forward_kinematics(kin, q, fk);
    const TwoMassModel t = two_mass_model(kin, fk, Side::Left);
    benchmark::DoNotOptimize(t);
  }
}
BENCHMARK(BM_ForwardKinematicsAndTwoMass);

}  // namespace

BENCHMARK_MAIN();
