// The residual policy's forward pass (67 -> 64 -> 64 -> 9, tanh) and the whole walk tick
// (FK, estimator, state machine, planners, LQG, two IK passes, policy, servo), walking, on a
// perception whose joints follow the commands (kinematic plant).
#include <benchmark/benchmark.h>

#include <cmath>

#include "strider/policy/residual_policy.hpp"
#include "strider/walk/walk_engine.hpp"
#include "strider_test_paths.hpp"

namespace {

using namespace strider;

policy::Mlp dense_network() {
  policy::Mlp z = policy::Mlp::zeros(policy::kObservationSize, {64, 64}, policy::kActionSize);
  std::vector<policy::DenseLayer> layers = z.layers();
  for (policy::DenseLayer& l : layers)
    for (Eigen::Index i = 0; i < l.weight.size(); ++i) l.weight.data()[i] = 0.05 * std::sin(0.37 * static_cast<double>(i));
  return policy::Mlp(layers, policy::Activation::Tanh, z.scaling());
}

void BM_MlpForward(benchmark::State& state) {
  const policy::Mlp net = dense_network();
  policy::MlpWorkspace ws(net);
  policy::Observation x = policy::Observation::Random();
  policy::Action y;
  for (auto _ : state) {
    policy::forward(net, x, ws, y);
    benchmark::DoNotOptimize(y.data());
    x[0] += 1e-9;
  }
}
BENCHMARK(BM_MlpForward);

void BM_WalkTick(benchmark::State& state) {
  const robot::RobotModel model = robot::load_robot_model(strider::testing::source_dir() / "config/robots/nao.yaml", 0);
  walk::WalkEngineConfig c = walk::default_walk_engine_config();
  c.machine.emergency.limits.max_controller_error_m = 1.0;  // the kinematic plant has no pendulum dynamics
  walk::WalkEngine engine(model, c, policy::ResidualPolicy(dense_network()));
  protocol::Perception p;
  p.has_gyro = p.has_accel = true;
  p.accel_m_s2 = {0, 0, kGravity_m_s2};
  for (const protocol::FootSensor f : {protocol::FootSensor::LeftFoot, protocol::FootSensor::RightFoot}) {
    p.foot_contact(f).contact = true;
    p.foot_contact(f).force_n = {0, 0, 25};
  }
  control::JointServo servo(control::servo_limits(model), c.machine.servo);
  engine.set_command({0.04, 0.0, 0.1}, true);
  for (auto _ : state) {
    const protocol::EffectorCommand& cmd = walk::tick_alone(engine, servo, p);
    for (std::size_t j = 0; j < model.joint_count(); ++j) p.joint_angle_rad[j] += cmd.hinge_speed_rad_s[j] * kCycle_s;
    benchmark::DoNotOptimize(&cmd);
  }
}
BENCHMARK(BM_WalkTick);

}  // namespace

BENCHMARK_MAIN();
