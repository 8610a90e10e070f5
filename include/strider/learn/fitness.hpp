#pragma once
// Fitness functions looked up by name. The learn library registers the standard test functions
// ("sphere", "rastrigin", "rosenbrock"); later stages register their own (the scenario stage's
// walk fitnesses such as "max-speed") with register_fitness() before loading an optimisation
// file, so the learn library never depends on them. All fitnesses are minimised.
//
// Plugging in a walk fitness (in the scenario stage or in strider-optimize's main, which may
// link strider::scenario):
//   learn::register_fitness({.name = "max-speed", .doc = "eq. (10) on the 10 s forward walk",
//     .evaluate = [base](const learn::FitnessInput& in) {
//       // base: params/walk.yaml as a YAML node; overlay in.names[i] (dotted key paths) with
//       // in.values[i], load it with params::load_string<control::WalkParams>, run the
//       // max-speed scenario on an embedded World seeded with in.seed, and return
//       // -|dx| + |dy| + (fell ? 100 : 0); a parameter set the walk rejects scores as a fall.
//     },
//     .knows_parameter = [](const std::string& name) { /* a real key of the walk schema */ },
//     .parameter_help = "key paths of params/walk.yaml"});
// evaluate runs on several threads at once: each call must own its World and walk state.

#include <cstdint>
#include <functional>
#include <span>
#include <string>
#include <vector>

namespace strider::learn {

struct FitnessInput {
  std::span<const std::string> names;  // parameter names, as in the optimisation file
  std::span<const double> values;      // same order, always inside the declared bounds
  std::uint64_t seed = 0;              // one per (generation, candidate, repeat)
};

// Must be callable from several threads at once (each call owns its simulator).
using FitnessFunction = std::function<double(const FitnessInput&)>;
// True if the fitness understands a parameter name (checked when the file is loaded).
using ParameterCheck = std::function<bool(const std::string&)>;

struct FitnessEntry {
  std::string name;
  std::string doc;
  FitnessFunction evaluate;
  ParameterCheck knows_parameter;
  std::string parameter_help;  // what names are accepted, for error messages
};

// Adds or replaces an entry (thread-safe).
void register_fitness(FitnessEntry entry);
// Throws std::invalid_argument naming the known fitnesses if `name` is not registered.
FitnessEntry find_fitness(const std::string& name);
std::vector<std::string> fitness_names();

// Standard test functions over any dimension (global minimum 0).
double sphere(std::span<const double> x);
double rastrigin(std::span<const double> x);
double rosenbrock(std::span<const double> x);

// Spreading the evaluations over processes (MPI ranks, see strider-optimize): rank r of n
// evaluates the candidates i with i % n == r, leaves the others at 0, and `combine` sums the
// vectors of all ranks element-wise in place (e.g. MPI_Allreduce with MPI_SUM), so every rank
// ends with every fitness. Each candidate is evaluated by exactly one rank, in repeat order, so
// the result is the same for any number of ranks.
using CombineFitness = std::function<void(std::span<double> fitness)>;

struct EvaluationOptions {
  int repeats = 1;     // each candidate's fitness is the mean over this many seeded repeats
  int threads = 1;     // std::thread workers; results do not depend on the count
  std::uint64_t seed = 0;
  std::uint64_t generation = 0;
  int rank = 0;        // this process among `ranks`
  int ranks = 1;
  CombineFitness combine{};  // required when ranks > 1
};

// Evaluates every candidate (row-major, `dimension` values each). The seed of repeat r of
// candidate i is derive_seed(seed, generation, i, r), so the result is the same for any thread
// count. An exception thrown by the fitness is rethrown here after all workers stopped.
std::vector<double> evaluate_candidates(const FitnessFunction& fitness, std::span<const std::string> names,
                                        std::span<const double> candidates, std::size_t dimension,
                                        const EvaluationOptions& options);

}  // namespace strider::learn
