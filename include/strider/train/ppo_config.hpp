#pragma once
// The trainer's settings (params/train/ppo.yaml), declared once through the parameter schema
// (common/params.hpp). The defaults are the paper's (section 6): clipped surrogate with
// clip 0.2, no entropy bonus, 10 epochs over minibatches of 64 samples, Adam with a constant
// step size of 2.5e-4, 4096 steps per update, GAE with gamma 0.99 and lambda 0.95, an MLP with
// two hidden layers of 64 (tanh) for the policy and another for the value function.
//
// The file has three blocks:
//   ppo        the algorithm (network shape, optimiser, GAE, clipping)
//   run        seed, budget, environments and threads, checkpoint and evaluation intervals
//   stability  the environment on the embedded simulator: the stability course and random
//              command sequences (stage, action scales, episode cap, their mix, the perception)

#include <cstdint>
#include <filesystem>

#include "strider/common/params.hpp"

namespace strider::train {

struct PpoParams {
  int hidden_layers = 2;
  int hidden_width = 64;
  double init_log_std = -1.0;      // of the Gaussian, in the network's raw output units
  double learning_rate = 2.5e-4;   // Adam, constant
  double adam_epsilon = 1e-5;
  int epochs = 10;
  int minibatch_size = 64;
  int steps_per_update = 4096;     // over all environments
  double gamma = 0.99;
  double gae_lambda = 0.95;
  double clip = 0.2;
  double entropy_coef = 0.0;
  double value_coef = 0.5;
  double max_grad_norm = 0.5;
  bool normalize_advantages = true;
  double observation_clip = 10.0;  // normalised observations are clipped to +-this
  double target_kl = 0.0;          // > 0: an update stops after the epoch whose mean approx KL passes 1.5 x this
};

struct RunParams {
  int seed = 1;
  int total_steps = 1'000'000;     // environment steps of the whole run
  int environments = 8;
  int threads = 2;                 // rollout threads (environments are split over them)
  int checkpoint_every_updates = 10;  // environments restart their episodes at each checkpoint
  // The deterministic policy's evaluation during the run (PpoTrainer::update): every this many
  // updates (0: never; a multiple of checkpoint_every_updates), evaluate_episodes episodes of
  // the mean action on fixed seeds, each to evaluate_cap_s (0: to the environment's own cap).
  int evaluate_every_updates = 0;
  int evaluate_episodes = 16;
  double evaluate_cap_s = 0.0;
};

enum class TrainStage : std::uint8_t { Arms, ArmsComHeight };

struct StabilityEnvParams {
  TrainStage stage = TrainStage::Arms;
  double arm_residual_scale_rad = 0.1;   // residual = scale * network output
  double com_height_scale_m = 0.01;      // COM height offset = scale * network output (stage 2)
  double com_height_init_log_std = -1.0;  // stage 2: the COM output's exploration log std at the start
  double episode_cap_s = 30.0;
  int robot_type = 0;
  bool walk_emergency = true;  // false: the walk's Emergency trigger is off in the episodes
  double warm_up_max_s = 0.0;  // training episodes start after up to this long of the mean action
  // Share of episodes steered by random commands (scenario/random_steering.hpp) instead of the
  // stability course; which one an episode gets follows from its seed.
  double command_fraction = 0.0;
  // Of those steered episodes, this share draws the range's corner commands
  // (scenario::corner_steering_message) instead of commands from the whole range.
  double corner_fraction = 0.0;
  bool wire_perception = false;  // the perception decoded from the server's wire text (two decimals)
  bool noise = false;            // the server's beam and vision noise
  // Pushes of the torso while walking: at this mean rate (a Poisson process; 0: none), each a
  // horizontal impulse of a uniform size in [0, push_max_n_s] from a uniform direction.
  double push_rate_per_s = 0.0;
  double push_max_n_s = 0.0;
  // Reward term for turning as commanded: minus this x |yaw rate - commanded yaw rate| x 0.02 s
  // per cycle, the yaw rate over the last two step periods (0: eq. (11) alone).
  double turn_error_weight = 0.0;
};

struct TrainConfig {
  PpoParams ppo;
  RunParams run;
  StabilityEnvParams stability;
};

void declare_params(params::Block& root, TrainConfig& c);

// params::load<TrainConfig>(file): throws params::Error naming the file, key, value and range.
TrainConfig load_train_config(const std::filesystem::path& file);

}  // namespace strider::train
