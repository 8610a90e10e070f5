// The optimizers on standard test functions (closed-form minimum 0), determinism across seeds and
// thread counts, and resume after a simulated kill.

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <filesystem>
#include <unistd.h>
#include <stdexcept>

#include "strider/learn/fitness.hpp"
#include "strider/learn/optimizer.hpp"

namespace strider::learn {
namespace {

OptimizeConfig config(Method method, const std::string& fitness, double lo, double hi, double start, int generations) {
  OptimizeConfig c;
  c.file = "test";
  c.method = method;
  c.fitness = fitness;
  c.seed = 7;
  c.generations = generations;
  for (int i = 0; i < 8; ++i) {
    std::string name(1, 'x');  // append, not operator+: GCC 12 -Wrestrict false positive
    name.append(std::to_string(i));
    c.parameters.push_back({name, lo, hi, start});
  }
  return c;
}

// Wraps a fitness and records whether any evaluated point left the bounds.
struct BoundsWatch {
  const OptimizeConfig& c;
  FitnessFunction inner;
  std::shared_ptr<std::atomic<bool>> outside = std::make_shared<std::atomic<bool>>(false);
  FitnessFunction function() const {
    return [this](const FitnessInput& in) {
      for (std::size_t j = 0; j < in.values.size(); ++j)
        if (in.values[j] < c.parameters[j].min || in.values[j] > c.parameters[j].max) *outside = true;
      return inner(in);
    };
  }
};

RunResult run(const OptimizeConfig& c, RunOptions options = {}) {
  const BoundsWatch watch{c, find_fitness(c.fitness).evaluate};
  RunResult r = run_optimizer(c, watch.function(), options);
  EXPECT_FALSE(*watch.outside) << "a candidate left the bounds";
  for (std::size_t j = 0; j < r.best_x.size(); ++j) {
    EXPECT_GE(r.best_x[j], c.parameters[j].min);
    EXPECT_LE(r.best_x[j], c.parameters[j].max);
  }
  return r;
}

TEST(TestFunctions, ClosedForms) {
  const std::vector<double> zero(8, 0.0), one(8, 1.0), half(8, 0.5);
  EXPECT_EQ(sphere(zero), 0.0);
  EXPECT_DOUBLE_EQ(sphere(half), 2.0);
  EXPECT_NEAR(rastrigin(zero), 0.0, 1e-12);
  EXPECT_NEAR(rastrigin(half), 8 * (0.25 + 10 + 10), 1e-9);  // cos(pi) = -1
  EXPECT_EQ(rosenbrock(one), 0.0);
  EXPECT_DOUBLE_EQ(rosenbrock(zero), 7.0);
}

TEST(Evaluation, AveragesSeededRepeatsIndependentOfThreads) {
  const FitnessFunction noisy = [](const FitnessInput& in) { return in.values[0] + static_cast<double>(in.seed % 1000); };
  const std::vector<std::string> names{"x0"};
  const std::vector<double> candidates{0.5, 1.5, 2.5, 3.5, 4.5};
  for (int threads : {1, 2, 3}) {
    const auto f = evaluate_candidates(noisy, names, candidates, 1, {.repeats = 3, .threads = threads, .seed = 11, .generation = 4});
    ASSERT_EQ(f.size(), candidates.size());
    for (std::size_t i = 0; i < candidates.size(); ++i) {
      double expected = 0;
      for (std::uint64_t r = 0; r < 3; ++r) expected += candidates[i] + static_cast<double>(derive_seed(11, 4, i, r) % 1000);
      EXPECT_EQ(f[i], expected / 3) << "threads " << threads << " candidate " << i;
    }
  }
}

TEST(Evaluation, RethrowsFitnessErrors) {
  const FitnessFunction bad = [](const FitnessInput& in) -> double {
    if (in.values[0] > 2) throw std::runtime_error("simulator failed");
    return 0;
  };
  const std::vector<std::string> names{"x0"};
  const std::vector<double> candidates{1, 2, 3, 4};
  EXPECT_THROW(evaluate_candidates(bad, names, candidates, 1, {.threads = 2}), std::runtime_error);
}

TEST(Random, UniformAndNormalMoments) {
  Engine rng(3);
  double su = 0, sn = 0, sn2 = 0;
  constexpr int kN = 200000;
  for (int i = 0; i < kN; ++i) {
    const double u = uniform01(rng);
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    su += u;
    const double z = standard_normal(rng);
    sn += z;
    sn2 += z * z;
  }
  EXPECT_NEAR(su / kN, 0.5, 0.005);
  EXPECT_NEAR(sn / kN, 0.0, 0.01);
  EXPECT_NEAR(sn2 / kN, 1.0, 0.01);
  // The engine itself is specified by the standard: its 10000th output for the default seed.
  Engine std_rng;
  std_rng.discard(9999);
  EXPECT_EQ(std_rng(), 9981545732273789042ULL);
}

// Budgets and tolerances (8 dimensions, start far from the optimum).
TEST(Ga, Sphere8) {
  OptimizeConfig c = config(Method::Ga, "sphere", -5, 5, 4, 150);  // 40 + 149 x 38 = 5702 evaluations
  const RunResult r = run(c);
  EXPECT_LT(r.best_f, 1e-3);
  EXPECT_EQ(r.evaluations, 5702u);
}

TEST(Ga, Rastrigin8) {
  OptimizeConfig c = config(Method::Ga, "rastrigin", -5.12, 5.12, 3, 200);
  c.ga.population = 100;
  const RunResult r = run(c);  // 100 + 199 x 98 = 19602 evaluations
  EXPECT_LT(r.best_f, 0.5);
}

TEST(Ga, Rosenbrock8) {
  OptimizeConfig c = config(Method::Ga, "rosenbrock", -2.048, 2.048, -1.5, 600);  // 40 + 599 x 38 = 22802 evaluations
  c.ga.mutation = Mutation::Gaussian;  // small steps follow the curved valley better than polynomial ones
  c.ga.mutation_sigma = 0.005;
  c.ga.mutation_rate = 0.25;
  const RunResult r = run(c);
  EXPECT_LT(r.best_f, 5.0);
}

TEST(Cmaes, Sphere8) {
  OptimizeConfig c = config(Method::Cmaes, "sphere", -5, 5, 4, 200);  // lambda 10: 2000 evaluations
  const RunResult r = run(c);
  EXPECT_LT(r.best_f, 1e-10);
}

TEST(Cmaes, Rastrigin8) {
  OptimizeConfig c = config(Method::Cmaes, "rastrigin", -5.12, 5.12, 3, 200);
  c.cmaes.population = 100;  // a large population smooths Rastrigin's local minima: 20000 evaluations
  const RunResult r = run(c);
  EXPECT_LT(r.best_f, 1.5);
}

TEST(Cmaes, Rosenbrock8) {
  OptimizeConfig c = config(Method::Cmaes, "rosenbrock", -2.048, 2.048, -1.5, 800);  // 8000 evaluations
  const RunResult r = run(c);
  EXPECT_LT(r.best_f, 1e-6);
}

TEST(Cmaes, OptimumOnTheBoundStaysInside) {
  // Sphere over [1, 5]^8: the minimum is the corner x = 1 (f = 8), sampled mostly outside.
  OptimizeConfig c = config(Method::Cmaes, "sphere", 1, 5, 4, 150);
  const RunResult r = run(c);
  EXPECT_NEAR(r.best_f, 8.0, 1e-3);
}

// Every GA operator pair, with the optimum in a corner of the box (sphere over [1, 5]^8, minimum
// 8 at x = 1): candidates stay inside, and the corner is approached within 60 generations.
TEST(Ga, EveryOperatorPairStaysInsideTheBounds) {
  for (Crossover crossover : {Crossover::Sbx, Crossover::BlxAlpha})
    for (Mutation mutation : {Mutation::Polynomial, Mutation::Gaussian}) {
      OptimizeConfig c = config(Method::Ga, "sphere", 1, 5, 4, 60);  // 40 + 59 x 38 = 2282 evaluations
      c.ga.crossover = crossover;
      c.ga.mutation = mutation;
      c.ga.initial_spread = 2;  // most seeds land outside and are reflected in
      const RunResult r = run(c);
      EXPECT_LT(r.best_f, 8.5) << static_cast<int>(crossover) << " " << static_cast<int>(mutation);
      EXPECT_GE(r.best_f, 8.0);
    }
}

void expect_identical(const RunResult& a, const RunResult& b) {
  EXPECT_EQ(a.best_f, b.best_f);
  EXPECT_EQ(a.best_x, b.best_x);
  EXPECT_EQ(a.evaluations, b.evaluations);
  ASSERT_EQ(a.history.size(), b.history.size());
  for (std::size_t i = 0; i < a.history.size(); ++i) {
    EXPECT_EQ(a.history[i].best, b.history[i].best) << i;
    EXPECT_EQ(a.history[i].mean, b.history[i].mean) << i;
    EXPECT_EQ(a.history[i].worst, b.history[i].worst) << i;
  }
}

class Determinism : public ::testing::TestWithParam<Method> {};

TEST_P(Determinism, SameSeedSameResultForAnyThreadCount) {
  OptimizeConfig c = config(GetParam(), "rastrigin", -5.12, 5.12, 3, 30);
  c.threads = 1;
  const RunResult one = run(c);
  const RunResult again = run(c);
  c.threads = 2;
  const RunResult two = run(c);
  expect_identical(one, again);
  expect_identical(one, two);
  c.seed = 8;
  EXPECT_NE(run(c).history.back().mean, one.history.back().mean);
}

TEST_P(Determinism, ResumeAfterKillEqualsUnbrokenRun) {
  const auto dir = std::filesystem::temp_directory_path() / ("strider_learn_resume_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string checkpoint = (dir / (std::string(method_name(GetParam())) + ".txt")).string();
  std::filesystem::remove(checkpoint);
  OptimizeConfig c = config(GetParam(), "rastrigin", -5.12, 5.12, 3, 20);
  c.threads = 2;
  const RunResult unbroken = run(c);

  // Killed in the middle of generation 9's evaluations (a crash of the process).
  std::atomic<int> calls{0};
  const int kill_at = c.method == Method::Ga ? 40 + 7 * 38 + 17 : 8 * 10 + 3;
  const FitnessFunction dying = [&](const FitnessInput& in) {
    if (++calls > kill_at) throw std::runtime_error("killed");
    return rastrigin(in.values);
  };
  EXPECT_THROW(run_optimizer(c, dying, {.checkpoint_path = checkpoint}), std::runtime_error);
  const OptimizerState saved = load_checkpoint(checkpoint, c);
  EXPECT_EQ(saved.generation, 8);

  const RunResult resumed = run(c, {.checkpoint_path = checkpoint, .resume = true});
  expect_identical(unbroken, resumed);
  EXPECT_EQ(load_checkpoint(checkpoint, c).generation, 20);
  std::filesystem::remove_all(dir);
}

TEST_P(Determinism, CheckpointRejectsAnotherRun) {
  const auto path = std::filesystem::temp_directory_path() / ("strider_learn_ckpt_" + std::to_string(::getpid()) + ".txt");
  OptimizeConfig c = config(GetParam(), "sphere", -5, 5, 4, 2);
  run(c, {.checkpoint_path = path.string()});
  OptimizeConfig other = c;
  other.seed = 99;
  EXPECT_THROW(load_checkpoint(path.string(), other), std::runtime_error);
  std::filesystem::remove(path);
}

INSTANTIATE_TEST_SUITE_P(Methods, Determinism, ::testing::Values(Method::Ga, Method::Cmaes),
                         [](const ::testing::TestParamInfo<Method>& tp) { return std::string(method_name(tp.param)); });

TEST(Outputs, BestYamlIsNestedAndCsvHasOneRowPerGeneration) {
  OptimizeConfig c;
  c.file = "f.yaml";
  c.fitness = "sphere";
  c.parameters = {{"walk.step_s", 0, 1, 0.5}, {"walk.lqg.q_m", 0, 1, 0.5}, {"zmp.x_m", 0, 1, 0.5}};
  RunResult r;
  r.best_x = {0.25, 0.5, 0.125};
  r.history = {{3, 4, 5, 10}, {1, 2, 3, 20}};
  const std::string yaml = best_parameters_yaml(c, r);
  EXPECT_NE(yaml.find("walk:\n  step_s: 0.25\n  lqg:\n    q_m: 0.5\nzmp:\n  x_m: 0.125\n"), std::string::npos) << yaml;
  EXPECT_EQ(fitness_csv(r), "generation,evaluations,best,mean,worst\n1,10,3,4,5\n2,20,1,2,3\n");
}

}  // namespace
}  // namespace strider::learn
