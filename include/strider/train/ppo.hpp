#pragma once
// PPO with the clipped surrogate objective (paper, section 6; Schulman et al. 2017), the
// network maths on libtorch (double precision, one intra-op thread), the rollouts on the agent's
// own allocation-free MLP (policy/mlp.hpp) in several environments on several threads.
//
// One update:
//   1. rollout: every environment runs steps_per_update / environments steps with the current
//      policy (the agent's Mlp, whose input normalisation holds the running observation mean and
//      standard deviation) plus Gaussian exploration a = mu(s) + sigma * eps, eps ~ N(0, I)
//      (no gradient tracking: libtorch is not involved);
//   2. values and log-probabilities of the rollout in one no-grad batch; GAE (gae.hpp);
//   3. epochs passes over shuffled minibatches: loss = -L_clip + value_coef * L_V
//      - entropy_coef * H, one backward pass for policy and value together, gradient norm
//      clipped, one Adam step;
//   4. the running observation statistics take in the rollout's observations; the policy's
//      weights and statistics are copied into every environment's Mlp.
// Every checkpoint_every_updates updates (and at update 0) every environment starts a new
// episode from a seed derived from (run seed, update, environment), so a run resumed from a
// checkpoint repeats the run that wrote it exactly (same seed, same curve).
//
// Evaluation (run.evaluate_every_updates > 0): after every such update the deterministic
// policy (mean action, what the agent runs) plays run.evaluate_episodes episodes, episode k
// from evaluation_seed(run seed, k), the same episodes each time, in the trainer's own
// environments; the curve row takes their mean return, length and speed. It falls on a
// checkpoint boundary, where every environment starts afresh, so the training is the same with
// or without it. A run's return varies much from update to update (measured: the stage-2 curve
// peaked near 0.6M steps and fell after), and the best evaluation is the policy to keep
// (best_so_far()).
//
// Across processes (issue 8, item 4; `mpirun -np N strider-train`): every rank runs its own
// environments (their seeds are distinct over the ranks) and the same network from the same
// seed; each minibatch gradient is averaged over the ranks before the Adam step (as in the
// baselines PPO the paper used), so every rank takes the same step and the networks stay equal
// (checked after every update: a rank that drifts stops the run). The observation statistics
// take in the rollouts of every rank; the curve's episode figures are averaged over the ranks.
//
// Actions: the network's raw output a (Gaussian, state-independent log std) is scaled per
// output by ActionSpec::scale before it acts (the agent's Mlp output_scale). An output with
// scale 0 is inactive (stage 1 leaves the COM height out): it never acts and is left out of
// the log-probability.

#include <chrono>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <limits>
#include <memory>
#include <random>
#include <span>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <torch/torch.h>

#include "strider/policy/mlp.hpp"
#include "strider/train/gae.hpp"
#include "strider/train/ppo_config.hpp"

namespace strider::train {

// ---- Networks --------------------------------------------------------------------------------

// Policy mean mu(s) (tanh hidden layers, linear output), state-independent log std, and a value
// network V(s) of the same hidden shape. Inputs are normalised observations. Double precision.
class ActorCriticImpl : public torch::nn::Module {
 public:
  ActorCriticImpl(std::size_t observation_size, std::size_t action_size, int hidden_layers, int hidden_width,
                  double init_log_std);

  torch::Tensor mean(const torch::Tensor& obs);   // [B, action_size]
  torch::Tensor value(const torch::Tensor& obs);  // [B]

  const std::vector<torch::nn::Linear>& policy_layers() const { return pi_; }
  torch::Tensor log_std;  // [action_size]

 private:
  std::vector<torch::nn::Linear> pi_;
  std::vector<torch::nn::Linear> vf_;
};
TORCH_MODULE(ActorCritic);

// log N(actions; mean, diag(exp(log_std))^2), summed over the outputs where mask is 1: [B].
torch::Tensor gaussian_log_prob(const torch::Tensor& mean, const torch::Tensor& log_std,
                                const torch::Tensor& actions, const torch::Tensor& mask);

// The paper's objective (section 6): L = E[min(r A, clip(r, 1 - eps, 1 + eps) A)] (to maximise).
torch::Tensor clipped_surrogate(const torch::Tensor& ratio, const torch::Tensor& advantages, double clip);

struct LossTerms {
  torch::Tensor total;       // minimised: -L_clip + value_coef * L_V - entropy_coef * H
  torch::Tensor surrogate;   // L_clip
  torch::Tensor value_loss;  // L_V = 0.5 * mean((V(s) - R)^2)
  torch::Tensor entropy;     // H of the Gaussian over the active outputs
  torch::Tensor approx_kl;   // mean(logp_old - logp), for logs
};

// The PPO loss of one minibatch. advantages are used as given (normalise them before).
LossTerms ppo_loss(ActorCritic& net, const torch::Tensor& obs, const torch::Tensor& actions,
                   const torch::Tensor& logp_old, const torch::Tensor& advantages, const torch::Tensor& returns,
                   const torch::Tensor& mask, const PpoParams& p);

// The policy's mean as the agent's MLP: the torch weights copied, with the given scaling.
policy::Mlp to_agent_mlp(const ActorCritic& net, const policy::MlpScaling& scaling);

// ---- Environments ----------------------------------------------------------------------------

struct StepResult {
  double reward = 0.0;
  StepEnd end = StepEnd::Continue;
  double forward_m = 0.0;  // ground distance along the heading this step (0 where meaningless)
};

// One environment the trainer steps. The policy runs inside it (the agent's Mlp), so that what
// is trained is what the agent runs.
class Environment {
 public:
  virtual ~Environment() = default;
  // Replaces the policy network (after every update).
  virtual void set_policy(const policy::Mlp& net) = 0;
  // Starts a new episode; everything random in it derives from `seed`.
  virtual void reset(std::uint64_t seed) = 0;
  // Starts an episode of an evaluation: the episode itself, without what reset() may add to widen
  // the training's starts (StabilityEnvParams::warm_up_max_s).
  virtual void reset_for_evaluation(std::uint64_t seed) { reset(seed); }
  // One step: the policy acts on the current state with `exploration` added to its (scaled)
  // action; writes the raw observation it saw and the scaled action taken.
  virtual StepResult step(const Eigen::VectorXd& exploration, Eigen::Ref<Eigen::VectorXd> observation,
                          Eigen::Ref<Eigen::VectorXd> action) = 0;
  virtual double step_duration_s() const = 0;
};

using EnvironmentFactory = std::function<std::unique_ptr<Environment>(std::size_t index)>;

// One episode of the policy without exploration (its mean action, what the agent runs) from
// `seed`: to its end (Terminal), or to cap_s, stepping on past the environment's own cap
// (Truncated); cap_s 0 stops at the environment's own cap. The trainer's evaluations and
// strider-train --evaluate both play theirs so.
struct EpisodeFigures {
  double ret = 0.0;
  double length_s = 0.0;
  double speed_m_s = 0.0;  // forward distance / length
  bool terminal = false;   // ended by the environment (fell), not by a cap
};
EpisodeFigures play_episode(Environment& env, std::uint64_t seed, double cap_s, std::size_t observation_size,
                            std::size_t action_size);

// ---- The run ---------------------------------------------------------------------------------

struct ActionSpec {
  Eigen::VectorXd scale;  // scaled action = scale * raw; 0: inactive output
};

// One row of the learning curve (one update). Episode figures over the last 100 episodes that
// ended (fell or reached the cap).
struct CurveRow {
  int update = 0;
  long long steps = 0;       // environment steps so far
  double wall_s = 0.0;       // run time so far (this process and the ones before a resume)
  double steps_per_s = 0.0;  // of this update (rollout + update)
  int episodes = 0;          // episodes ended so far
  double mean_return = 0.0;
  double mean_length_s = 0.0;
  double mean_speed_m_s = 0.0;  // forward distance / length
  double surrogate = 0.0;       // last epoch's mean
  double value_loss = 0.0;
  double approx_kl = 0.0;
  double mean_std = 0.0;        // mean sigma over the active outputs (raw units)
  // The deterministic policy's evaluation after this update (NaN where there was none).
  double eval_return = std::numeric_limits<double>::quiet_NaN();
  double eval_length_s = std::numeric_limits<double>::quiet_NaN();
  double eval_speed_m_s = std::numeric_limits<double>::quiet_NaN();
  bool evaluated() const { return !std::isnan(eval_return); }
};

// The seed of evaluation episode k of a run (distinct from every training episode's).
std::uint64_t evaluation_seed(int run_seed, int episode);

// Running mean and variance (Chan et al.'s parallel update) of the observations.
struct RunningStats {
  double count = 0.0;
  Eigen::VectorXd mean;
  Eigen::VectorXd m2;  // sum of squared deviations
  void add(const Eigen::MatrixXd& samples);  // one sample per column
  // A batch given by its count, mean and sum of squared deviations.
  void add_moments(double n, const Eigen::VectorXd& batch_mean, const Eigen::VectorXd& batch_m2);
  Eigen::VectorXd stddev() const;            // sqrt(var + 1e-8); 1 before any sample
};

// The processes that share one run (ranks/ranks.hpp): this one's rank, their number and the
// element-wise sum over all of them (empty: a single process).
struct RankGroup {
  int rank = 0;
  int size = 1;
  std::function<void(std::span<double>)> sum{};
};

class PpoTrainer {
 public:
  // Throws std::invalid_argument for inconsistent settings (naming them).
  PpoTrainer(const TrainConfig& config, std::size_t observation_size, ActionSpec spec, EnvironmentFactory factory,
             RankGroup ranks = {});
  ~PpoTrainer();
  PpoTrainer(const PpoTrainer&) = delete;
  PpoTrainer& operator=(const PpoTrainer&) = delete;

  bool finished() const { return steps_ >= config_.run.total_steps; }
  // One rollout and one update; appends a curve row and returns it.
  const CurveRow& update();
  int updates() const { return updates_; }
  long long steps() const { return steps_; }
  bool at_checkpoint() const { return updates_ % config_.run.checkpoint_every_updates == 0; }
  const std::vector<CurveRow>& curve() const { return curve_; }
  // The last update was evaluated and its mean return passes every earlier evaluation's.
  bool best_so_far() const;

  // The deterministic policy (mean action) as the agent runs it.
  policy::Mlp agent_policy() const;
  ActorCritic& network() { return net_; }

  // Checkpoint files in dir: network.pt, optimizer.pt, state.txt. Only at a checkpoint
  // boundary (at_checkpoint()); load_checkpoint restores a trainer built with the same config.
  void save_checkpoint(const std::filesystem::path& dir) const;
  void load_checkpoint(const std::filesystem::path& dir);
  // A new run that starts from another run's network and observation statistics (stage 2 from
  // stage 1: its COM-height output joins in); counters, curve and optimiser start afresh.
  void start_from_checkpoint(const std::filesystem::path& dir);
  // The Gaussian log std that output starts a new run with (before its first update; throws
  // after it, or for an output the network does not have). Stage 2 sets the COM-height output's
  // here: stage 1 never trained it.
  void set_initial_log_std(std::size_t output, double log_std);

 private:
  struct Env;
  void restart_environments();
  policy::MlpScaling scaling() const;
  void distribute_policy();
  void rollout();
  void evaluate(CurveRow& row);
  void learn(CurveRow& row);
  void average_gradients();
  void take_in_observations();
  void check_ranks_agree() const;
  void sum_over_ranks(std::span<double> values) const;

  TrainConfig config_;
  std::size_t obs_size_;
  std::size_t act_size_;
  ActionSpec spec_;
  EnvironmentFactory factory_;
  ActorCritic net_;
  std::unique_ptr<torch::optim::Adam> optimizer_;
  torch::Tensor mask_;
  RankGroup ranks_;
  std::vector<double> gradient_buffer_;
  std::vector<std::unique_ptr<Env>> envs_;
  std::size_t horizon_ = 0;  // steps per environment per update
  RunningStats stats_;
  std::mt19937_64 shuffle_rng_;
  int updates_ = 0;
  long long steps_ = 0;
  int episodes_ = 0;
  double wall_before_s_ = 0.0;
  std::vector<double> recent_return_, recent_length_s_, recent_speed_;  // last 100, oldest first
  std::vector<CurveRow> curve_;
  std::chrono::steady_clock::time_point start_;
};

// The curve as CSV (header + one line per row).
std::string curve_csv(const std::vector<CurveRow>& curve);

}  // namespace strider::train
