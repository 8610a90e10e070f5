// PPO over several processes (issue 8, item 4), with the ranks as threads of this process and
// an in-process sum in place of MPI_Allreduce: the ranks keep equal networks and still learn;
// a rank whose partner is its mirror image takes exactly the steps of a single process (the
// averaging divides by the rank count); a rank that drifts stops the run; stage 2 starts from a
// stage-1 checkpoint's network and statistics.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <barrier>
#include <cmath>
#include <filesystem>
#include <memory>
#include <span>
#include <stdexcept>
#include <thread>
#include <vector>

#include "strider/common/params.hpp"
#include "strider/train/ppo.hpp"
#include "cart_pole.hpp"

namespace strider::train {
namespace {

TrainConfig cart_pole_config() { return testing::cart_pole_config(512, 2, 1); }
ActionSpec one_output() { return testing::cart_pole_action(); }
using testing::cart_poles;

// MPI_Allreduce(SUM) between threads: every rank writes its values, all add them in rank order.
class ThreadSum {
 public:
  explicit ThreadSum(int ranks) : slots_(static_cast<std::size_t>(ranks)), barrier_(ranks) {}
  void sum(int rank, std::span<double> v) {
    slots_[static_cast<std::size_t>(rank)].assign(v.begin(), v.end());
    barrier_.arrive_and_wait();
    std::fill(v.begin(), v.end(), 0.0);
    for (const auto& s : slots_)
      for (std::size_t i = 0; i < v.size(); ++i) v[i] += s[i];
    barrier_.arrive_and_wait();
  }

 private:
  std::vector<std::vector<double>> slots_;
  std::barrier<> barrier_;
};

double max_weight_difference(const policy::Mlp& a, const policy::Mlp& b) {
  double d = (a.scaling().input_mean - b.scaling().input_mean).cwiseAbs().maxCoeff();
  d = std::max(d, (a.scaling().input_std - b.scaling().input_std).cwiseAbs().maxCoeff());
  for (std::size_t l = 0; l < a.layer_count(); ++l) {
    d = std::max(d, (a.layers()[l].weight - b.layers()[l].weight).cwiseAbs().maxCoeff());
    d = std::max(d, (a.layers()[l].bias - b.layers()[l].bias).cwiseAbs().maxCoeff());
  }
  return d;
}

// Two trainers of the cart-pole as ranks 0 and 1 of one run, summing over bus.
std::array<std::unique_ptr<PpoTrainer>, 2> two_ranks(const TrainConfig& c, ThreadSum& bus) {
  std::array<std::unique_ptr<PpoTrainer>, 2> t;
  for (int r = 0; r < 2; ++r)
    t[static_cast<std::size_t>(r)] = std::make_unique<PpoTrainer>(
        c, 4, one_output(), cart_poles(),
        RankGroup{.rank = r, .size = 2, .sum = [&bus, r](std::span<double> v) { bus.sum(r, v); }});
  return t;
}

TEST(PpoRanks, TwoRanksKeepEqualNetworksCountBothAndLearnTheCartPole) {
  TrainConfig c = cart_pole_config();
  c.run.total_steps = 60 * 512 * 2;  // 60 updates of 2 x 512 steps
  ThreadSum bus(2);
  const std::array<std::unique_ptr<PpoTrainer>, 2> t = two_ranks(c, bus);
  std::array<double, 2> best{0.0, 0.0};
  std::array<long long, 2> steps{0, 0};
  auto run = [&](int r) {
    PpoTrainer& me = *t[static_cast<std::size_t>(r)];
    // Both ranks stop together: the decision uses the summed figures of the curve.
    while (!me.finished() && best[static_cast<std::size_t>(r)] <= 150.0)
      best[static_cast<std::size_t>(r)] = std::max(best[static_cast<std::size_t>(r)], me.update().mean_return);
    steps[static_cast<std::size_t>(r)] = me.steps();
  };
  std::thread other(run, 1);
  run(0);
  other.join();
  EXPECT_EQ(steps[0], steps[1]);
  EXPECT_EQ(steps[0], static_cast<long long>(t[0]->updates()) * 2 * 512);
  EXPECT_EQ(max_weight_difference(t[0]->agent_policy(), t[1]->agent_policy()), 0.0);
  EXPECT_EQ(best[0], best[1]);  // the curve's figures are the ranks' common ones
  EXPECT_GT(best[0], 150.0) << "two ranks never passed a mean return of 150 in " << steps[0] << " steps";
}

TEST(PpoRanks, AMirroredRankTakesTheStepsOfOneProcess) {
  // The "other rank" is this one again: the averaged gradient is this rank's gradient and the
  // observation statistics are this rank's, so the run is a single process's run.
  TrainConfig c = cart_pole_config();
  c.run.total_steps = 3 * 512;
  PpoTrainer alone(c, 4, one_output(), cart_poles());
  c.run.total_steps *= 2;
  PpoTrainer mirrored(c, 4, one_output(), cart_poles(),
                      {.rank = 0, .size = 2, .sum = [](std::span<double> v) {
                         for (double& x : v) x *= 2.0;
                       }});
  while (!alone.finished()) alone.update();
  while (!mirrored.finished()) mirrored.update();
  ASSERT_EQ(alone.updates(), mirrored.updates());
  EXPECT_LT(max_weight_difference(alone.agent_policy(), mirrored.agent_policy()), 1e-9);
  EXPECT_NEAR(alone.curve().back().mean_return, mirrored.curve().back().mean_return, 1e-9);
  EXPECT_EQ(mirrored.curve().back().episodes, 2 * alone.curve().back().episodes);
}

// Evaluation episode k runs on rank k mod 2: both ranks report the figures of all the episodes,
// those of the common policy on every evaluation seed (recomputed here in one cart-pole).
TEST(PpoRanks, TwoRanksShareTheEvaluationEpisodes) {
  TrainConfig c = cart_pole_config();
  c.run.total_steps = 2 * 512 * 2;
  c.run.checkpoint_every_updates = 1;
  c.run.evaluate_every_updates = 2;
  c.run.evaluate_episodes = 5;
  ThreadSum bus(2);
  const std::array<std::unique_ptr<PpoTrainer>, 2> t = two_ranks(c, bus);
  auto run = [&](int r) {
    while (!t[static_cast<std::size_t>(r)]->finished()) t[static_cast<std::size_t>(r)]->update();
  };
  std::thread other(run, 1);
  run(0);
  other.join();
  const CurveRow &a = t[0]->curve().back(), &b = t[1]->curve().back();
  ASSERT_TRUE(a.evaluated() && b.evaluated());
  EXPECT_EQ(a.eval_return, b.eval_return);
  testing::CartPole env(200);
  env.set_policy(t[0]->agent_policy());
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(1);
  Eigen::VectorXd obs(4), act(1);
  double ret = 0.0;
  for (int k = 0; k < c.run.evaluate_episodes; ++k) {
    env.reset(evaluation_seed(c.run.seed, k));
    StepEnd end = StepEnd::Continue;
    while (end == StepEnd::Continue) {
      end = env.step(zero, obs, act).end;
      ret += 1.0;
    }
  }
  EXPECT_DOUBLE_EQ(a.eval_return, ret / c.run.evaluate_episodes);
}

TEST(PpoRanks, ARankThatDriftsStopsTheRun) {
  TrainConfig c = cart_pole_config();
  c.run.total_steps = 4 * 512;
  // The other rank's values differ from this one's by 0.1 %: their networks part after the first step.
  PpoTrainer t(c, 4, one_output(), cart_poles(), {.rank = 0, .size = 2, .sum = [](std::span<double> v) {
                                                     for (double& x : v) x += x * 1.001;
                                                   }});
  EXPECT_THROW(
      {
        try {
          t.update();
        } catch (const std::runtime_error& e) {
          EXPECT_NE(std::string(e.what()).find("networks differ"), std::string::npos) << e.what();
          throw;
        }
      },
      std::runtime_error);
}

TEST(PpoRanks, RejectsAnInconsistentRankGroup) {
  const TrainConfig c = cart_pole_config();
  EXPECT_THROW(PpoTrainer(c, 4, one_output(), cart_poles(), {.rank = 2, .size = 2, .sum = [](std::span<double>) {}}),
               std::invalid_argument);
  EXPECT_THROW(PpoTrainer(c, 4, one_output(), cart_poles(), {.rank = 0, .size = 2}), std::invalid_argument);
}

TEST(PpoStages, StageTwoStartsFromTheStageOneNetworkAndStatistics) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "strider_test_ppo_from";
  std::filesystem::remove_all(dir);
  TrainConfig c = cart_pole_config();
  c.run.total_steps = 4 * 512;
  PpoTrainer first(c, 4, one_output(), cart_poles());
  while (!first.finished()) first.update();
  ASSERT_TRUE(first.at_checkpoint());
  first.save_checkpoint(dir);

  TrainConfig next = c;
  next.ppo.learning_rate = 5e-4;  // another stage may change every setting but the network's shape
  PpoTrainer second(next, 4, one_output(), cart_poles());
  EXPECT_GT(max_weight_difference(first.agent_policy(), second.agent_policy()), 0.0);
  second.start_from_checkpoint(dir);
  EXPECT_EQ(max_weight_difference(first.agent_policy(), second.agent_policy()), 0.0);
  EXPECT_EQ(second.updates(), 0);
  EXPECT_EQ(second.steps(), 0);
  EXPECT_TRUE(second.curve().empty());
  second.update();  // and it trains on
  EXPECT_EQ(second.steps(), 512);
  std::filesystem::remove_all(dir);
}

TEST(PpoStages, ANewRunSetsAnOutputsStartingLogStdBeforeItsFirstUpdate) {
  TrainConfig c = cart_pole_config();
  c.run.total_steps = 2 * 512;
  PpoTrainer t(c, 4, one_output(), cart_poles());
  EXPECT_EQ(t.network()->log_std[0].item<double>(), c.ppo.init_log_std);
  t.set_initial_log_std(0, -3.0);
  EXPECT_EQ(t.network()->log_std[0].item<double>(), -3.0);
  EXPECT_THROW(t.set_initial_log_std(1, -3.0), std::invalid_argument);  // the cart-pole has one output
  // And the run trains on from it (one update moves the log std by a few Adam steps at most).
  const double first_std = t.update().mean_std;
  EXPECT_NEAR(first_std, std::exp(-3.0), 0.01);
  EXPECT_THROW(t.set_initial_log_std(0, -1.0), std::logic_error);
}

}  // namespace
}  // namespace strider::train
