// Optimisation files: strict loading, each error names the file and the key.

#include <gtest/gtest.h>

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "strider/learn/fitness.hpp"
#include "strider/learn/get_up_fitness.hpp"
#include "strider/learn/optimize_config.hpp"
#include "strider_test_paths.hpp"

namespace strider::learn {
namespace {

constexpr const char* kGood = R"(optimize:
  method: cmaes
  fitness: rosenbrock
  seed: 5
  generations: 12
  repeats: 3
  threads: 2
  ga: {population: 20, elites: 1, tournament_size: 2, crossover: blx-alpha, blx_alpha: 0.3,
       mutation: gaussian, mutation_rate: 0.2, mutation_sigma: 0.05}
  cmaes: {population: 16, initial_sigma: 0.2}
  parameters:
    x0: {min: -2, max: 2, start: 0.5}
    x1: {min: -1, max: 3, start: -1}
)";

TEST(OptimizeConfig, LoadsEveryField) {
  const OptimizeConfig c = load_optimize_config_string(kGood, "good.yaml");
  EXPECT_EQ(c.method, Method::Cmaes);
  EXPECT_EQ(c.fitness, "rosenbrock");
  EXPECT_EQ(c.seed, 5u);
  EXPECT_EQ(c.generations, 12);
  EXPECT_EQ(c.repeats, 3);
  EXPECT_EQ(c.threads, 2);
  EXPECT_EQ(c.ga.population, 20);
  EXPECT_EQ(c.ga.crossover, Crossover::BlxAlpha);
  EXPECT_EQ(c.ga.mutation, Mutation::Gaussian);
  EXPECT_DOUBLE_EQ(c.ga.mutation_sigma, 0.05);
  EXPECT_EQ(c.cmaes.population, 16);
  ASSERT_EQ(c.parameters.size(), 2u);
  EXPECT_EQ(c.parameters[1].name, "x1");
  EXPECT_DOUBLE_EQ(c.parameters[1].min, -1);
  EXPECT_DOUBLE_EQ(c.parameters[1].max, 3);
  EXPECT_DOUBLE_EQ(c.parameters[1].start, -1);
}

struct BadCase {
  const char* label;
  const char* from;     // replaced in kGood
  const char* to;
  const char* message;  // must appear in the error, after "bad.yaml: "
};

class BadFile : public ::testing::TestWithParam<BadCase> {};

TEST_P(BadFile, StopsWithTheKey) {
  std::string yaml = kGood;
  const BadCase& b = GetParam();
  const auto at = yaml.find(b.from);
  ASSERT_NE(at, std::string::npos) << b.from;
  yaml.replace(at, std::string(b.from).size(), b.to);
  try {
    load_optimize_config_string(yaml, "bad.yaml");
    FAIL() << "no error for " << b.label;
  } catch (const ConfigError& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.rfind("bad.yaml: ", 0), 0u) << what;
    EXPECT_NE(what.find(b.message), std::string::npos) << what;
  }
}

INSTANTIATE_TEST_SUITE_P(
    Cases, BadFile,
    ::testing::Values(
        BadCase{"unknown_parameter", "x1:", "walk.step_s:", "optimize.parameters.walk.step_s: unknown parameter for fitness 'rosenbrock'"},
        BadCase{"inverted_bounds", "{min: -1, max: 3,", "{min: 3, max: -1,", "optimize.parameters.x1: bounds [3, -1] are inverted"},
        BadCase{"empty_bounds", "{min: -1, max: 3,", "{min: 3, max: 3,", "optimize.parameters.x1: bounds [3, 3] are empty"},
        BadCase{"start_outside", "start: 0.5", "start: 2.5", "optimize.parameters.x0.start: start 2.5 is outside the bounds [-2, 2]"},
        BadCase{"missing_bound", "min: -2, ", "", "optimize.parameters.x0.min: missing"},
        BadCase{"unknown_key", "repeats: 3", "repeat: 3", "optimize.repeat: unknown key"},
        BadCase{"unknown_ga_key", "elites: 1", "elitism: 1", "optimize.ga.elitism: unknown key"},
        BadCase{"unknown_fitness", "fitness: rosenbrock", "fitness: max-sped", "optimize.fitness: unknown fitness 'max-sped'"},
        BadCase{"unknown_method", "method: cmaes", "method: pso", "optimize.method: 'pso' is not one of: ga, cmaes"},
        BadCase{"bad_rate", "mutation_rate: 0.2", "mutation_rate: 1.5", "optimize.ga.mutation_rate: 1.5 is outside [0, 1]"},
        BadCase{"elites_too_many", "elites: 1", "elites: 20", "optimize.ga.elites: 20 must be below the population 20"},
        BadCase{"not_a_number", "start: -1", "start: fast", "optimize.parameters.x1.start: 'fast' is not a number"},
        BadCase{"duplicate_parameter", "x1:", "x0:", "optimize.parameters.x0: declared twice"},
        BadCase{"stray_block", "parameters:", "parameters: {}\n  unused:", "optimize.unused: unknown key"}),
    [](const ::testing::TestParamInfo<BadCase>& tp) { return std::string(tp.param.label); });

TEST(OptimizeConfig, StartFromAParameterFile) {
  OptimizeConfig c = load_optimize_config_string(kGood, "good.yaml");
  const auto path = std::filesystem::temp_directory_path() / "strider_learn_start.yaml";
  {
    std::ofstream out(path);
    out << "x0: 1.25\nx1: 2.5\nother: {a: 1}\n";
  }
  apply_start_file(c, path.string());
  EXPECT_DOUBLE_EQ(c.parameters[0].start, 1.25);
  EXPECT_DOUBLE_EQ(c.parameters[1].start, 2.5);
  {
    std::ofstream out(path);
    out << "x0: 7\nx1: 0\n";
  }
  try {
    apply_start_file(c, path.string());
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find(path.string() + ": x0: 7 is outside [-2, 2]"), std::string::npos) << e.what();
  }
  {
    std::ofstream out(path);
    out << "x0: 1\n";
  }
  EXPECT_THROW(apply_start_file(c, path.string()), ConfigError);
  std::filesystem::remove(path);
}

TEST(OptimizeConfig, MissingFileNamesIt) {
  try {
    load_optimize_config("/nonexistent/opt.yaml");
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/opt.yaml"), std::string::npos);
  }
}

// Names in walk files must be scalar keys of params/walk.yaml (the walk's own parameter file).
bool is_walk_yaml_key(const std::string& dotted) {
  YAML::Node node = YAML::LoadFile((std::filesystem::path(strider::testing::source_dir()) / "params" / "walk.yaml").string());
  std::stringstream path(dotted);
  std::string part;
  while (std::getline(path, part, '.')) {
    if (!node.IsMap() || !node[part]) return false;
    node.reset(node[part]);
  }
  return node.IsScalar();
}

TEST(OptimizeConfig, ShippedFilesLoad) {
  // The walk fitness is registered by the scenario stage; here a stand-in with the same
  // parameter check (keys of params/walk.yaml) so the shipped walk file is checked too.
  for (const char* name : {"max-speed", "command-course"}) {
    try {
      find_fitness(name);
    } catch (const std::invalid_argument&) {
      register_fitness({name, "stand-in", [](const FitnessInput&) { return 0.0; }, is_walk_yaml_key,
                        "scalar keys of params/walk.yaml"});
    }
  }
  EXPECT_FALSE(is_walk_yaml_key("walk.swing"));
  EXPECT_FALSE(is_walk_yaml_key("walk.swing.apex_m"));
  // The get-up fitnesses themselves: their parameter check reads the shipped motion files.
  const std::filesystem::path root = strider::testing::source_dir();
  register_get_up_fitnesses({.params_dir = root / "params",
                             .robot = robot::load_robot_model(root / "config/robots/nao.yaml", 0)});
  EXPECT_TRUE(find_fitness("get-up-front").knows_parameter("getup_front.frames.2.joints_deg.LHipYawPitch"));
  EXPECT_FALSE(find_fitness("get-up-front").knows_parameter("getup_front.frames.2.joints_deg.RKnee"));
  EXPECT_FALSE(find_fitness("get-up-front").knows_parameter("getup_front.frames.99.duration_s"));
  const auto dir = std::filesystem::path(strider::testing::source_dir()) / "params" / "optimize";
  int loaded = 0;
  for (const auto& f : std::filesystem::directory_iterator(dir)) {
    if (f.path().extension() != ".yaml") continue;
    const OptimizeConfig c = load_optimize_config(f.path().string());
    EXPECT_FALSE(c.parameters.empty()) << f.path();
    ++loaded;
  }
  EXPECT_GE(loaded, 4);
}

}  // namespace
}  // namespace strider::learn
