// The PPO core against independent references: the agent's MLP against libtorch's forward pass,
// GAE and the clipped objective against hand-computed examples, the loss gradient against
// central finite differences, the parameter file against the paper's settings.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <utility>
#include <vector>

#include "strider/common/params.hpp"
#include "strider/policy/layout.hpp"
#include "strider/train/gae.hpp"
#include "strider/train/ppo.hpp"
#include "strider/train/ppo_config.hpp"
#include "strider_test_paths.hpp"

namespace strider::train {
namespace {

torch::TensorOptions f64() { return torch::TensorOptions().dtype(torch::kFloat64); }

TEST(AgentMlp, MatchesTorchForwardOnRandomWeightsAndInputs) {
  torch::manual_seed(7);
  std::mt19937_64 rng(11);
  std::normal_distribution<double> n(0.0, 1.0);
  const std::size_t in = policy::kObservationSize, out = policy::kActionSize;
  ActorCritic net(in, out, 2, 64, -0.5);
  {
    torch::NoGradGuard ng;
    for (torch::Tensor& p : net->parameters()) p.copy_(torch::randn_like(p) * 0.5);
  }
  policy::MlpScaling s;
  s.input_mean.resize(static_cast<Eigen::Index>(in));
  s.input_std.resize(static_cast<Eigen::Index>(in));
  for (Eigen::Index i = 0; i < s.input_mean.size(); ++i) {
    s.input_mean[i] = n(rng);
    s.input_std[i] = 0.2 + std::abs(n(rng));
  }
  s.input_clip = 3.0;
  s.output_scale = Eigen::VectorXd::Random(static_cast<Eigen::Index>(out));
  s.output_offset = Eigen::VectorXd::Random(static_cast<Eigen::Index>(out));
  s.output_min = Eigen::VectorXd::Constant(static_cast<Eigen::Index>(out), -std::numeric_limits<double>::infinity());
  s.output_max = Eigen::VectorXd::Constant(static_cast<Eigen::Index>(out), std::numeric_limits<double>::infinity());
  const policy::Mlp mlp = to_agent_mlp(net, s);
  ASSERT_EQ(mlp.input_size(), in);
  ASSERT_EQ(mlp.output_size(), out);
  ASSERT_EQ(mlp.hidden_sizes(), (std::vector<std::size_t>{64, 64}));
  policy::MlpWorkspace ws(mlp);
  for (int trial = 0; trial < 50; ++trial) {
    Eigen::VectorXd x(static_cast<Eigen::Index>(in));
    for (Eigen::Index i = 0; i < x.size(); ++i) x[i] = 2.0 * n(rng);
    Eigen::VectorXd y(static_cast<Eigen::Index>(out));
    policy::forward(mlp, x, ws, y);
    // The reference: libtorch on the same normalisation.
    torch::Tensor xt = torch::from_blob(x.data(), {1, static_cast<std::int64_t>(in)}, f64()).clone();
    const torch::Tensor mean = torch::from_blob(s.input_mean.data(), {static_cast<std::int64_t>(in)}, f64());
    const torch::Tensor sd = torch::from_blob(s.input_std.data(), {static_cast<std::int64_t>(in)}, f64());
    torch::NoGradGuard ng;
    const torch::Tensor mu = net->mean(torch::clamp((xt - mean) / sd, -3.0, 3.0));
    for (Eigen::Index k = 0; k < y.size(); ++k) {
      const double expected = s.output_offset[k] + s.output_scale[k] * mu[0][k].item<double>();
      EXPECT_NEAR(y[k], expected, 1e-6) << "trial " << trial << " output " << k;
    }
  }
}

TEST(Gae, HandComputedWithoutEpisodeEnd) {
  const std::array<double, 3> r{1, 2, 3}, v{0.5, 1.0, 1.5};
  const std::array<StepEnd, 3> e{StepEnd::Continue, StepEnd::Continue, StepEnd::Continue};
  std::array<double, 3> a{}, ret{};
  compute_gae(r, v, e, 2.0, 0.9, 0.8, a, ret);
  // delta_2 = 3 + 0.9 * 2 - 1.5 = 3.3; delta_1 = 2 + 0.9 * 1.5 - 1 = 2.35; delta_0 = 1 + 0.9 - 0.5 = 1.4
  EXPECT_NEAR(a[2], 3.3, 1e-12);
  EXPECT_NEAR(a[1], 2.35 + 0.72 * 3.3, 1e-12);
  EXPECT_NEAR(a[0], 1.4 + 0.72 * (2.35 + 0.72 * 3.3), 1e-12);
  EXPECT_NEAR(ret[0], 4.80272 + 0.5, 1e-12);
  EXPECT_NEAR(ret[1], 4.726 + 1.0, 1e-12);
  EXPECT_NEAR(ret[2], 3.3 + 1.5, 1e-12);
}

TEST(Gae, TerminalAndTruncatedSteps) {
  const std::array<double, 3> r{1, 2, 3}, v{0.5, 1.0, 1.5};
  std::array<double, 3> a{}, ret{};
  compute_gae(r, v, std::array<StepEnd, 3>{StepEnd::Continue, StepEnd::Terminal, StepEnd::Continue}, 2.0, 0.9, 0.8, a,
              ret);
  EXPECT_NEAR(a[2], 3.3, 1e-12);
  EXPECT_NEAR(a[1], 1.0, 1e-12);          // 2 + 0 - 1
  EXPECT_NEAR(a[0], 1.4 + 0.72 * 1.0, 1e-12);
  compute_gae(r, v, std::array<StepEnd, 3>{StepEnd::Continue, StepEnd::Truncated, StepEnd::Continue}, 2.0, 0.9, 0.8,
              a, ret);
  EXPECT_NEAR(a[1], 1.9, 1e-12);          // 2 + 0.9 * V(s_1) - V(s_1)
  EXPECT_NEAR(a[0], 1.4 + 0.72 * 1.9, 1e-12);
}

TEST(Gae, LambdaOneGammaOneIsTheMonteCarloReturn) {
  const std::vector<double> r{0.3, -1.0, 2.0, 0.5}, v{0.1, 0.7, -0.2, 0.4};
  const std::vector<StepEnd> e(4, StepEnd::Continue);
  std::vector<double> a(4), ret(4);
  compute_gae(r, v, e, 1.25, 1.0, 1.0, a, ret);
  double g = 1.25;
  for (std::size_t k = 4; k-- > 0;) {
    g += r[k];
    EXPECT_NEAR(ret[k], g, 1e-12);
    EXPECT_NEAR(a[k], g - v[k], 1e-12);
  }
}

TEST(ClippedSurrogate, HandComputed) {
  const torch::Tensor ratio = torch::tensor({0.5, 1.1, 1.5, 0.7}, f64());
  const torch::Tensor adv = torch::tensor({1.0, -2.0, 3.0, -1.0}, f64());
  // min(r A, clip(r, 0.8, 1.2) A): 0.5, -2.2, 3.6, -0.8
  EXPECT_NEAR(clipped_surrogate(ratio, adv, 0.2).item<double>(), (0.5 - 2.2 + 3.6 - 0.8) / 4.0, 1e-15);
}

TEST(GaussianLogProb, ClosedFormAndMask) {
  const torch::Tensor mean = torch::tensor({{0.3, 5.0}}, f64());
  const torch::Tensor log_std = torch::tensor({-0.5, 2.0}, f64());
  const torch::Tensor a = torch::tensor({{1.0, -7.0}}, f64());
  const double sigma = std::exp(-0.5);
  const double expected = -0.5 * std::pow((1.0 - 0.3) / sigma, 2) - std::log(sigma) - 0.5 * std::log(2 * std::numbers::pi);
  EXPECT_NEAR(gaussian_log_prob(mean, log_std, a, torch::tensor({1.0, 0.0}, f64())).item<double>(), expected, 1e-14);
}

TEST(PpoLoss, GradientMatchesFiniteDifferences) {
  torch::manual_seed(3);
  ActorCritic net(3, 2, 1, 5, -0.3);
  PpoParams p;
  p.entropy_coef = 0.05;  // every term of the loss in the check
  const std::int64_t b = 16;
  const torch::Tensor obs = torch::randn({b, 3}, f64());
  const torch::Tensor act = torch::randn({b, 2}, f64());
  const torch::Tensor mask = torch::tensor({1.0, 1.0}, f64());
  torch::Tensor logp_old;
  {
    torch::NoGradGuard ng;
    // Ratios spread over both sides of the clip range.
    logp_old = gaussian_log_prob(net->mean(obs), net->log_std, act, mask) + 0.4 * torch::randn({b}, f64());
  }
  const torch::Tensor adv = torch::randn({b}, f64()), ret = torch::randn({b}, f64());
  net->zero_grad();
  ppo_loss(net, obs, act, logp_old, adv, ret, mask, p).total.backward();
  const double h = 1e-6;
  int checked = 0;
  for (torch::Tensor& param : net->parameters()) {
    const torch::Tensor grad = param.grad().clone();
    auto flat = param.view({-1});
    for (std::int64_t i = 0; i < flat.size(0); ++i) {
      torch::NoGradGuard ng;
      const double x0 = flat[i].item<double>();
      flat[i] = x0 + h;
      const double up = ppo_loss(net, obs, act, logp_old, adv, ret, mask, p).total.item<double>();
      flat[i] = x0 - h;
      const double down = ppo_loss(net, obs, act, logp_old, adv, ret, mask, p).total.item<double>();
      flat[i] = x0;
      const double fd = (up - down) / (2.0 * h);
      EXPECT_NEAR(grad.view({-1})[i].item<double>(), fd, 1e-6 * std::max(1.0, std::abs(fd)));
      ++checked;
    }
  }
  EXPECT_GT(checked, 50);
}

// Each shipped pair: the tuned walk's (ppo.yaml, ppo_stage2.yaml) and the faster walk's
// (ppo_fast.yaml, ppo_fast_stage2.yaml, scripts/train.sh --fast).
TEST(TrainConfig, ShippedFilesHoldThePapersSettingsAndStageTwoContinuesStageOne) {
  const std::pair<const char*, const char*> pairs[] = {{"ppo.yaml", "ppo_stage2.yaml"},
                                                      {"ppo_fast.yaml", "ppo_fast_stage2.yaml"}};
  for (const auto& [first, second] : pairs) {
    SCOPED_TRACE(first);
    const TrainConfig one = load_train_config(strider::testing::source_dir() / "params/train" / first);
    const TrainConfig two = load_train_config(strider::testing::source_dir() / "params/train" / second);
    for (const TrainConfig* c : {&one, &two}) {
      EXPECT_EQ(c->ppo.hidden_layers, 2);
      EXPECT_EQ(c->ppo.hidden_width, 64);
      EXPECT_DOUBLE_EQ(c->ppo.clip, 0.2);
      EXPECT_DOUBLE_EQ(c->ppo.entropy_coef, 0.0);
      EXPECT_EQ(c->ppo.epochs, 10);
      EXPECT_EQ(c->ppo.minibatch_size, 64);
      EXPECT_DOUBLE_EQ(c->ppo.learning_rate, 2.5e-4);
      EXPECT_EQ(c->ppo.steps_per_update, 4096);
      EXPECT_DOUBLE_EQ(c->ppo.gamma, 0.99);
      EXPECT_DOUBLE_EQ(c->ppo.gae_lambda, 0.95);
      // --from needs a checkpoint at the end of stage 1.
      EXPECT_EQ(c->run.total_steps % (c->ppo.steps_per_update * c->run.checkpoint_every_updates), 0);
      // Evaluated (the best is what scripts/train.sh keeps), on checkpoint boundaries, the last update too.
      EXPECT_GT(c->run.evaluate_every_updates, 0);
      EXPECT_EQ(c->run.evaluate_every_updates % c->run.checkpoint_every_updates, 0);
      EXPECT_EQ(c->run.total_steps % (c->ppo.steps_per_update * c->run.evaluate_every_updates), 0);
    }
    EXPECT_EQ(one.stability.stage, TrainStage::Arms);
    EXPECT_EQ(two.stability.stage, TrainStage::ArmsComHeight);
    // Both stages stop an update early past their KL bound (the paper runs every epoch; the
    // measurements that made the change are in ppo.yaml and ppo_stage2.yaml).
    EXPECT_GT(one.ppo.target_kl, 0.0);
    EXPECT_GT(two.ppo.target_kl, 0.0);
    // Stage 2 starts exploring the COM height below the arms' starting std (stage 1 never trained
    // that output; the measurements are in ppo_stage2.yaml).
    EXPECT_LT(two.stability.com_height_init_log_std, two.ppo.init_log_std);
    // Stage 2 reads stage 1's network: the same arm outputs mean the same residuals, and it
    // ends its episodes by the same rule.
    EXPECT_EQ(one.stability.arm_residual_scale_rad, two.stability.arm_residual_scale_rad);
    EXPECT_EQ(one.stability.walk_emergency, two.stability.walk_emergency);
  }
}

TEST(TrainConfig, OutOfRangeValueNamesFileKeyValueAndRange) {
  std::string yaml = params::default_yaml<TrainConfig>();
  const std::string key = "clip: 0.2";
  const auto at = yaml.find(key);
  ASSERT_NE(at, std::string::npos);
  yaml.replace(at, key.size(), "clip: 3.5");
  try {
    (void)params::load_string<TrainConfig>(yaml, "ppo.yaml");
    FAIL() << "an out-of-range clip was accepted";
  } catch (const params::Error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("ppo.yaml"), std::string::npos) << m;
    EXPECT_NE(m.find("ppo.clip"), std::string::npos) << m;
    EXPECT_NE(m.find("3.5"), std::string::npos) << m;
    EXPECT_NE(m.find("[0.01, 1.0]"), std::string::npos) << m;
  }
}

}  // namespace
}  // namespace strider::train
