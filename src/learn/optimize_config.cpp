#include "strider/learn/optimize_config.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <set>
#include <sstream>

#include "strider/learn/fitness.hpp"

namespace strider::learn {

namespace {

struct Reader {
  std::string file;

  [[noreturn]] void fail(const std::string& key, const std::string& what) const {
    throw ConfigError(file + ": " + key + ": " + what);
  }

  // Every key of `node` must be in `allowed`.
  void check_keys(const YAML::Node& node, const std::string& path, const std::set<std::string>& allowed) const {
    if (!node.IsMap()) fail(path, "expected a mapping");
    for (const auto& kv : node) {
      const std::string key = kv.first.as<std::string>();
      if (!allowed.contains(key)) {
        std::string list;
        for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
        fail(path + "." + key, "unknown key (allowed: " + list + ")");
      }
    }
  }

  double real(const YAML::Node& node, const std::string& key, double lo, double hi) const {
    double v = 0;
    try {
      v = node.as<double>();
    } catch (const YAML::Exception&) {
      fail(key, "'" + YAML::Dump(node) + "' is not a number");
    }
    if (!std::isfinite(v) || v < lo || v > hi) {
      std::ostringstream s;
      s << v << " is outside [" << lo << ", " << hi << "]";
      fail(key, s.str());
    }
    return v;
  }

  int integer(const YAML::Node& node, const std::string& key, int lo, int hi) const {
    long long v = 0;
    try {
      v = node.as<long long>();
    } catch (const YAML::Exception&) {
      fail(key, "'" + YAML::Dump(node) + "' is not an integer");
    }
    if (v < lo || v > hi) fail(key, std::to_string(v) + " is outside [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
    return static_cast<int>(v);
  }

  std::string text(const YAML::Node& node, const std::string& key) const {
    if (!node.IsScalar()) fail(key, "expected a string");
    return node.as<std::string>();
  }

  template <class Fn>
  void opt(const YAML::Node& map, const std::string& path, const char* key, Fn&& fn) const {
    if (const YAML::Node n = map[key]) fn(n, path + "." + key);
  }
};

OptimizeConfig parse(const YAML::Node& root, const std::string& file) {
  const Reader r{file};
  OptimizeConfig c;
  c.file = file;
  r.check_keys(root, "(top)", {"optimize"});
  const YAML::Node o = root["optimize"];
  if (!o) r.fail("optimize", "missing");
  // course: the command-course fitness's weights, read by learn/walk_fitness (load_course_weights).
  r.check_keys(o, "optimize", {"method", "fitness", "seed", "generations", "repeats", "threads", "ga", "cmaes", "parameters", "course"});
  r.opt(o, "optimize", "method", [&](const YAML::Node& n, const std::string& k) {
    const std::string m = r.text(n, k);
    if (m == "ga") c.method = Method::Ga;
    else if (m == "cmaes") c.method = Method::Cmaes;
    else r.fail(k, "'" + m + "' is not one of: ga, cmaes");
  });
  if (!o["fitness"]) r.fail("optimize.fitness", "missing (a registered fitness name)");
  c.fitness = r.text(o["fitness"], "optimize.fitness");
  FitnessEntry entry;
  try {
    entry = find_fitness(c.fitness);
  } catch (const std::invalid_argument& e) {
    r.fail("optimize.fitness", e.what());
  }
  r.opt(o, "optimize", "seed", [&](const YAML::Node& n, const std::string& k) {
    try {
      c.seed = n.as<std::uint64_t>();
    } catch (const YAML::Exception&) {
      r.fail(k, "'" + YAML::Dump(n) + "' is not a non-negative integer");
    }
  });
  r.opt(o, "optimize", "generations", [&](const YAML::Node& n, const std::string& k) { c.generations = r.integer(n, k, 1, 1000000); });
  r.opt(o, "optimize", "repeats", [&](const YAML::Node& n, const std::string& k) { c.repeats = r.integer(n, k, 1, 1000); });
  r.opt(o, "optimize", "threads", [&](const YAML::Node& n, const std::string& k) { c.threads = r.integer(n, k, 1, 1024); });

  if (const YAML::Node g = o["ga"]) {
    const std::string p = "optimize.ga";
    r.check_keys(g, p, {"population", "elites", "tournament_size", "crossover", "crossover_rate", "sbx_eta", "blx_alpha",
                        "mutation", "mutation_rate", "mutation_eta", "mutation_sigma", "initial_spread"});
    GaConfig& ga = c.ga;
    r.opt(g, p, "population", [&](const YAML::Node& n, const std::string& k) { ga.population = r.integer(n, k, 2, 100000); });
    r.opt(g, p, "elites", [&](const YAML::Node& n, const std::string& k) { ga.elites = r.integer(n, k, 0, 100000); });
    r.opt(g, p, "tournament_size", [&](const YAML::Node& n, const std::string& k) { ga.tournament_size = r.integer(n, k, 1, 100000); });
    r.opt(g, p, "crossover", [&](const YAML::Node& n, const std::string& k) {
      const std::string m = r.text(n, k);
      if (m == "sbx") ga.crossover = Crossover::Sbx;
      else if (m == "blx-alpha") ga.crossover = Crossover::BlxAlpha;
      else r.fail(k, "'" + m + "' is not one of: sbx, blx-alpha");
    });
    r.opt(g, p, "crossover_rate", [&](const YAML::Node& n, const std::string& k) { ga.crossover_rate = r.real(n, k, 0, 1); });
    r.opt(g, p, "sbx_eta", [&](const YAML::Node& n, const std::string& k) { ga.sbx_eta = r.real(n, k, 0, 1000); });
    r.opt(g, p, "blx_alpha", [&](const YAML::Node& n, const std::string& k) { ga.blx_alpha = r.real(n, k, 0, 10); });
    r.opt(g, p, "mutation", [&](const YAML::Node& n, const std::string& k) {
      const std::string m = r.text(n, k);
      if (m == "gaussian") ga.mutation = Mutation::Gaussian;
      else if (m == "polynomial") ga.mutation = Mutation::Polynomial;
      else r.fail(k, "'" + m + "' is not one of: gaussian, polynomial");
    });
    r.opt(g, p, "mutation_rate", [&](const YAML::Node& n, const std::string& k) { ga.mutation_rate = r.real(n, k, 0, 1); });
    r.opt(g, p, "mutation_eta", [&](const YAML::Node& n, const std::string& k) { ga.mutation_eta = r.real(n, k, 0, 1000); });
    r.opt(g, p, "mutation_sigma", [&](const YAML::Node& n, const std::string& k) { ga.mutation_sigma = r.real(n, k, 0, 10); });
    r.opt(g, p, "initial_spread", [&](const YAML::Node& n, const std::string& k) { ga.initial_spread = r.real(n, k, 0, 10); });
    if (ga.elites >= ga.population) r.fail(p + ".elites", std::to_string(ga.elites) + " must be below the population " + std::to_string(ga.population));
    if (ga.tournament_size > ga.population)
      r.fail(p + ".tournament_size", std::to_string(ga.tournament_size) + " exceeds the population " + std::to_string(ga.population));
  }
  if (const YAML::Node m = o["cmaes"]) {
    const std::string p = "optimize.cmaes";
    r.check_keys(m, p, {"population", "initial_sigma", "bound_penalty"});
    r.opt(m, p, "population", [&](const YAML::Node& n, const std::string& k) { c.cmaes.population = r.integer(n, k, 0, 100000); });
    r.opt(m, p, "initial_sigma", [&](const YAML::Node& n, const std::string& k) { c.cmaes.initial_sigma = r.real(n, k, 1e-12, 10); });
    r.opt(m, p, "bound_penalty", [&](const YAML::Node& n, const std::string& k) { c.cmaes.bound_penalty = r.real(n, k, 0, 1e12); });
    if (c.cmaes.population == 1) r.fail(p + ".population", "1 is too small (0 = automatic, else at least 2)");
  }

  const YAML::Node params = o["parameters"];
  if (!params) r.fail("optimize.parameters", "missing (a mapping name: {min, max, start})");
  if (!params.IsMap() || params.size() == 0) r.fail("optimize.parameters", "expected a non-empty mapping name: {min, max, start}");
  for (const auto& kv : params) {
    const std::string name = kv.first.as<std::string>();
    const std::string key = "optimize.parameters." + name;
    for (const auto& seen : c.parameters)
      if (seen.name == name) r.fail(key, "declared twice");
    if (!entry.knows_parameter(name)) r.fail(key, "unknown parameter for fitness '" + c.fitness + "' (accepted: " + entry.parameter_help + ")");
    const YAML::Node& spec = kv.second;
    r.check_keys(spec, key, {"min", "max", "start"});
    for (const char* field : {"min", "max", "start"})
      if (!spec[field]) r.fail(key + "." + field, "missing");
    ParameterSpec ps;
    ps.name = name;
    ps.min = r.real(spec["min"], key + ".min", -1e300, 1e300);
    ps.max = r.real(spec["max"], key + ".max", -1e300, 1e300);
    ps.start = r.real(spec["start"], key + ".start", -1e300, 1e300);
    std::ostringstream b;
    b << "[" << ps.min << ", " << ps.max << "]";
    if (ps.min > ps.max) r.fail(key, "bounds " + b.str() + " are inverted (min > max)");
    if (ps.min == ps.max) r.fail(key, "bounds " + b.str() + " are empty (min = max)");
    if (ps.start < ps.min || ps.start > ps.max) {
      std::ostringstream s;
      s << "start " << ps.start << " is outside the bounds " << b.str();
      r.fail(key + ".start", s.str());
    }
    c.parameters.push_back(ps);
  }
  return c;
}

}  // namespace

OptimizeConfig load_optimize_config_string(const std::string& yaml, const std::string& name) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml);
  } catch (const YAML::Exception& e) {
    throw ConfigError(name + ": YAML error: " + e.what());
  }
  return parse(root, name);
}

OptimizeConfig load_optimize_config(const std::string& path) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw ConfigError(path + ": cannot be read");
  } catch (const YAML::Exception& e) {
    throw ConfigError(path + ": YAML error: " + e.what());
  }
  return parse(root, path);
}

void apply_start_file(OptimizeConfig& config, const std::string& path) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw ConfigError(path + ": cannot be read");
  } catch (const YAML::Exception& e) {
    throw ConfigError(path + ": YAML error: " + e.what());
  }
  const Reader r{path};
  for (ParameterSpec& p : config.parameters) {
    YAML::Node node;
    node.reset(root);  // rebinding (plain assignment would overwrite root's content)
    std::stringstream parts(p.name);
    std::string part;
    while (std::getline(parts, part, '.')) {
      if (!node.IsMap() || !node[part]) r.fail(p.name, "missing (a parameter of " + config.file + ")");
      node.reset(node[part]);
    }
    p.start = r.real(node, p.name, p.min, p.max);
  }
}

const char* method_name(Method m) { return m == Method::Ga ? "ga" : "cmaes"; }

Method parse_method(const std::string& text) {
  if (text == "ga") return Method::Ga;
  if (text == "cmaes") return Method::Cmaes;
  throw ConfigError("method '" + text + "' is not one of: ga, cmaes");
}

}  // namespace strider::learn
