#include "strider/learn/optimizer.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <ostream>
#include <sstream>
#include <stdexcept>

namespace strider::learn {

namespace {

constexpr const char* kCheckpointMagic = "strider-optimize-checkpoint";
constexpr int kCheckpointVersion = 1;

std::string hex(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%a", v);
  return buf;
}

double parse_double(const std::string& token, const std::string& path) {
  char* end = nullptr;
  const double v = std::strtod(token.c_str(), &end);
  if (end == token.c_str() || *end != '\0') throw std::runtime_error(path + ": bad number '" + token + "' in checkpoint");
  return v;
}

void write_vector(std::ostream& out, const char* name, const std::vector<double>& v) {
  out << name << ' ' << v.size();
  for (double x : v) out << ' ' << hex(x);
  out << '\n';
}

struct CheckpointReader {
  std::istream& in;
  std::string path;

  std::string expect(const std::string& key) {
    std::string k;
    if (!(in >> k) || k != key) throw std::runtime_error(path + ": checkpoint: expected '" + key + "', found '" + k + "'");
    std::string v;
    in >> v;
    return v;
  }
  std::vector<double> vector(const std::string& key) {
    const std::size_t n = std::stoull(expect(key));
    std::vector<double> v(n);
    for (auto& x : v) {
      std::string t;
      in >> t;
      x = parse_double(t, path);
    }
    return v;
  }
};

void record(OptimizerState& s) {
  GenerationStats g;
  g.best = *std::min_element(s.fitness.begin(), s.fitness.end());
  g.worst = *std::max_element(s.fitness.begin(), s.fitness.end());
  double sum = 0;
  for (double f : s.fitness) sum += f;
  g.mean = sum / static_cast<double>(s.fitness.size());
  g.evaluations = s.evaluations;
  s.history.push_back(g);
}

std::string clock_text(double seconds) {
  const auto t = static_cast<long long>(std::max(seconds, 0.0) + 0.5);
  char buf[32];
  std::snprintf(buf, sizeof buf, "%02lld:%02lld:%02lld", t / 3600, t / 60 % 60, t % 60);
  return buf;
}

}  // namespace

void save_checkpoint(const std::string& path, const OptimizeConfig& config, const OptimizerState& s) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::trunc);
    if (!out) throw std::runtime_error(path + ": cannot write checkpoint");
    out << kCheckpointMagic << ' ' << kCheckpointVersion << '\n';
    out << "method " << method_name(config.method) << '\n';
    out << "dimension " << config.parameters.size() << '\n';
    out << "seed " << config.seed << '\n';
    out << "generation " << s.generation << '\n';
    out << "evaluations " << s.evaluations << '\n';
    out << "has_best " << (s.has_best ? 1 : 0) << '\n';
    out << "best_f " << hex(s.best_f) << '\n';
    out << "sigma " << hex(s.sigma) << '\n';
    out << "rng " << s.rng << '\n';
    write_vector(out, "best_x", s.best_x);
    write_vector(out, "population", s.population);
    write_vector(out, "fitness", s.fitness);
    write_vector(out, "mean", s.mean);
    write_vector(out, "covariance", s.covariance);
    write_vector(out, "path_sigma", s.path_sigma);
    write_vector(out, "path_c", s.path_c);
    out << "history " << s.history.size() << '\n';
    for (const auto& g : s.history)
      out << hex(g.best) << ' ' << hex(g.mean) << ' ' << hex(g.worst) << ' ' << g.evaluations << '\n';
    out << "end\n";
    if (!out) throw std::runtime_error(path + ": cannot write checkpoint");
  }
  std::filesystem::rename(tmp, path);  // atomic: a kill leaves the previous or the new one
}

OptimizerState load_checkpoint(const std::string& path, const OptimizeConfig& config) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot read checkpoint");
  CheckpointReader r{in, path};
  const std::string version = r.expect(kCheckpointMagic);
  if (version != std::to_string(kCheckpointVersion))
    throw std::runtime_error(path + ": checkpoint version " + version + " (this build reads " + std::to_string(kCheckpointVersion) + ")");
  auto match = [&](const std::string& key, const std::string& want) {
    const std::string got = r.expect(key);
    if (got != want) throw std::runtime_error(path + ": checkpoint " + key + " is " + got + " but the run has " + want);
  };
  match("method", method_name(config.method));
  match("dimension", std::to_string(config.parameters.size()));
  match("seed", std::to_string(config.seed));
  OptimizerState s;
  s.generation = std::stoi(r.expect("generation"));
  s.evaluations = std::stoull(r.expect("evaluations"));
  s.has_best = r.expect("has_best") == "1";
  s.best_f = parse_double(r.expect("best_f"), path);
  s.sigma = parse_double(r.expect("sigma"), path);
  std::string key;
  in >> key;
  if (key != "rng" || !(in >> s.rng)) throw std::runtime_error(path + ": checkpoint: bad rng state");
  s.best_x = r.vector("best_x");
  s.population = r.vector("population");
  s.fitness = r.vector("fitness");
  s.mean = r.vector("mean");
  s.covariance = r.vector("covariance");
  s.path_sigma = r.vector("path_sigma");
  s.path_c = r.vector("path_c");
  const std::size_t h = std::stoull(r.expect("history"));
  std::string t;
  for (std::size_t i = 0; i < h; ++i) {
    GenerationStats g;
    in >> t;
    g.best = parse_double(t, path);
    in >> t;
    g.mean = parse_double(t, path);
    in >> t;
    g.worst = parse_double(t, path);
    in >> g.evaluations;
    s.history.push_back(g);
  }
  in >> t;
  if (t != "end") throw std::runtime_error(path + ": checkpoint truncated");
  if (!in) throw std::runtime_error(path + ": checkpoint truncated");
  return s;
}

RunResult run_optimizer(const OptimizeConfig& config, const FitnessFunction& fitness, const RunOptions& options) {
  const std::size_t dim = config.parameters.size();
  if (dim == 0) throw std::invalid_argument(config.file + ": no parameters to optimise");
  std::vector<std::string> names;
  for (const auto& p : config.parameters) names.push_back(p.name);

  OptimizerState s;
  s.rng.seed(config.seed);
  if (options.resume && !options.checkpoint_path.empty() && std::filesystem::exists(options.checkpoint_path))
    s = load_checkpoint(options.checkpoint_path, config);

  const auto started = std::chrono::steady_clock::now();
  const std::uint64_t evaluations_at_start = s.evaluations;
  const int generation_at_start = s.generation;
  while (s.generation < config.generations) {
    const detail::Evaluate evaluate = [&](const std::vector<double>& candidates) {
      for (std::size_t i = 0; i < candidates.size(); ++i) {
        const ParameterSpec& p = config.parameters[i % dim];
        if (!(candidates[i] >= p.min && candidates[i] <= p.max))
          throw std::logic_error("optimizer produced " + p.name + " outside its bounds");
      }
      return evaluate_candidates(fitness, names, candidates, dim,
                                 {.repeats = config.repeats, .threads = config.threads, .seed = config.seed,
                                  .generation = static_cast<std::uint64_t>(s.generation), .rank = options.rank,
                                  .ranks = options.ranks, .combine = options.combine});
    };
    const bool first = s.generation == 0;
    if (config.method == Method::Ga) {
      if (first) detail::ga_initialise(config, s, evaluate);
      else detail::ga_generation(config, s, evaluate);
    } else {
      if (first) detail::cmaes_initialise(config, s, evaluate);
      else detail::cmaes_generation(config, s, evaluate);
    }
    record(s);
    ++s.generation;
    if (options.write_checkpoint && !options.checkpoint_path.empty()) save_checkpoint(options.checkpoint_path, config, s);
    if (options.progress) {
      const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
      const double rate = static_cast<double>(s.evaluations - evaluations_at_start) / std::max(elapsed, 1e-9);
      const double per_generation = elapsed / (s.generation - generation_at_start);
      const GenerationStats& g = s.history.back();
      char line[256];
      std::snprintf(line, sizeof line, "generation %d/%d  best %.6g  mean %.6g  best ever %.6g  %.1f evals/s  time left %s\n",
                    s.generation, config.generations, g.best, g.mean, s.best_f, rate,
                    clock_text(per_generation * (config.generations - s.generation)).c_str());
      *options.progress << line << std::flush;
    }
  }
  return RunResult{s.best_x, s.best_f, s.history, s.evaluations};
}

std::string best_parameters_yaml(const OptimizeConfig& config, const RunResult& result) {
  // Nested maps from dotted names, in file order of first appearance.
  // keys[i] names children[i] (std::vector may hold the incomplete Node; std::pair may not).
  struct Node {
    std::vector<std::string> keys;
    std::vector<Node> children;
    std::string value;
  };
  Node root;
  for (std::size_t i = 0; i < config.parameters.size() && i < result.best_x.size(); ++i) {
    Node* n = &root;
    std::stringstream path(config.parameters[i].name);
    std::string part;
    while (std::getline(path, part, '.')) {
      const auto it = std::find(n->keys.begin(), n->keys.end(), part);
      const auto at = static_cast<std::size_t>(it - n->keys.begin());
      if (it == n->keys.end()) {
        n->keys.push_back(part);
        n->children.emplace_back();
      }
      n = &n->children[at];
    }
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.17g", result.best_x[i]);
    n->value = buf;
  }
  std::ostringstream out;
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.17g", result.best_f);
  out << "# strider-optimize: " << config.file << ", method " << method_name(config.method) << ", fitness "
      << config.fitness << " = " << buf << " after " << result.evaluations << " evaluations\n";
  auto emit = [&](auto&& self, const Node& n, int depth) -> void {
    for (std::size_t i = 0; i < n.children.size(); ++i) {
      const Node& c = n.children[i];
      out << std::string(static_cast<std::size_t>(depth) * 2, ' ') << n.keys[i] << ':';
      if (c.children.empty()) {
        out << ' ' << c.value << '\n';
      } else {
        out << '\n';
        self(self, c, depth + 1);
      }
    }
  };
  emit(emit, root, 0);
  return out.str();
}

std::string fitness_csv(const RunResult& result) {
  std::ostringstream out;
  out << "generation,evaluations,best,mean,worst\n";
  char line[160];
  for (std::size_t i = 0; i < result.history.size(); ++i) {
    const auto& g = result.history[i];
    std::snprintf(line, sizeof line, "%zu,%llu,%.17g,%.17g,%.17g\n", i + 1, static_cast<unsigned long long>(g.evaluations),
                  g.best, g.mean, g.worst);
    out << line;
  }
  return out.str();
}

}  // namespace strider::learn
