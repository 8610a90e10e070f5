#pragma once
// The optimisation file (params/optimize/*.yaml): which method, which fitness, which parameters
// with which bounds and starting point. Loading is strict: an unknown key, an unknown parameter,
// empty or inverted bounds, or a start outside the bounds throws ConfigError naming the file and
// the key path.

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace strider::learn {

class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

enum class Method { Ga, Cmaes };
enum class Crossover { Sbx, BlxAlpha };
enum class Mutation { Gaussian, Polynomial };

struct ParameterSpec {
  std::string name;  // dotted path of the parameter, e.g. "walk.step_duration_s" or "x3"
  double min = 0;
  double max = 0;
  double start = 0;
};

struct GaConfig {
  int population = 40;
  int elites = 2;                  // best individuals copied unchanged into the next generation
  int tournament_size = 3;         // selection: best of k drawn uniformly with replacement
  Crossover crossover = Crossover::Sbx;
  double crossover_rate = 0.9;     // probability a selected pair is recombined (else copied)
  double sbx_eta = 15;             // SBX distribution index (larger = children nearer parents)
  double blx_alpha = 0.5;          // BLX-alpha: child uniform in [lo - a d, hi + a d]
  Mutation mutation = Mutation::Polynomial;
  double mutation_rate = 0.125;    // per-gene probability
  double mutation_eta = 20;        // polynomial mutation distribution index
  double mutation_sigma = 0.1;     // Gaussian mutation sigma as a fraction of the bound range
  double initial_spread = 0.1;     // seeding: start + N(0, (spread * range)^2), reflected in bounds
};

struct CmaesConfig {
  int population = 0;              // lambda; 0 = 4 + floor(3 ln n)
  double initial_sigma = 0.3;      // in normalised coordinates (fraction of each bound range)
  double bound_penalty = 1e3;      // weight of the squared normalised distance to the box
};

struct OptimizeConfig {
  std::string file;                // where it was loaded from (for messages)
  Method method = Method::Ga;
  std::string fitness;             // registry name
  std::uint64_t seed = 1;
  int generations = 100;
  int repeats = 1;
  int threads = 1;
  GaConfig ga;
  CmaesConfig cmaes;
  std::vector<ParameterSpec> parameters;
};

// Parses the file; parameters are checked against the fitness named in it (see fitness.hpp).
OptimizeConfig load_optimize_config(const std::string& path);
OptimizeConfig load_optimize_config_string(const std::string& yaml, const std::string& name);

// Replaces each parameter's start by its value in a parameter file (e.g. params/walk.yaml, key
// path = the dotted name). Throws ConfigError naming the file and key if a key is missing or
// the value lies outside the parameter's bounds.
void apply_start_file(OptimizeConfig& config, const std::string& path);

const char* method_name(Method m);
Method parse_method(const std::string& text);  // "ga" | "cmaes"; throws ConfigError otherwise

}  // namespace strider::learn
