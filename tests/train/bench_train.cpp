// The trainer's cost per PPO update at the shipped settings (params/train/ppo.yaml: 4096 steps,
// 10 epochs over minibatches of 64, 8 environments on 2 threads), split in two:
//   BM_PpoLearn: the network maths alone (GAE, 640 Adam steps of the 67-64-64-9 policy and its
//     value network on libtorch), the rollout made free by an environment that only echoes a
//     fixed observation; this is where the BLAS libtorch runs on shows;
//   BM_PpoStabilityUpdate: one whole update on the stability environment (rollouts on the
//     embedded simulator + the maths), the figure the trainer's progress line prints.
// Counter steps_per_s: environment steps per second of wall time.
#include <benchmark/benchmark.h>

#include <memory>

#include "strider/policy/layout.hpp"
#include "strider/robot/robot_model.hpp"
#include "strider/train/ppo.hpp"
#include "strider/train/ppo_config.hpp"
#include "strider/train/stability_env.hpp"
#include "strider/walk/walk_engine.hpp"
#include "strider_test_paths.hpp"

namespace strider::train {
namespace {

// A fixed observation with a per-step wobble, reward 0.01 plus a small part of the first action,
// episodes of 200 steps: enough variety for the losses to be ordinary numbers, no simulation cost.
class EchoEnvironment final : public Environment {
 public:
  void set_policy(const policy::Mlp& net) override {
    net_ = std::make_unique<policy::Mlp>(net);
    ws_ = policy::MlpWorkspace(*net_);
  }
  void reset(std::uint64_t seed) override { steps_ = static_cast<int>(seed % 7); }
  StepResult step(const Eigen::VectorXd& exploration, Eigen::Ref<Eigen::VectorXd> observation,
                  Eigen::Ref<Eigen::VectorXd> action) override {
    for (Eigen::Index i = 0; i < obs_.size(); ++i) obs_[i] = 0.1 * static_cast<double>((i * 7 + steps_) % 11);
    policy::forward(*net_, obs_, ws_, out_);
    out_ += exploration;
    observation = obs_;
    action = out_;
    ++steps_;
    StepResult r;
    r.reward = 0.01 + 0.001 * out_[0];
    if (steps_ >= 200) r.end = StepEnd::Truncated;
    return r;
  }
  double step_duration_s() const override { return 0.02; }

 private:
  std::unique_ptr<policy::Mlp> net_;
  policy::MlpWorkspace ws_;
  Eigen::VectorXd obs_ = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(policy::kObservationSize));
  Eigen::VectorXd out_ = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(policy::kActionSize));
  int steps_ = 0;
};

// params/train/ppo.yaml with a step budget no benchmark reaches.
TrainConfig shipped_config() {
  TrainConfig c = load_train_config(strider::testing::source_dir() / "params/train/ppo.yaml");
  c.run.total_steps = 1 << 30;
  return c;
}

void report(benchmark::State& state, const TrainConfig& c) {
  state.counters["steps_per_s"] = benchmark::Counter(static_cast<double>(c.ppo.steps_per_update),
                                                     benchmark::Counter::kIsIterationInvariantRate);
}

void BM_PpoLearn(benchmark::State& state) {
  const TrainConfig c = shipped_config();
  PpoTrainer trainer(c, policy::kObservationSize, stability_action_spec(c.stability),
                     [](std::size_t) { return std::make_unique<EchoEnvironment>(); });
  for (auto _ : state) benchmark::DoNotOptimize(trainer.update().approx_kl);
  report(state, c);
}
BENCHMARK(BM_PpoLearn)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(5.0);

void BM_PpoStabilityUpdate(benchmark::State& state) {
  const TrainConfig c = shipped_config();
  const robot::RobotModel model =
      robot::load_robot_model(strider::testing::source_dir() / "config/robots/nao.yaml", c.stability.robot_type);
  const walk::WalkEngineConfig walk = walk::load_walk_engine_config(
      strider::testing::source_dir() / "params", strider::testing::source_dir() / "params/walk_ga_two_mass.yaml");
  PpoTrainer trainer(c, policy::kObservationSize, stability_action_spec(c.stability), [&](std::size_t) {
    return std::make_unique<StabilityEnvironment>(model, walk, c.stability);
  });
  for (auto _ : state) benchmark::DoNotOptimize(trainer.update().approx_kl);
  report(state, c);
}
BENCHMARK(BM_PpoStabilityUpdate)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(20.0);

}  // namespace
}  // namespace strider::train

BENCHMARK_MAIN();
