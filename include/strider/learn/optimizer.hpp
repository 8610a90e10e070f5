#pragma once
// The optimisation loop shared by the genetic algorithm and CMA-ES: one generation at a time,
// a checkpoint after each, progress lines, and the outputs (best parameters YAML, fitness CSV).

#include <cstdint>
#include <functional>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include "strider/learn/fitness.hpp"
#include "strider/learn/optimize_config.hpp"
#include "strider/learn/random.hpp"

namespace strider::learn {

struct GenerationStats {
  double best = 0;   // of this generation's population
  double mean = 0;
  double worst = 0;
  std::uint64_t evaluations = 0;  // cumulative candidate evaluations (each = `repeats` runs)
};

// Everything needed to continue a run bit for bit.
struct OptimizerState {
  int generation = 0;                 // generations completed
  std::uint64_t evaluations = 0;
  Engine rng;
  std::vector<double> population;     // row-major, population x dimension (GA: current; CMA: last sample)
  std::vector<double> fitness;
  std::vector<double> best_x;         // best candidate ever evaluated
  double best_f = 0;
  bool has_best = false;
  // CMA-ES (normalised coordinates); empty for the GA.
  std::vector<double> mean;
  double sigma = 0;
  std::vector<double> covariance;     // dimension x dimension
  std::vector<double> path_sigma;
  std::vector<double> path_c;
  std::vector<GenerationStats> history;
};

struct RunOptions {
  std::string checkpoint_path;        // empty = no checkpoint
  bool resume = false;                // continue from checkpoint_path if it exists
  bool write_checkpoint = true;       // false: only read it on resume (the other MPI ranks)
  std::ostream* progress = nullptr;   // one line per generation
  // Several processes (MPI ranks) running the same optimisation: each evaluates its share of
  // every generation (EvaluationOptions); all hold the same state at every step.
  int rank = 0;
  int ranks = 1;
  CombineFitness combine{};
};

struct RunResult {
  std::vector<double> best_x;
  double best_f = 0;
  std::vector<GenerationStats> history;
  std::uint64_t evaluations = 0;
};

// Runs config.generations generations (minimising). Candidates are always inside the bounds.
RunResult run_optimizer(const OptimizeConfig& config, const FitnessFunction& fitness, const RunOptions& options);

// Checkpoint file: versioned text, doubles in hexfloat so that a resumed run is bit identical.
void save_checkpoint(const std::string& path, const OptimizeConfig& config, const OptimizerState& state);
OptimizerState load_checkpoint(const std::string& path, const OptimizeConfig& config);

// Best parameters as nested YAML ("walk.step_s" -> walk: {step_s: v}), loadable as a params file.
std::string best_parameters_yaml(const OptimizeConfig& config, const RunResult& result);
// generation,evaluations,best,mean,worst
std::string fitness_csv(const RunResult& result);

namespace detail {
// One generation of each method (exposed for the tests). Both evaluate through `evaluate`.
using Evaluate = std::function<std::vector<double>(const std::vector<double>& candidates)>;
void ga_initialise(const OptimizeConfig& config, OptimizerState& state, const Evaluate& evaluate);
void ga_generation(const OptimizeConfig& config, OptimizerState& state, const Evaluate& evaluate);
void cmaes_initialise(const OptimizeConfig& config, OptimizerState& state, const Evaluate& evaluate);
void cmaes_generation(const OptimizeConfig& config, OptimizerState& state, const Evaluate& evaluate);
}  // namespace detail

}  // namespace strider::learn
