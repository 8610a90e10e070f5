// Real-coded genetic algorithm (the paper's section 8.2 tunes the walk with a GA; its operators
// are not given there, so these are the common real-coded choices, each set in the YAML file):
//  - selection: tournament of `tournament_size` drawn uniformly with replacement (lowest wins);
//  - crossover with probability `crossover_rate`: SBX (Deb & Agrawal 1995, index `sbx_eta`) or
//    BLX-alpha (Eshelman & Schaffer 1993), children clamped to the bounds;
//  - mutation per gene with probability `mutation_rate`: bounded polynomial mutation (Deb,
//    index `mutation_eta`), which never leaves the bounds, or Gaussian with sigma
//    `mutation_sigma` x range, reflected back into the bounds;
//  - elitism: the `elites` best of the population survive unchanged (their fitness is kept,
//    not re-evaluated).
// The population is seeded around the start: the start itself plus normal perturbations of
// `initial_spread` x range, reflected into the bounds.

#include <algorithm>
#include <cmath>
#include <numeric>

#include "strider/learn/optimizer.hpp"

namespace strider::learn::detail {

namespace {

// Reflects x into [lo, hi] (repeatedly, then clamps for safety).
double reflect(double x, double lo, double hi) {
  for (int i = 0; i < 8 && (x < lo || x > hi); ++i) x = x < lo ? 2 * lo - x : 2 * hi - x;
  return std::clamp(x, lo, hi);
}

std::size_t tournament(const OptimizeConfig& c, OptimizerState& s) {
  const std::size_t n = s.fitness.size();
  std::size_t best = uniform_index(s.rng, n);
  for (int k = 1; k < c.ga.tournament_size; ++k) {
    const std::size_t j = uniform_index(s.rng, n);
    if (s.fitness[j] < s.fitness[best]) best = j;
  }
  return best;
}

void sbx(double eta, double& a, double& b, Engine& rng) {
  const double u = uniform01(rng);
  const double beta = u <= 0.5 ? std::pow(2 * u, 1 / (eta + 1)) : std::pow(1 / (2 * (1 - u)), 1 / (eta + 1));
  const double c1 = 0.5 * ((1 + beta) * a + (1 - beta) * b);
  const double c2 = 0.5 * ((1 - beta) * a + (1 + beta) * b);
  a = c1;
  b = c2;
}

void blx(double alpha, double& a, double& b, Engine& rng) {
  const double lo = std::min(a, b), hi = std::max(a, b), d = hi - lo;
  a = uniform(rng, lo - alpha * d, hi + alpha * d);
  b = uniform(rng, lo - alpha * d, hi + alpha * d);
}

// Deb's bounded polynomial mutation: the result stays in [lo, hi].
double polynomial(double x, double lo, double hi, double eta, Engine& rng) {
  const double range = hi - lo;
  const double d1 = (x - lo) / range, d2 = (hi - x) / range;
  const double u = uniform01(rng);
  const double p = 1 / (eta + 1);
  double dq = 0;
  if (u < 0.5) {
    const double v = 2 * u + (1 - 2 * u) * std::pow(1 - d1, eta + 1);
    dq = std::pow(v, p) - 1;
  } else {
    const double v = 2 * (1 - u) + 2 * (u - 0.5) * std::pow(1 - d2, eta + 1);
    dq = 1 - std::pow(v, p);
  }
  return std::clamp(x + dq * range, lo, hi);
}

void track_best(OptimizerState& s, std::size_t dim) {
  for (std::size_t i = 0; i < s.fitness.size(); ++i) {
    if (!s.has_best || s.fitness[i] < s.best_f) {
      s.has_best = true;
      s.best_f = s.fitness[i];
      s.best_x.assign(s.population.begin() + static_cast<std::ptrdiff_t>(i * dim),
                      s.population.begin() + static_cast<std::ptrdiff_t>((i + 1) * dim));
    }
  }
}

}  // namespace

void ga_initialise(const OptimizeConfig& c, OptimizerState& s, const Evaluate& evaluate) {
  const std::size_t dim = c.parameters.size();
  const auto n = static_cast<std::size_t>(c.ga.population);
  s.population.assign(n * dim, 0.0);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < dim; ++j) {
      const ParameterSpec& p = c.parameters[j];
      const double x = i == 0 ? p.start : p.start + c.ga.initial_spread * (p.max - p.min) * standard_normal(s.rng);
      s.population[i * dim + j] = reflect(x, p.min, p.max);
    }
  s.fitness = evaluate(s.population);
  s.evaluations += n;
  track_best(s, dim);
}

void ga_generation(const OptimizeConfig& c, OptimizerState& s, const Evaluate& evaluate) {
  const std::size_t dim = c.parameters.size();
  const std::size_t n = s.fitness.size();
  const auto elites = static_cast<std::size_t>(c.ga.elites);
  // Elites: indices sorted by fitness, ties by index (deterministic).
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return s.fitness[a] < s.fitness[b]; });

  std::vector<double> children;
  children.reserve((n - elites + 1) * dim);
  std::vector<double> a(dim), b(dim);
  while (children.size() < (n - elites) * dim) {
    const std::size_t pa = tournament(c, s), pb = tournament(c, s);
    std::copy_n(s.population.begin() + static_cast<std::ptrdiff_t>(pa * dim), dim, a.begin());
    std::copy_n(s.population.begin() + static_cast<std::ptrdiff_t>(pb * dim), dim, b.begin());
    if (uniform01(s.rng) < c.ga.crossover_rate) {
      for (std::size_t j = 0; j < dim; ++j) {
        if (c.ga.crossover == Crossover::Sbx) sbx(c.ga.sbx_eta, a[j], b[j], s.rng);
        else blx(c.ga.blx_alpha, a[j], b[j], s.rng);
        a[j] = std::clamp(a[j], c.parameters[j].min, c.parameters[j].max);
        b[j] = std::clamp(b[j], c.parameters[j].min, c.parameters[j].max);
      }
    }
    for (auto* child : {&a, &b}) {
      for (std::size_t j = 0; j < dim; ++j) {
        if (uniform01(s.rng) >= c.ga.mutation_rate) continue;
        const ParameterSpec& p = c.parameters[j];
        double& x = (*child)[j];
        if (c.ga.mutation == Mutation::Polynomial) x = polynomial(x, p.min, p.max, c.ga.mutation_eta, s.rng);
        else x = reflect(x + c.ga.mutation_sigma * (p.max - p.min) * standard_normal(s.rng), p.min, p.max);
      }
      if (children.size() < (n - elites) * dim) children.insert(children.end(), child->begin(), child->end());
    }
  }
  const std::vector<double> child_fitness = evaluate(children);
  s.evaluations += n - elites;

  std::vector<double> population;
  std::vector<double> fitness;
  population.reserve(n * dim);
  fitness.reserve(n);
  for (std::size_t e = 0; e < elites; ++e) {
    const std::size_t i = order[e];
    population.insert(population.end(), s.population.begin() + static_cast<std::ptrdiff_t>(i * dim),
                      s.population.begin() + static_cast<std::ptrdiff_t>((i + 1) * dim));
    fitness.push_back(s.fitness[i]);
  }
  population.insert(population.end(), children.begin(), children.end());
  fitness.insert(fitness.end(), child_fitness.begin(), child_fitness.end());
  s.population = std::move(population);
  s.fitness = std::move(fitness);
  track_best(s, dim);
}

}  // namespace strider::learn::detail
