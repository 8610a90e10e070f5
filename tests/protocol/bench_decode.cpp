// Decode of a recorded ~2 KB perception with vision (reader + decoder), and the writers.
// Counters: allocs_per_msg (global operator new calls per message; the target is 0) and bytes.

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdlib>
#include <string>

#include "allocation_counter.hpp"
#include "capture_files.hpp"
#include "strider/protocol/effector_writer.hpp"
#include "strider/protocol/perception_decoder.hpp"
#include "strider/protocol/perception_writer.hpp"

namespace {

using namespace strider::protocol;

// The longest perception with vision in the type-4 capture (toes: the most perceptors).
const std::string& perception_with_vision() {
  static const std::string text = [] {
    std::string best;
    for (const auto& line : strider::testing::read_lines(strider::testing::simspark_dir() / "captures" /
                                                         "perception_50_type4_toes.txt"))
      if (line.find("(See ") != std::string::npos && line.size() > best.size()) best = line;
    if (best.empty()) std::abort();
    return best;
  }();
  return text;
}

void set_allocation_counter(benchmark::State& state, const strider::testing::AllocationCounter& counter) {
  state.counters["allocs_per_msg"] =
      benchmark::Counter(static_cast<double>(counter.count()), benchmark::Counter::kAvgIterations);
}

void BM_DecodePerception(benchmark::State& state) {
  const std::string& text = perception_with_vision();
  PerceptionDecoder decoder;
  Perception p;
  if (decoder.decode(text, p)) state.SkipWithError("decode failed");
  const strider::testing::AllocationCounter counter;
  for (auto _ : state) {
    const auto err = decoder.decode(text, p);
    benchmark::DoNotOptimize(err);
    benchmark::DoNotOptimize(p.joint_angle_rad.data());
  }
  set_allocation_counter(state, counter);
  state.counters["msg_bytes"] = static_cast<double>(text.size());
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations()) * static_cast<std::int64_t>(text.size()));
}
BENCHMARK(BM_DecodePerception);

void BM_ParseOnly(benchmark::State& state) {
  const std::string& text = perception_with_vision();
  strider::sexp::Document doc;
  if (doc.parse(text)) state.SkipWithError("parse failed");
  const strider::testing::AllocationCounter counter;
  for (auto _ : state) {
    const auto err = doc.parse(text);
    benchmark::DoNotOptimize(err);
  }
  set_allocation_counter(state, counter);
}
BENCHMARK(BM_ParseOnly);

void BM_WritePerception(benchmark::State& state) {
  PerceptionDecoder decoder;
  Perception p;
  if (decoder.decode(perception_with_vision(), p)) state.SkipWithError("decode failed");
  PerceptionWriter writer;
  std::string_view out;
  const strider::testing::AllocationCounter counter;
  for (auto _ : state) {
    const auto err = writer.write(p, out);
    benchmark::DoNotOptimize(err);
    benchmark::DoNotOptimize(out.data());
  }
  set_allocation_counter(state, counter);
}
BENCHMARK(BM_WritePerception);

void BM_WriteEffectors(benchmark::State& state) {
  EffectorCommand cmd;
  for (std::size_t j = 0; j < strider::kJointCount; ++j) cmd.set_speed(strider::joint_at(j), 0.01 * static_cast<double>(j) - 0.1);
  cmd.syn = true;
  EffectorWriter writer;
  std::string_view out;
  const strider::testing::AllocationCounter counter;
  for (auto _ : state) {
    const auto err = writer.write(cmd, out);
    benchmark::DoNotOptimize(err);
    benchmark::DoNotOptimize(out.data());
  }
  set_allocation_counter(state, counter);
}
BENCHMARK(BM_WriteEffectors);

}  // namespace

BENCHMARK_MAIN();
