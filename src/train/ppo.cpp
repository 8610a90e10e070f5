#include "strider/train/ppo.hpp"

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <numbers>
#include <numeric>
#include <sstream>
#include <stdexcept>

#include "strider/common/threads.hpp"

namespace strider::train {

namespace {

constexpr std::size_t kRecentEpisodes = 100;
constexpr double kStatsEpsilon = 1e-8;

torch::TensorOptions f64() { return torch::TensorOptions().dtype(torch::kFloat64); }

// A seed for (run seed, update, environment): splitmix64 of the packed triple.
std::uint64_t derive_seed(std::uint64_t seed, std::uint64_t update, std::uint64_t env) {
  std::uint64_t z = seed * 0x9E3779B97F4A7C15ULL + update * 0xBF58476D1CE4E5B9ULL + env * 0x94D049BB133111EBULL + 1;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

std::string real_text(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

void push_recent(std::vector<double>& v, double x) {
  if (v.size() == kRecentEpisodes) v.erase(v.begin());
  v.push_back(x);
}

double mean_of(const std::vector<double>& v) {
  return v.empty() ? 0.0 : std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
}

}  // namespace

EpisodeFigures play_episode(Environment& env, std::uint64_t seed, double cap_s, std::size_t observation_size,
                            std::size_t action_size) {
  const double dt = env.step_duration_s();
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(action_size));
  Eigen::VectorXd observation(static_cast<Eigen::Index>(observation_size)), action(zero.size());
  env.reset_for_evaluation(seed);
  EpisodeFigures f;
  double forward_m = 0.0;
  long long steps = 0;
  for (;;) {
    const StepResult s = env.step(zero, observation, action);
    f.ret += s.reward;
    forward_m += s.forward_m;
    ++steps;
    if (s.end == StepEnd::Terminal) {
      f.terminal = true;
      break;
    }
    if (cap_s > 0.0 ? static_cast<double>(steps) * dt >= cap_s - 1e-9 : s.end == StepEnd::Truncated) break;
  }
  f.length_s = static_cast<double>(steps) * dt;
  f.speed_m_s = forward_m / f.length_s;
  return f;
}

std::uint64_t evaluation_seed(int run_seed, int episode) {
  // Update 2^32 - 2 of derive_seed, which no run reaches (its update count is an int).
  return derive_seed(static_cast<std::uint64_t>(run_seed), 0xFFFFFFFEULL, static_cast<std::uint64_t>(episode));
}

// ---- Networks --------------------------------------------------------------------------------

ActorCriticImpl::ActorCriticImpl(std::size_t observation_size, std::size_t action_size, int hidden_layers,
                                 int hidden_width, double init_log_std) {
  // Orthogonal initialisation as in the OpenAI baselines PPO the paper used: gain sqrt(2) for
  // hidden layers, 0.01 for the policy output (its first mean is ~0, the analytical walk), 1 for
  // the value output; biases 0.
  auto make = [this](std::vector<torch::nn::Linear>& out, const std::string& prefix, std::size_t in_size,
                     std::size_t out_size, int layers, int width, double out_gain) {
    std::int64_t in = static_cast<std::int64_t>(in_size);
    for (int i = 0; i <= layers; ++i) {
      const bool last = i == layers;
      const std::int64_t o = last ? static_cast<std::int64_t>(out_size) : width;
      torch::nn::Linear l(torch::nn::LinearOptions(in, o));
      l->to(torch::kFloat64);
      {
        torch::NoGradGuard ng;
        torch::nn::init::orthogonal_(l->weight, last ? out_gain : std::numbers::sqrt2);
        l->bias.zero_();
      }
      out.push_back(register_module(prefix + std::to_string(i), l));
      in = o;
    }
  };
  make(pi_, "pi", observation_size, action_size, hidden_layers, hidden_width, 0.01);
  make(vf_, "vf", observation_size, 1, hidden_layers, hidden_width, 1.0);
  log_std = register_parameter("log_std",
                               torch::full({static_cast<std::int64_t>(action_size)}, init_log_std, f64()));
}

torch::Tensor ActorCriticImpl::mean(const torch::Tensor& obs) {
  torch::Tensor h = obs;
  for (std::size_t i = 0; i + 1 < pi_.size(); ++i) h = torch::tanh(pi_[i]->forward(h));
  return pi_.back()->forward(h);
}

torch::Tensor ActorCriticImpl::value(const torch::Tensor& obs) {
  torch::Tensor h = obs;
  for (std::size_t i = 0; i + 1 < vf_.size(); ++i) h = torch::tanh(vf_[i]->forward(h));
  return vf_.back()->forward(h).squeeze(1);
}

torch::Tensor gaussian_log_prob(const torch::Tensor& mean, const torch::Tensor& log_std,
                                const torch::Tensor& actions, const torch::Tensor& mask) {
  const double half_log_2pi = 0.5 * std::log(2.0 * std::numbers::pi);
  const torch::Tensor z = (actions - mean) * torch::exp(-log_std);
  const torch::Tensor per = -0.5 * z * z - log_std - half_log_2pi;
  return (per * mask).sum(1);
}

torch::Tensor clipped_surrogate(const torch::Tensor& ratio, const torch::Tensor& advantages, double clip) {
  // paper, section 6: L(theta) = E_t[min(r_t A_t, clip(r_t, 1 - eps, 1 + eps) A_t)]
  return torch::min(ratio * advantages, torch::clamp(ratio, 1.0 - clip, 1.0 + clip) * advantages).mean();
}

LossTerms ppo_loss(ActorCritic& net, const torch::Tensor& obs, const torch::Tensor& actions,
                   const torch::Tensor& logp_old, const torch::Tensor& advantages, const torch::Tensor& returns,
                   const torch::Tensor& mask, const PpoParams& p) {
  LossTerms t;
  const torch::Tensor logp = gaussian_log_prob(net->mean(obs), net->log_std, actions, mask);
  const torch::Tensor ratio = torch::exp(logp - logp_old);
  t.surrogate = clipped_surrogate(ratio, advantages, p.clip);
  const torch::Tensor v = net->value(obs);
  t.value_loss = 0.5 * (v - returns).pow(2).mean();
  const double half_log_2pi_e = 0.5 * std::log(2.0 * std::numbers::pi * std::numbers::e);
  t.entropy = ((net->log_std + half_log_2pi_e) * mask).sum();
  t.total = -t.surrogate + p.value_coef * t.value_loss - p.entropy_coef * t.entropy;
  t.approx_kl = (logp_old - logp).mean();
  return t;
}

policy::Mlp to_agent_mlp(const ActorCritic& net, const policy::MlpScaling& scaling) {
  std::vector<policy::DenseLayer> layers;
  for (const torch::nn::Linear& l : net->policy_layers()) {
    const torch::Tensor w = l->weight.detach().to(torch::kFloat64).contiguous();
    const torch::Tensor b = l->bias.detach().to(torch::kFloat64).contiguous();
    policy::DenseLayer d;
    d.weight.resize(w.size(0), w.size(1));
    const double* wp = w.data_ptr<double>();
    for (std::int64_t r = 0; r < w.size(0); ++r)
      for (std::int64_t c = 0; c < w.size(1); ++c) d.weight(r, c) = wp[r * w.size(1) + c];
    d.bias = Eigen::Map<const Eigen::VectorXd>(b.data_ptr<double>(), b.size(0));
    layers.push_back(std::move(d));
  }
  return policy::Mlp(std::move(layers), policy::Activation::Tanh, scaling);
}

// ---- Running statistics ----------------------------------------------------------------------

void RunningStats::add(const Eigen::MatrixXd& samples) {
  if (samples.cols() == 0) return;
  const Eigen::VectorXd batch_mean = samples.rowwise().mean();
  add_moments(static_cast<double>(samples.cols()), batch_mean,
              (samples.colwise() - batch_mean).array().square().rowwise().sum());
}

void RunningStats::add_moments(double n, const Eigen::VectorXd& batch_mean, const Eigen::VectorXd& batch_m2) {
  if (n == 0) return;
  if (count == 0.0) {
    count = n;
    mean = batch_mean;
    m2 = batch_m2;
    return;
  }
  const Eigen::VectorXd delta = batch_mean - mean;
  const double total = count + n;
  mean += delta * (n / total);
  m2 += batch_m2 + delta.array().square().matrix() * (count * n / total);
  count = total;
}

Eigen::VectorXd RunningStats::stddev() const {
  if (count == 0.0) return Eigen::VectorXd::Ones(mean.size());
  return ((m2 / count).array() + kStatsEpsilon).sqrt().matrix();
}

// ---- The run ---------------------------------------------------------------------------------

struct PpoTrainer::Env {
  std::unique_ptr<Environment> env;
  std::mt19937_64 rng;
  std::normal_distribution<double> normal{0.0, 1.0};
  // Episode so far.
  double ret = 0.0, forward_m = 0.0;
  long long length = 0;
  // Rollout buffers (column per step).
  Eigen::MatrixXd obs_raw, obs, act_raw;
  std::vector<double> reward;
  std::vector<StepEnd> end;
  // Finished episodes of this rollout (return, length s, speed).
  std::vector<std::array<double, 3>> finished;
  Eigen::VectorXd exploration, observation, action;
};

PpoTrainer::PpoTrainer(const TrainConfig& config, std::size_t observation_size, ActionSpec spec,
                       EnvironmentFactory factory, RankGroup ranks)
    : config_(config),
      obs_size_(observation_size),
      act_size_(static_cast<std::size_t>(spec.scale.size())),
      spec_(std::move(spec)),
      factory_(std::move(factory)),
      net_(observation_size, static_cast<std::size_t>(spec_.scale.size()), config.ppo.hidden_layers,
           config.ppo.hidden_width, config.ppo.init_log_std),
      ranks_(std::move(ranks)),
      shuffle_rng_(derive_seed(static_cast<std::uint64_t>(config.run.seed), 0xFFFFFFFFULL, 0)),
      start_(std::chrono::steady_clock::now()) {
  const RunParams& r = config_.run;
  if (config_.ppo.steps_per_update % r.environments != 0)
    throw std::invalid_argument("ppo.steps_per_update (" + std::to_string(config_.ppo.steps_per_update) +
                                ") must be a multiple of run.environments (" + std::to_string(r.environments) + ")");
  if (config_.ppo.minibatch_size > config_.ppo.steps_per_update)
    throw std::invalid_argument("ppo.minibatch_size must not exceed ppo.steps_per_update");
  if (act_size_ == 0 || (spec_.scale.array() < 0.0).any())
    throw std::invalid_argument("the action scales must be >= 0, at least one output");
  if (r.evaluate_every_updates % r.checkpoint_every_updates != 0)
    throw std::invalid_argument("run.evaluate_every_updates (" + std::to_string(r.evaluate_every_updates) +
                                ") must be a multiple of run.checkpoint_every_updates (" +
                                std::to_string(r.checkpoint_every_updates) + ")");
  if (ranks_.size < 1 || ranks_.rank < 0 || ranks_.rank >= ranks_.size || (ranks_.size > 1 && !ranks_.sum))
    throw std::invalid_argument("inconsistent rank group: rank " + std::to_string(ranks_.rank) + " of " +
                                std::to_string(ranks_.size));
  torch::set_num_threads(1);
  horizon_ = static_cast<std::size_t>(config_.ppo.steps_per_update / r.environments);
  // The whole network is seeded by the run seed: torch's generator is used only here.
  torch::manual_seed(static_cast<std::uint64_t>(r.seed));
  net_ = ActorCritic(observation_size, act_size_, config.ppo.hidden_layers, config.ppo.hidden_width,
                     config.ppo.init_log_std);
  optimizer_ = std::make_unique<torch::optim::Adam>(
      net_->parameters(), torch::optim::AdamOptions(config_.ppo.learning_rate).eps(config_.ppo.adam_epsilon));
  std::vector<double> m(act_size_);
  for (std::size_t i = 0; i < act_size_; ++i) m[i] = spec_.scale[static_cast<Eigen::Index>(i)] > 0.0 ? 1.0 : 0.0;
  mask_ = torch::tensor(m, f64());
  std::size_t parameters = 0;
  for (const torch::Tensor& t : net_->parameters()) parameters += static_cast<std::size_t>(t.numel());
  gradient_buffer_.resize(parameters);
  stats_.mean = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(obs_size_));
  stats_.m2 = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(obs_size_));
  for (int i = 0; i < r.environments; ++i) {
    auto e = std::make_unique<Env>();
    e->env = factory_(static_cast<std::size_t>(i));
    const auto h = static_cast<Eigen::Index>(horizon_);
    e->obs_raw.resize(static_cast<Eigen::Index>(obs_size_), h);
    e->obs.resize(static_cast<Eigen::Index>(obs_size_), h);
    e->act_raw.resize(static_cast<Eigen::Index>(act_size_), h);
    e->reward.resize(horizon_);
    e->end.resize(horizon_);
    e->exploration = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(act_size_));
    e->observation = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(obs_size_));
    e->action = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(act_size_));
    envs_.push_back(std::move(e));
  }
  distribute_policy();
}

PpoTrainer::~PpoTrainer() = default;

policy::MlpScaling PpoTrainer::scaling() const {
  policy::MlpScaling s;
  s.input_mean = stats_.count > 0.0 ? stats_.mean : Eigen::VectorXd::Zero(static_cast<Eigen::Index>(obs_size_));
  s.input_std = stats_.stddev();
  s.input_clip = config_.ppo.observation_clip;
  s.output_scale = spec_.scale;
  s.output_offset = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(act_size_));
  s.output_min = Eigen::VectorXd::Constant(static_cast<Eigen::Index>(act_size_), -std::numeric_limits<double>::infinity());
  s.output_max = Eigen::VectorXd::Constant(static_cast<Eigen::Index>(act_size_), std::numeric_limits<double>::infinity());
  return s;
}

policy::Mlp PpoTrainer::agent_policy() const { return to_agent_mlp(net_, scaling()); }

void PpoTrainer::distribute_policy() {
  const policy::Mlp mlp = agent_policy();
  for (auto& e : envs_) e->env->set_policy(mlp);
}

void PpoTrainer::restart_environments() {
  for (std::size_t i = 0; i < envs_.size(); ++i) {
    Env& e = *envs_[i];
    // Environment i of rank r is environment r * environments + i of the run.
    const std::size_t global = static_cast<std::size_t>(ranks_.rank) * envs_.size() + i;
    e.rng.seed(derive_seed(static_cast<std::uint64_t>(config_.run.seed), static_cast<std::uint64_t>(updates_), global));
    e.normal.reset();
    e.env->reset(e.rng());
    e.ret = 0.0;
    e.forward_m = 0.0;
    e.length = 0;
  }
}

void PpoTrainer::rollout() {
  const Eigen::VectorXd mean = scaling().input_mean, sd = stats_.stddev();
  const double clip = config_.ppo.observation_clip;
  const torch::Tensor sigma_t = net_->log_std.detach().exp().contiguous();
  const Eigen::VectorXd sigma =
      Eigen::Map<const Eigen::VectorXd>(sigma_t.data_ptr<double>(), static_cast<Eigen::Index>(act_size_));
  auto work = [&](std::size_t first, std::size_t stride) {
    for (std::size_t i = first; i < envs_.size(); i += stride) {
      Env& e = *envs_[i];
      e.finished.clear();
      const double dt = e.env->step_duration_s();
      for (std::size_t t = 0; t < horizon_; ++t) {
        const auto col = static_cast<Eigen::Index>(t);
        for (Eigen::Index k = 0; k < static_cast<Eigen::Index>(act_size_); ++k) {
          const double eps = e.normal(e.rng);
          e.exploration[k] = spec_.scale[k] > 0.0 ? spec_.scale[k] * sigma[k] * eps : 0.0;
        }
        const StepResult s = e.env->step(e.exploration, e.observation, e.action);
        e.obs_raw.col(col) = e.observation;
        e.obs.col(col) = ((e.observation - mean).array() / sd.array()).cwiseMax(-clip).cwiseMin(clip).matrix();
        for (Eigen::Index k = 0; k < static_cast<Eigen::Index>(act_size_); ++k)
          e.act_raw(k, col) = spec_.scale[k] > 0.0 ? e.action[k] / spec_.scale[k] : 0.0;
        e.reward[t] = s.reward;
        e.end[t] = s.end;
        e.ret += s.reward;
        e.forward_m += s.forward_m;
        ++e.length;
        if (s.end != StepEnd::Continue) {
          const double len_s = static_cast<double>(e.length) * dt;
          e.finished.push_back({e.ret, len_s, e.forward_m / len_s});
          e.env->reset(e.rng());
          e.ret = 0.0;
          e.forward_m = 0.0;
          e.length = 0;
        }
      }
    }
  };
  const std::size_t threads = std::min<std::size_t>(static_cast<std::size_t>(config_.run.threads), envs_.size());
  on_threads(threads, [&](std::size_t t) { work(t, threads); });
  for (auto& e : envs_)
    for (const auto& f : e->finished) {
      ++episodes_;
      push_recent(recent_return_, f[0]);
      push_recent(recent_length_s_, f[1]);
      push_recent(recent_speed_, f[2]);
    }
}

void PpoTrainer::evaluate(CurveRow& row) {
  const RunParams& r = config_.run;
  const int episodes = r.evaluate_episodes;
  // Episode k runs on rank k mod size, on one environment per thread; its figures go to slot k,
  // summed over the ranks (each slot is filled by one rank), so the means do not depend on who
  // ran what.
  std::vector<double> figures(3 * static_cast<std::size_t>(episodes), 0.0);  // return, length s, speed
  std::atomic<int> next{ranks_.rank};
  auto work = [&](std::size_t index) {
    for (int k = next.fetch_add(ranks_.size); k < episodes; k = next.fetch_add(ranks_.size)) {
      const EpisodeFigures f =
          play_episode(*envs_[index]->env, evaluation_seed(r.seed, k), r.evaluate_cap_s, obs_size_, act_size_);
      const auto at = 3 * static_cast<std::size_t>(k);
      figures[at] = f.ret;
      figures[at + 1] = f.length_s;
      figures[at + 2] = f.speed_m_s;
    }
  };
  on_threads(std::min<std::size_t>(static_cast<std::size_t>(config_.run.threads), envs_.size()), work);
  sum_over_ranks(figures);
  double ret = 0.0, length_s = 0.0, speed = 0.0;
  for (int k = 0; k < episodes; ++k) {
    const auto at = 3 * static_cast<std::size_t>(k);
    ret += figures[at];
    length_s += figures[at + 1];
    speed += figures[at + 2];
  }
  row.eval_return = ret / episodes;
  row.eval_length_s = length_s / episodes;
  row.eval_speed_m_s = speed / episodes;
}

bool PpoTrainer::best_so_far() const {
  if (curve_.empty() || !curve_.back().evaluated()) return false;
  const double last = curve_.back().eval_return;
  return std::none_of(curve_.begin(), curve_.end() - 1,
                      [last](const CurveRow& r) { return r.evaluated() && r.eval_return >= last; });
}

void PpoTrainer::learn(CurveRow& row) {
  const PpoParams& p = config_.ppo;
  const auto n = static_cast<std::int64_t>(horizon_ * envs_.size());
  const auto h = static_cast<std::int64_t>(horizon_);
  const auto no = static_cast<std::int64_t>(obs_size_), na = static_cast<std::int64_t>(act_size_);
  torch::Tensor obs = torch::empty({n, no}, f64()), act = torch::empty({n, na}, f64());
  for (std::size_t i = 0; i < envs_.size(); ++i) {
    // Eigen is column-major: column t of (obs x horizon) is row t of a row-major (horizon x obs).
    const auto first = static_cast<std::int64_t>(i) * h;
    obs.slice(0, first, first + h).copy_(torch::from_blob(envs_[i]->obs.data(), {h, no}, f64()));
    act.slice(0, first, first + h).copy_(torch::from_blob(envs_[i]->act_raw.data(), {h, na}, f64()));
  }
  torch::Tensor values, logp_old;
  {
    torch::NoGradGuard ng;
    values = net_->value(obs).contiguous();
    logp_old = gaussian_log_prob(net_->mean(obs), net_->log_std, act, mask_).contiguous();
  }
  std::vector<double> adv(static_cast<std::size_t>(n)), ret(static_cast<std::size_t>(n));
  const double* v = values.data_ptr<double>();
  for (std::size_t i = 0; i < envs_.size(); ++i) {
    const std::size_t first = i * horizon_;
    const std::span<const double> vi(v + first, horizon_);
    compute_gae(envs_[i]->reward, vi, envs_[i]->end, vi.back(), p.gamma, p.gae_lambda,
                std::span<double>(adv).subspan(first, horizon_), std::span<double>(ret).subspan(first, horizon_));
  }
  const torch::Tensor adv_t = torch::tensor(adv, f64()), ret_t = torch::tensor(ret, f64());

  std::vector<std::int64_t> order(static_cast<std::size_t>(n));
  std::iota(order.begin(), order.end(), 0);
  const auto mb = static_cast<std::int64_t>(p.minibatch_size);
  double surrogate = 0.0, value_loss = 0.0, kl = 0.0;
  for (int epoch = 0; epoch < p.epochs; ++epoch) {
    std::shuffle(order.begin(), order.end(), shuffle_rng_);
    surrogate = value_loss = kl = 0.0;
    int batches = 0;
    for (std::int64_t b = 0; b + mb <= n; b += mb) {
      const torch::Tensor idx = torch::from_blob(order.data() + b, {mb}, torch::kInt64);
      torch::Tensor a = adv_t.index_select(0, idx);
      if (p.normalize_advantages) a = (a - a.mean()) / (a.std() + 1e-8);
      const LossTerms t = ppo_loss(net_, obs.index_select(0, idx), act.index_select(0, idx),
                                   logp_old.index_select(0, idx), a, ret_t.index_select(0, idx), mask_, p);
      optimizer_->zero_grad();
      t.total.backward();  // one backward pass for policy and value together
      average_gradients();
      torch::nn::utils::clip_grad_norm_(net_->parameters(), p.max_grad_norm);
      optimizer_->step();
      surrogate += t.surrogate.item<double>();
      value_loss += t.value_loss.item<double>();
      kl += t.approx_kl.item<double>();
      ++batches;
    }
    surrogate /= batches;
    value_loss /= batches;
    kl /= batches;
    if (p.target_kl > 0.0) {
      // Early stop: the epoch's mean approximate KL (over every rank, so that all stop together)
      // past 1.5 x target_kl ends the update.
      std::array<double, 1> shared{kl};
      sum_over_ranks(shared);
      if (shared[0] / ranks_.size > 1.5 * p.target_kl) break;
    }
  }
  row.surrogate = surrogate;
  row.value_loss = value_loss;
  row.approx_kl = kl;
  {
    torch::NoGradGuard ng;
    row.mean_std = (net_->log_std.exp() * mask_).sum().item<double>() / mask_.sum().item<double>();
  }
}

const CurveRow& PpoTrainer::update() {
  const auto t0 = std::chrono::steady_clock::now();
  if (at_checkpoint()) restart_environments();
  rollout();
  CurveRow row;
  learn(row);
  // The statistics take in this rollout only after the update that used it.
  take_in_observations();
  check_ranks_agree();
  distribute_policy();
  ++updates_;
  steps_ += static_cast<long long>(horizon_ * envs_.size()) * ranks_.size;
  const auto t1 = std::chrono::steady_clock::now();
  row.update = updates_;
  row.steps = steps_;
  row.steps_per_s = static_cast<double>(horizon_ * envs_.size()) * ranks_.size /
                    std::chrono::duration<double>(t1 - t0).count();
  if (config_.run.evaluate_every_updates > 0 && updates_ % config_.run.evaluate_every_updates == 0) evaluate(row);
  row.wall_s = wall_before_s_ + std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  // The episode figures: the mean over the ranks that have ended an episode of their recent means.
  std::array<double, 5> figures{recent_return_.empty() ? 0.0 : 1.0, mean_of(recent_return_),
                                mean_of(recent_length_s_), mean_of(recent_speed_), static_cast<double>(episodes_)};
  sum_over_ranks(figures);
  const double with_episodes = std::max(figures[0], 1.0);
  row.episodes = static_cast<int>(std::lround(figures[4]));
  row.mean_return = figures[1] / with_episodes;
  row.mean_length_s = figures[2] / with_episodes;
  row.mean_speed_m_s = figures[3] / with_episodes;
  curve_.push_back(row);
  return curve_.back();
}

void PpoTrainer::sum_over_ranks(std::span<double> values) const {
  if (ranks_.size > 1) ranks_.sum(values);
}

void PpoTrainer::average_gradients() {
  if (ranks_.size == 1) return;
  std::size_t at = 0;
  for (const torch::Tensor& p : net_->parameters()) {
    const torch::Tensor g = p.grad().contiguous();
    const auto n = static_cast<std::size_t>(g.numel());
    std::copy_n(g.data_ptr<double>(), n, gradient_buffer_.begin() + static_cast<std::ptrdiff_t>(at));
    at += n;
  }
  ranks_.sum(gradient_buffer_);
  const double inv = 1.0 / ranks_.size;
  at = 0;
  torch::NoGradGuard ng;
  for (torch::Tensor& p : net_->parameters()) {
    torch::Tensor g = p.mutable_grad();
    const auto n = static_cast<std::size_t>(g.numel());
    const torch::Tensor mean = torch::from_blob(gradient_buffer_.data() + at, g.sizes(), f64()) * inv;
    g.copy_(mean);
    at += n;
  }
}

void PpoTrainer::take_in_observations() {
  if (ranks_.size == 1) {
    for (auto& e : envs_) stats_.add(e->obs_raw);
    return;
  }
  // The moments of every rank's rollout (Chan et al.): the sum of the counts and of the sums
  // gives the mean, then the deviations from it summed give m2.
  const auto no = static_cast<Eigen::Index>(obs_size_);
  std::vector<double> first(static_cast<std::size_t>(no) + 1, 0.0);
  for (auto& e : envs_) {
    first[0] += static_cast<double>(e->obs_raw.cols());
    Eigen::Map<Eigen::VectorXd>(first.data() + 1, no) += e->obs_raw.rowwise().sum();
  }
  sum_over_ranks(first);
  const double n = first[0];
  const Eigen::VectorXd mean = Eigen::Map<const Eigen::VectorXd>(first.data() + 1, no) / n;
  std::vector<double> second(static_cast<std::size_t>(no), 0.0);
  for (auto& e : envs_)
    Eigen::Map<Eigen::VectorXd>(second.data(), no) += (e->obs_raw.colwise() - mean).array().square().rowwise().sum().matrix();
  sum_over_ranks(second);
  stats_.add_moments(n, mean, Eigen::Map<const Eigen::VectorXd>(second.data(), no));
}

void PpoTrainer::check_ranks_agree() const {
  if (ranks_.size == 1) return;
  // Every rank holds the same network when the sum over the ranks of a checksum c is size * c.
  double c = 0.0;
  {
    torch::NoGradGuard ng;
    std::int64_t k = 0;
    for (const torch::Tensor& p : net_->parameters()) {
      const torch::Tensor flat = p.detach().reshape({-1});
      const torch::Tensor w = torch::arange(k + 1, k + 1 + flat.numel(), f64());
      c += (flat * w).sum().item<double>();
      k += flat.numel();
    }
  }
  std::array<double, 2> sums{c, c * c};
  sum_over_ranks(sums);
  const double size = ranks_.size;
  if (std::abs(size * sums[1] - sums[0] * sums[0]) > 1e-9 * std::max(1.0, sums[0] * sums[0]))
    throw std::runtime_error("the ranks' networks differ after update " + std::to_string(updates_ + 1) +
                             " (rank " + std::to_string(ranks_.rank) + " checksum " + real_text(c) + ")");
}

// ---- Checkpoints -----------------------------------------------------------------------------

namespace {

void write_vector(std::ostream& out, const std::string& key, const Eigen::VectorXd& v) {
  out << key << ' ' << v.size();
  for (Eigen::Index i = 0; i < v.size(); ++i) out << ' ' << real_text(v[i]);
  out << '\n';
}

void write_list(std::ostream& out, const std::string& key, const std::vector<double>& v) {
  out << key << ' ' << v.size();
  for (double x : v) out << ' ' << real_text(x);
  out << '\n';
}

void expect_key(std::istream& in, const std::string& key, const std::filesystem::path& file) {
  std::string k;
  if (!(in >> k) || k != key)
    throw std::runtime_error(file.string() + ": expected key '" + key + "', found '" + k + "'");
}

double read_real(std::istream& in, const std::filesystem::path& file) {
  std::string s;
  in >> s;
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (s.empty() || end != s.c_str() + s.size()) throw std::runtime_error(file.string() + ": bad number '" + s + "'");
  return v;
}

Eigen::VectorXd read_vector(std::istream& in, const std::string& key, const std::filesystem::path& file) {
  expect_key(in, key, file);
  Eigen::Index n = 0;
  in >> n;
  Eigen::VectorXd v(n);
  for (Eigen::Index i = 0; i < n; ++i) v[i] = read_real(in, file);
  return v;
}

// The observation statistics after their key stats_count.
RunningStats read_stats(std::istream& in, const std::filesystem::path& file, std::size_t size) {
  RunningStats st;
  st.count = read_real(in, file);
  st.mean = read_vector(in, "stats_mean", file);
  st.m2 = read_vector(in, "stats_m2", file);
  if (st.mean.size() != static_cast<Eigen::Index>(size) || st.m2.size() != st.mean.size())
    throw std::runtime_error(file.string() + ": observation statistics of size " + std::to_string(st.mean.size()) +
                             ", expected " + std::to_string(size));
  return st;
}

std::vector<double> read_list(std::istream& in, const std::string& key, const std::filesystem::path& file) {
  const Eigen::VectorXd v = read_vector(in, key, file);
  return {v.data(), v.data() + v.size()};
}

}  // namespace

void PpoTrainer::save_checkpoint(const std::filesystem::path& dir) const {
  if (!at_checkpoint()) throw std::logic_error("save_checkpoint: not at a checkpoint boundary");
  std::filesystem::create_directories(dir);
  torch::save(net_, (dir / "network.pt").string());
  torch::save(*optimizer_, (dir / "optimizer.pt").string());
  std::ofstream out(dir / "state.txt.tmp");
  out << "strider_ppo_checkpoint 2\n";
  out << "updates " << updates_ << "\nsteps " << steps_ << "\nepisodes " << episodes_ << '\n';
  out << "wall_s " << real_text(curve_.empty() ? 0.0 : curve_.back().wall_s) << '\n';
  out << "stats_count " << real_text(stats_.count) << '\n';
  write_vector(out, "stats_mean", stats_.mean);
  write_vector(out, "stats_m2", stats_.m2);
  write_list(out, "recent_return", recent_return_);
  write_list(out, "recent_length_s", recent_length_s_);
  write_list(out, "recent_speed", recent_speed_);
  out << "shuffle_rng " << shuffle_rng_ << '\n';
  out << "curve " << curve_.size() << '\n';
  for (const CurveRow& r : curve_) {
    out << r.update << ' ' << r.steps << ' ' << real_text(r.wall_s) << ' ' << real_text(r.steps_per_s) << ' '
        << r.episodes << ' ' << real_text(r.mean_return) << ' ' << real_text(r.mean_length_s) << ' '
        << real_text(r.mean_speed_m_s) << ' ' << real_text(r.surrogate) << ' ' << real_text(r.value_loss) << ' '
        << real_text(r.approx_kl) << ' ' << real_text(r.mean_std) << ' ' << real_text(r.eval_return) << ' '
        << real_text(r.eval_length_s) << ' ' << real_text(r.eval_speed_m_s) << '\n';
  }
  out << "end\n";
  out.close();
  if (!out) throw std::runtime_error("cannot write " + (dir / "state.txt.tmp").string());
  std::filesystem::rename(dir / "state.txt.tmp", dir / "state.txt");
}

void PpoTrainer::load_checkpoint(const std::filesystem::path& dir) {
  const std::filesystem::path file = dir / "state.txt";
  std::ifstream in(file);
  if (!in) throw std::runtime_error("cannot read the checkpoint " + file.string());
  expect_key(in, "strider_ppo_checkpoint", file);
  int version = 0;
  in >> version;
  if (version != 2) throw std::runtime_error(file.string() + ": checkpoint version " + std::to_string(version) + ", expected 2");
  expect_key(in, "updates", file);
  in >> updates_;
  expect_key(in, "steps", file);
  in >> steps_;
  expect_key(in, "episodes", file);
  in >> episodes_;
  expect_key(in, "wall_s", file);
  wall_before_s_ = read_real(in, file);
  expect_key(in, "stats_count", file);
  stats_ = read_stats(in, file, obs_size_);
  recent_return_ = read_list(in, "recent_return", file);
  recent_length_s_ = read_list(in, "recent_length_s", file);
  recent_speed_ = read_list(in, "recent_speed", file);
  expect_key(in, "shuffle_rng", file);
  in >> shuffle_rng_;
  expect_key(in, "curve", file);
  std::size_t rows = 0;
  in >> rows;
  curve_.clear();
  for (std::size_t i = 0; i < rows; ++i) {
    CurveRow r;
    in >> r.update >> r.steps;
    r.wall_s = read_real(in, file);
    r.steps_per_s = read_real(in, file);
    in >> r.episodes;
    r.mean_return = read_real(in, file);
    r.mean_length_s = read_real(in, file);
    r.mean_speed_m_s = read_real(in, file);
    r.surrogate = read_real(in, file);
    r.value_loss = read_real(in, file);
    r.approx_kl = read_real(in, file);
    r.mean_std = read_real(in, file);
    r.eval_return = read_real(in, file);
    r.eval_length_s = read_real(in, file);
    r.eval_speed_m_s = read_real(in, file);
    curve_.push_back(r);
  }
  expect_key(in, "end", file);
  if (!in || !at_checkpoint())
    throw std::runtime_error(file.string() + ": truncated, or written at update " + std::to_string(updates_) +
                             " which is not a checkpoint boundary of this configuration");
  torch::load(net_, (dir / "network.pt").string());
  torch::load(*optimizer_, (dir / "optimizer.pt").string());
  if (ranks_.rank != 0) {
    // The lead rank wrote the checkpoint: its episode figures are the ones kept; the others
    // count theirs afresh (the rollouts and the network do not depend on them).
    episodes_ = 0;
    recent_return_.clear();
    recent_length_s_.clear();
    recent_speed_.clear();
  }
  start_ = std::chrono::steady_clock::now();
  distribute_policy();
}

void PpoTrainer::start_from_checkpoint(const std::filesystem::path& dir) {
  // A trainer restoring the other run's state, of which only the network and the statistics
  // are kept (its configuration may differ in everything but the network's shape).
  const std::filesystem::path file = dir / "state.txt";
  std::ifstream in(file);
  if (!in) throw std::runtime_error("cannot read the checkpoint " + file.string());
  std::string key;
  while (in >> key && key != "stats_count") {
  }
  if (key != "stats_count") throw std::runtime_error(file.string() + ": no observation statistics");
  stats_ = read_stats(in, file, obs_size_);
  torch::load(net_, (dir / "network.pt").string());
  optimizer_ = std::make_unique<torch::optim::Adam>(
      net_->parameters(), torch::optim::AdamOptions(config_.ppo.learning_rate).eps(config_.ppo.adam_epsilon));
  distribute_policy();
}

void PpoTrainer::set_initial_log_std(std::size_t output, double log_std) {
  if (updates_ != 0) throw std::logic_error("set_initial_log_std: the run has already updated");
  if (output >= act_size_)
    throw std::invalid_argument("set_initial_log_std: output " + std::to_string(output) + " of " +
                                std::to_string(act_size_));
  torch::NoGradGuard ng;
  net_->log_std[static_cast<std::int64_t>(output)].fill_(log_std);
}

std::string curve_csv(const std::vector<CurveRow>& curve) {
  std::ostringstream out;
  out << "update,steps,wall_s,steps_per_s,episodes,mean_return,mean_length_s,mean_speed_m_s,surrogate,value_loss,"
         "approx_kl,mean_std,eval_return,eval_length_s,eval_speed_m_s\n";
  for (const CurveRow& r : curve) {
    out << r.update << ',' << r.steps << ',' << real_text(r.wall_s) << ',' << real_text(r.steps_per_s) << ','
        << r.episodes << ',' << real_text(r.mean_return) << ',' << real_text(r.mean_length_s) << ','
        << real_text(r.mean_speed_m_s) << ',' << real_text(r.surrogate) << ',' << real_text(r.value_loss) << ','
        << real_text(r.approx_kl) << ',' << real_text(r.mean_std);
    // Empty where the update was not evaluated.
    for (double v : {r.eval_return, r.eval_length_s, r.eval_speed_m_s}) out << ',' << (std::isnan(v) ? "" : real_text(v));
    out << '\n';
  }
  return out.str();
}

}  // namespace strider::train
