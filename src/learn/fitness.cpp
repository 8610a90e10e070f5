#include "strider/learn/fitness.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <map>
#include <mutex>
#include <numbers>
#include <stdexcept>
#include <string>

#include "strider/common/threads.hpp"
#include "strider/learn/random.hpp"

namespace strider::learn {

double sphere(std::span<const double> x) {
  double s = 0;
  for (double v : x) s += v * v;
  return s;
}

double rastrigin(std::span<const double> x) {
  double s = 10.0 * static_cast<double>(x.size());
  for (double v : x) s += v * v - 10.0 * std::cos(2.0 * std::numbers::pi * v);
  return s;
}

double rosenbrock(std::span<const double> x) {
  double s = 0;
  for (std::size_t i = 0; i + 1 < x.size(); ++i) {
    const double a = x[i + 1] - x[i] * x[i];
    const double b = 1.0 - x[i];
    s += 100.0 * a * a + b * b;
  }
  return s;
}

namespace {

// Test functions take parameters named x0, x1, ... (any count up to 64).
bool is_x_index(const std::string& name) {
  if (name.size() < 2 || name.size() > 3 || name[0] != 'x') return false;
  for (std::size_t i = 1; i < name.size(); ++i)
    if (name[i] < '0' || name[i] > '9') return false;
  return std::stoi(name.substr(1)) < 64 && !(name.size() == 3 && name[1] == '0');
}

FitnessEntry test_function(std::string name, std::string doc, double (*f)(std::span<const double>)) {
  return FitnessEntry{std::move(name), std::move(doc),
                      [f](const FitnessInput& in) { return f(in.values); }, is_x_index,
                      "x0, x1, ..., x63"};
}

struct Registry {
  std::mutex mutex;
  std::map<std::string, FitnessEntry> entries;
  Registry() {
    for (auto& e : {test_function("sphere", "sum x_i^2", sphere),
                    test_function("rastrigin", "10 n + sum (x_i^2 - 10 cos(2 pi x_i))", rastrigin),
                    test_function("rosenbrock", "sum 100 (x_{i+1} - x_i^2)^2 + (1 - x_i)^2", rosenbrock)})
      entries.emplace(e.name, e);
  }
};

Registry& registry() {
  static Registry r;
  return r;
}

}  // namespace

void register_fitness(FitnessEntry entry) {
  Registry& r = registry();
  const std::lock_guard lock(r.mutex);
  std::string key = entry.name;
  r.entries.insert_or_assign(std::move(key), std::move(entry));
}

FitnessEntry find_fitness(const std::string& name) {
  Registry& r = registry();
  const std::lock_guard lock(r.mutex);
  if (auto it = r.entries.find(name); it != r.entries.end()) return it->second;
  std::string known;
  for (const auto& [k, v] : r.entries) known += (known.empty() ? "" : ", ") + k;
  throw std::invalid_argument("unknown fitness '" + name + "' (known: " + known + ")");
}

std::vector<std::string> fitness_names() {
  Registry& r = registry();
  const std::lock_guard lock(r.mutex);
  std::vector<std::string> names;
  for (const auto& [k, v] : r.entries) names.push_back(k);
  return names;
}

std::vector<double> evaluate_candidates(const FitnessFunction& fitness, std::span<const std::string> names,
                                        std::span<const double> candidates, std::size_t dimension,
                                        const EvaluationOptions& options) {
  if (dimension == 0 || candidates.size() % dimension != 0)
    throw std::invalid_argument("evaluate_candidates: candidate array is not a multiple of the dimension");
  const std::size_t count = candidates.size() / dimension;
  const int repeats = std::max(options.repeats, 1);
  if (options.ranks < 1 || options.rank < 0 || options.rank >= options.ranks || (options.ranks > 1 && !options.combine))
    throw std::invalid_argument("evaluate_candidates: rank " + std::to_string(options.rank) + " of " +
                                std::to_string(options.ranks) + (options.combine ? "" : " without a combine step"));
  const auto ranks = static_cast<std::size_t>(options.ranks);
  const auto rank = static_cast<std::size_t>(options.rank);
  // This rank's candidates: rank, rank + ranks, ...
  const std::size_t mine = count > rank ? (count - rank + ranks - 1) / ranks : 0;
  std::vector<double> result(count, 0.0);
  std::atomic<std::size_t> next{0};
  std::atomic<bool> failed{false};
  auto worker = [&](std::size_t) {
    for (std::size_t k = next++; k < mine && !failed; k = next++) {
      const std::size_t i = rank + k * ranks;
      try {
        double sum = 0;  // summed in repeat order: independent of the thread that runs it
        for (int r = 0; r < repeats; ++r) {
          const FitnessInput in{names, candidates.subspan(i * dimension, dimension),
                                derive_seed(options.seed, options.generation, i, static_cast<std::uint64_t>(r))};
          sum += fitness(in);
        }
        result[i] = sum / repeats;
      } catch (...) {
        failed = true;  // the other threads stop after their current candidate; on_threads rethrows
        throw;
      }
    }
  };
  on_threads(std::clamp<std::size_t>(static_cast<std::size_t>(std::max(options.threads, 1)), 1,
                                     std::max<std::size_t>(mine, 1)),
             worker);
  if (ranks > 1) options.combine(result);
  return result;
}

}  // namespace strider::learn
