// PPO end to end on a small control task (the cart-pole of cart_pole.hpp): it learns to balance,
// a run resumed from a checkpoint repeats the run that wrote it, and the evaluation of the
// deterministic policy during a run is what it says and changes nothing else.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <memory>

#include "strider/common/params.hpp"
#include "strider/train/ppo.hpp"
#include "cart_pole.hpp"

namespace strider::train {
namespace {

TrainConfig cart_pole_config() { return testing::cart_pole_config(1024, 4, 2); }
ActionSpec one_output() { return testing::cart_pole_action(); }
using testing::cart_poles;

// Budget: 40 updates (40 960 steps). A policy that does not learn ends after ~20-40 steps with a
// random push; balancing for the whole 200-step episode gives 200.
TEST(PpoLearning, BalancesTheCartPoleWithin41kSteps) {
  TrainConfig c = cart_pole_config();
  c.run.total_steps = 40 * 1024;
  PpoTrainer t(c, 4, one_output(), cart_poles());
  const double first = t.update().mean_return;
  double best = 0.0;
  while (!t.finished() && best <= 150.0) best = std::max(best, t.update().mean_return);
  EXPECT_LT(first, 60.0);
  EXPECT_GT(best, 150.0) << "mean return of the last 100 episodes never passed 150";
  std::printf("cart-pole: mean return %.1f after %lld steps (%d updates)\n", best, t.steps(), t.updates());
}

TEST(PpoLearning, ResumeAfterACheckpointContinuesTheSameRun) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "strider_test_ppo_resume";
  std::filesystem::remove_all(dir);
  TrainConfig c = cart_pole_config();
  c.ppo.steps_per_update = 512;
  c.run.checkpoint_every_updates = 2;
  c.run.total_steps = 4 * 512;  // two checkpoint intervals
  c.run.evaluate_every_updates = 2;
  c.run.evaluate_episodes = 3;
  PpoTrainer straight(c, 4, one_output(), cart_poles());
  while (!straight.finished()) straight.update();

  TrainConfig half = c;
  half.run.total_steps = 2 * 512;
  {
    PpoTrainer first(half, 4, one_output(), cart_poles());
    while (!first.finished()) first.update();
    ASSERT_TRUE(first.at_checkpoint());
    first.save_checkpoint(dir);
  }
  PpoTrainer resumed(c, 4, one_output(), cart_poles());
  resumed.load_checkpoint(dir);
  EXPECT_EQ(resumed.updates(), 2);
  while (!resumed.finished()) resumed.update();

  ASSERT_EQ(resumed.curve().size(), straight.curve().size());
  for (std::size_t i = 0; i < straight.curve().size(); ++i) {
    const CurveRow &a = straight.curve()[i], &b = resumed.curve()[i];
    EXPECT_EQ(a.steps, b.steps) << "update " << i;
    EXPECT_EQ(a.episodes, b.episodes) << "update " << i;
    EXPECT_EQ(a.mean_return, b.mean_return) << "update " << i;
    EXPECT_EQ(a.surrogate, b.surrogate) << "update " << i;
    EXPECT_EQ(a.value_loss, b.value_loss) << "update " << i;
    EXPECT_EQ(a.mean_std, b.mean_std) << "update " << i;
    ASSERT_EQ(a.evaluated(), b.evaluated()) << "update " << i;
    if (a.evaluated()) {
      EXPECT_EQ(a.eval_return, b.eval_return) << "update " << i;
    }
  }
  EXPECT_TRUE(resumed.curve()[1].evaluated() && resumed.curve()[3].evaluated());
  // And the same policy at the end.
  const policy::Mlp pa = straight.agent_policy(), pb = resumed.agent_policy();
  for (std::size_t l = 0; l < pa.layer_count(); ++l)
    EXPECT_EQ((pa.layers()[l].weight - pb.layers()[l].weight).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ((pa.scaling().input_mean - pb.scaling().input_mean).cwiseAbs().maxCoeff(), 0.0);
  std::filesystem::remove_all(dir);
}

TEST(PpoLearning, TargetKlEndsTheUpdateAfterTheEpochThatPassesIt) {
  // A target no epoch can stay under: every update stops after its first epoch, exactly as a
  // run of one epoch per update.
  TrainConfig one = cart_pole_config();
  one.ppo.epochs = 1;
  one.run.total_steps = 2 * 1024;
  TrainConfig early = one;
  early.ppo.epochs = 10;
  early.ppo.target_kl = 1e-12;
  PpoTrainer a(one, 4, one_output(), cart_poles()), b(early, 4, one_output(), cart_poles());
  while (!a.finished()) a.update();
  while (!b.finished()) b.update();
  const policy::Mlp pa = a.agent_policy(), pb = b.agent_policy();
  for (std::size_t l = 0; l < pa.layer_count(); ++l)
    EXPECT_EQ((pa.layers()[l].weight - pb.layers()[l].weight).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ(a.curve().back().approx_kl, b.curve().back().approx_kl);
  // And a target that no epoch reaches changes nothing against the full 10 epochs.
  TrainConfig ten = early;
  ten.ppo.target_kl = 0.0;
  TrainConfig loose = early;
  loose.ppo.target_kl = 10.0;
  PpoTrainer c(ten, 4, one_output(), cart_poles()), d(loose, 4, one_output(), cart_poles());
  while (!c.finished()) c.update();
  while (!d.finished()) d.update();
  EXPECT_EQ(c.curve().back().approx_kl, d.curve().back().approx_kl);
  EXPECT_NE(c.curve().back().approx_kl, a.curve().back().approx_kl);
}

// The evaluation falls on checkpoint boundaries, where every environment starts afresh: the
// training columns of a run with it equal those of the same run without it, to the bit.
TEST(PpoEvaluation, LeavesTheTrainingAsItWas) {
  TrainConfig plain = cart_pole_config();
  plain.run.total_steps = 8 * 1024;
  plain.run.checkpoint_every_updates = 2;
  TrainConfig with = plain;
  with.run.evaluate_every_updates = 4;
  with.run.evaluate_episodes = 4;
  PpoTrainer a(plain, 4, one_output(), cart_poles()), b(with, 4, one_output(), cart_poles());
  while (!a.finished()) a.update();
  while (!b.finished()) b.update();
  ASSERT_EQ(a.curve().size(), b.curve().size());
  for (std::size_t i = 0; i < a.curve().size(); ++i) {
    const CurveRow &x = a.curve()[i], &y = b.curve()[i];
    EXPECT_EQ(x.mean_return, y.mean_return) << "update " << i + 1;
    EXPECT_EQ(x.surrogate, y.surrogate) << "update " << i + 1;
    EXPECT_EQ(x.mean_std, y.mean_std) << "update " << i + 1;
    EXPECT_FALSE(x.evaluated());
    EXPECT_EQ(y.evaluated(), (i + 1) % 4 == 0) << "update " << i + 1;
  }
}

// The figures of an evaluation, recomputed outside the trainer: its mean action in a fresh
// cart-pole from each evaluation seed, to the environment's own cap (200 steps) or to
// evaluate_cap_s past it.
TEST(PpoEvaluation, IsTheMeanActionOnTheEvaluationSeeds) {
  for (const double cap_s : {0.0, 6.0}) {
    TrainConfig c = cart_pole_config();
    c.run.total_steps = 2 * 1024;  // the pole still falls in some of the episodes
    c.run.checkpoint_every_updates = 1;
    c.run.evaluate_every_updates = 2;
    c.run.evaluate_episodes = 5;
    c.run.evaluate_cap_s = cap_s;
    PpoTrainer t(c, 4, one_output(), cart_poles());
    while (!t.finished()) t.update();
    const CurveRow& row = t.curve().back();
    ASSERT_TRUE(row.evaluated());
    testing::CartPole env(200);
    env.set_policy(t.agent_policy());
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(1);
    Eigen::VectorXd obs(4), act(1);
    const int max_steps = cap_s > 0.0 ? 300 : 200;
    double ret = 0.0, length_s = 0.0;
    for (int k = 0; k < c.run.evaluate_episodes; ++k) {
      env.reset(evaluation_seed(c.run.seed, k));
      int n = 0;
      StepEnd end = StepEnd::Continue;
      while (end != StepEnd::Terminal && n < max_steps) {
        end = env.step(zero, obs, act).end;
        ++n;
      }
      ret += n;  // 1 per step
      length_s += n * env.step_duration_s();
    }
    EXPECT_DOUBLE_EQ(row.eval_return, ret / c.run.evaluate_episodes) << "cap " << cap_s;
    EXPECT_DOUBLE_EQ(row.eval_length_s, length_s / c.run.evaluate_episodes) << "cap " << cap_s;
    std::printf("cart-pole evaluation after 2 updates, cap %.0f s: return %.1f\n", cap_s, row.eval_return);
  }
}

TEST(PpoEvaluation, BestSoFarIsTheHighestEvaluationYet) {
  TrainConfig c = cart_pole_config();
  c.run.total_steps = 8 * 1024;
  c.run.checkpoint_every_updates = 1;
  c.run.evaluate_every_updates = 1;
  c.run.evaluate_episodes = 3;
  PpoTrainer t(c, 4, one_output(), cart_poles());
  double best = -1.0;
  int bests = 0;
  while (!t.finished()) {
    const CurveRow& r = t.update();
    const bool expected = r.evaluated() && r.eval_return > best;
    EXPECT_EQ(t.best_so_far(), expected) << "update " << r.update;
    if (expected) {
      best = r.eval_return;
      ++bests;
    }
  }
  EXPECT_GE(bests, 2) << "a learning run should improve on its first evaluation";
}

TEST(PpoEvaluation, MustFallOnACheckpointBoundary) {
  TrainConfig c = cart_pole_config();  // checkpoint every 4 updates
  c.run.evaluate_every_updates = 6;
  EXPECT_THROW(PpoTrainer(c, 4, one_output(), cart_poles()), std::invalid_argument);
}

}  // namespace
}  // namespace strider::train
