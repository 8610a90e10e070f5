// The whole agent cycle on perceptions recorded from the real server
// (simspark/captures/perception_300_nao_hetero_type0.txt, cycled): decode the perception text,
// poll the (empty) steering socket, the motion stage and its head control, the walking engine
// (estimate, state machine, planners, LQG, IK, residual policy: the 67-64-64-9 network of
// params/policy/zero.policy, servo), the world model (a See with landmarks every third cycle:
// forward kinematics of the head, the EKF's updates), encode the effector text. Reports the
// median and the 99th percentile of the per-cycle time, measured cycle by cycle (counters
// median_us, p99_us; target p99 <= 100 us, the cycle is 20 ms).
//   walking:  PlayOn with --walk 0.5 0 0.25 and the emergency triggers off (a recorded
//             standing robot does not follow the targets; with the triggers on the controller
//             error would stop the walk), so every stage runs in every cycle;
//   shipped:  the shipped parameters as they are (the walk may end up in Emergency);
//   playing:  --play (the soccer player decides every cycle, hears and says its claim) with the
//             triggers off as in walking.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "capture_files.hpp"
#include "strider/agent/agent_tick.hpp"
#include "strider/net/udp_command.hpp"
#include "strider/protocol/effector_writer.hpp"
#include "strider/protocol/perception_decoder.hpp"
#include "strider/robot/robot_model.hpp"
#include "strider/walk/walk_engine.hpp"
#include "strider_test_paths.hpp"

namespace {

using namespace strider;
namespace fs = std::filesystem;

std::vector<std::string> capture_lines() {
  return strider::testing::read_lines(strider::testing::simspark_dir() / "captures" /
                                      "perception_300_nao_hetero_type0.txt");
}

void BM_AgentCycle(benchmark::State& state, bool loose, bool play = false) {
  const std::vector<std::string> lines = capture_lines();
  if (lines.empty()) {
    state.SkipWithError("no recorded perceptions");
    return;
  }
  const fs::path root = strider::testing::source_dir();
  const robot::RobotModel model = robot::load_robot_model(root / "config/robots/nao.yaml", 0);
  walk::WalkEngineConfig config = walk::load_walk_engine_config(root / "params");
  if (loose) {
    config.machine.emergency.limits.max_controller_error_m = 10.0;
    config.machine.emergency.limits.max_com_outside_support_m = 10.0;
    config.machine.emergency.limits.max_torso_tilt_rad = 3.0;
  }
  net::UdpCommandListener listener({"127.0.0.1", 0});
  std::optional<walk::SteeringMessage> fixed;
  if (!play) fixed = walk::SteeringMessage{walk::SteeringVerb::Walk, 0.5, 0.0, 0.25, std::nullopt};
  agent::AgentTick tick(model, config, policy::ResidualPolicy::from_file(root / "params/policy/zero.policy"), fixed,
                        &listener, root / "params");
  tick.set_play(play);
  tick.set_team("Strider", 1);
  tick.set_home(-14.0, 0.0, 0.0);
  protocol::PerceptionDecoder decoder;
  protocol::Perception perception;
  protocol::EffectorWriter writer;
  std::string_view message;
  for (std::size_t k = 0; k < 50; ++k) {  // warm up (the reader's node storage grows once)
    (void)decoder.decode(lines[k % lines.size()], perception);
    (void)writer.write(tick.step(perception, protocol::PlayMode::PlayOn), message);
  }

  std::vector<double> cycle_us;
  cycle_us.reserve(1 << 20);
  std::size_t k = 0;
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    (void)decoder.decode(lines[k++ % lines.size()], perception);
    protocol::EffectorCommand cmd = tick.step(perception, protocol::PlayMode::PlayOn);
    cmd.say = tick.say();
    cmd.syn = true;
    (void)writer.write(cmd, message);
    benchmark::DoNotOptimize(message.data());
    const auto t1 = std::chrono::steady_clock::now();
    if (cycle_us.size() < cycle_us.capacity()) cycle_us.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count());
  }
  std::sort(cycle_us.begin(), cycle_us.end());
  const auto at = [&cycle_us](double q) { return cycle_us[static_cast<std::size_t>(q * static_cast<double>(cycle_us.size() - 1))]; };
  if (!cycle_us.empty()) {
    state.counters["median_us"] = at(0.5);
    state.counters["p99_us"] = at(0.99);
    state.counters["max_us"] = cycle_us.back();
  }
  state.counters["steps"] = static_cast<double>(tick.engine().telemetry().phase.steps);
}

void BM_AgentCycleWalking(benchmark::State& state) { BM_AgentCycle(state, true); }
void BM_AgentCycleShippedParams(benchmark::State& state) { BM_AgentCycle(state, false); }
void BM_AgentCyclePlaying(benchmark::State& state) { BM_AgentCycle(state, true, true); }
BENCHMARK(BM_AgentCycleWalking)->MinTime(2.0);
BENCHMARK(BM_AgentCycleShippedParams)->MinTime(2.0);
BENCHMARK(BM_AgentCyclePlaying)->MinTime(2.0);

}  // namespace

BENCHMARK_MAIN();
