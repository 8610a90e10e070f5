// Simulated 20 ms cycles per second for one NAO, in-process, one core: a posture servo moves the
// legs and arms every cycle (the robot never rests, so ODE's auto-disable never helps), vision
// every third cycle, perceptions built every cycle. Exact solver (dWorldStep, as the server) and
// the fast option (dWorldQuickStep); and ODE's own share (ground collision + dWorldStep only).
#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>
#include <numbers>

#include "strider/common/units.hpp"
#include "strider/robot/robot_model.hpp"
#include "strider/sim/world.hpp"
#include "strider_test_paths.hpp"

namespace {

using namespace strider;

robot::RobotModel nao0() {
  return robot::load_robot_model(strider::testing::source_dir() / "config" / "robots" / "nao.yaml", 0);
}

std::unique_ptr<sim::World> make_world(const robot::RobotModel& model, bool fast) {
  sim::WorldOptions o;
  o.fast = fast;
  auto w = std::make_unique<sim::World>(o);
  const auto r = w->add_robot(model);
  w->init_robot(r, protocol::TeamSide::Left, "Bench", 1);
  w->reset_zero_pose(r, Eigen::Vector3d(-5.0, 0.0, 0.40), 0.0);
  w->set_play_mode(protocol::PlayMode::PlayOn);
  return w;
}

void run_cycles(benchmark::State& state, bool fast, bool text) {
  const robot::RobotModel model = nao0();
  auto world = make_world(model, fast);
  const sim::RobotIndex r = 0;
  protocol::EffectorCommand cmd;
  std::uint64_t cycle = 0;
  std::int64_t restarts = 0;
  for (auto _ : state) {
    sim::World& w = *world;
    const auto& p = w.perception(r);
    const double s = std::sin(2.0 * std::numbers::pi * 0.7 * static_cast<double>(cycle) * kCycle_s);
    for (std::size_t j = 0; j < kJointCountNoToes; ++j) {
      double target = 0.0;
      const JointId id = joint_at(j);
      if (id == JointId::LHipRoll || id == JointId::RHipRoll) target = deg_to_rad(6.0 * s);
      if (id == JointId::LAnkleRoll || id == JointId::RAnkleRoll) target = deg_to_rad(-6.0 * s);
      if (id == JointId::LShoulderPitch || id == JointId::RShoulderPitch) target = deg_to_rad(30.0 * s);
      cmd.set_speed(id, 10.0 * (target - p.joint_angle_rad[j]));
    }
    w.set_command(r, cmd);
    try {
      w.step();
    } catch (const sim::SimulationError&) {
      // The fast solver can end in a NaN state on this model: start again (not timed).
      state.PauseTiming();
      world = make_world(model, fast);
      ++restarts;
      state.ResumeTiming();
      continue;
    }
    if (text) benchmark::DoNotOptimize(w.perception_text(r).size());
    ++cycle;
  }
  if (!fast && world->frozen(r)) state.SkipWithError("the robot came to rest: the benchmark must keep it moving");
  state.counters["cycles_per_s"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["restarts"] = static_cast<double>(restarts);
}

void BM_CycleExact(benchmark::State& state) { run_cycles(state, false, false); }
void BM_CycleExactWithText(benchmark::State& state) { run_cycles(state, false, true); }
void BM_CycleFast(benchmark::State& state) { run_cycles(state, true, false); }

void BM_BareOdeStep(benchmark::State& state) {
  sim::WorldOptions o;
  o.auto_disable = false;  // keep every body in the step, as in a moving robot
  sim::World w(o);
  const auto r = w.add_robot(nao0());
  w.reset_zero_pose(r, Eigen::Vector3d(-5.0, 0.0, 0.40), 0.0);
  for (int i = 0; i < 50; ++i) w.step();  // standing, feet on the ground (8 contacts)
  for (auto _ : state) sim::bare_ode_step(w);
  state.counters["steps_per_s"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

BENCHMARK(BM_CycleExact)->MinTime(2.0)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_CycleExactWithText)->MinTime(2.0)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_CycleFast)->MinTime(2.0)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_BareOdeStep)->MinTime(2.0)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
