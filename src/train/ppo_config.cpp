#include "strider/train/ppo_config.hpp"

namespace strider::train {

void declare_params(params::Block& root, TrainConfig& c) {
  using params::Bool;
  using params::Int;
  using params::Real;
  params::Block ppo = root.block("ppo", "PPO with the clipped surrogate objective (paper, section 6).");
  PpoParams& p = c.ppo;
  ppo.integer("hidden_layers", p.hidden_layers,
              {.def = 2, .min = 1, .max = 8, .doc = "Hidden layers of the policy and of the value network."});
  ppo.integer("hidden_width", p.hidden_width,
              {.def = 64, .min = 1, .max = 1024, .doc = "Units per hidden layer (tanh)."});
  ppo.real("init_log_std", p.init_log_std,
           {.def = -1.0, .min = -5.0, .max = 1.0,
            .doc = "Initial log standard deviation of the Gaussian (state independent, raw output units)."});
  ppo.real("learning_rate", p.learning_rate,
           {.def = 2.5e-4, .min = 1e-7, .max = 1e-1, .doc = "Adam step size, constant over the run."});
  ppo.real("adam_epsilon", p.adam_epsilon, {.def = 1e-5, .min = 1e-12, .max = 1e-2, .doc = "Adam's epsilon."});
  ppo.integer("epochs", p.epochs, {.def = 10, .min = 1, .max = 100, .doc = "Optimisation epochs per update."});
  ppo.integer("minibatch_size", p.minibatch_size,
              {.def = 64, .min = 1, .max = 1 << 20, .doc = "Samples per Adam step."});
  ppo.integer("steps_per_update", p.steps_per_update,
              {.def = 4096, .min = 8, .max = 1 << 24,
               .doc = "Environment steps per update, over all environments (a multiple of run.environments)."});
  ppo.real("gamma", p.gamma, {.def = 0.99, .min = 0.0, .max = 1.0, .doc = "Discount factor (GAE)."});
  ppo.real("gae_lambda", p.gae_lambda, {.def = 0.95, .min = 0.0, .max = 1.0, .doc = "GAE lambda."});
  ppo.real("clip", p.clip, {.def = 0.2, .min = 0.01, .max = 1.0, .doc = "Clipping of the probability ratio."});
  ppo.real("entropy_coef", p.entropy_coef,
           {.def = 0.0, .min = 0.0, .max = 1.0, .doc = "Entropy bonus weight (the paper uses none)."});
  ppo.real("value_coef", p.value_coef,
           {.def = 0.5, .min = 0.0, .max = 10.0, .doc = "Weight of the value loss in the joint loss."});
  ppo.real("max_grad_norm", p.max_grad_norm,
           {.def = 0.5, .min = 1e-3, .max = 1e6, .doc = "Global gradient norm clip before each Adam step."});
  ppo.boolean("normalize_advantages", p.normalize_advantages,
              {.def = true, .doc = "Standardise the advantages of each minibatch."});
  ppo.real("observation_clip", p.observation_clip,
           {.def = 10.0, .min = 0.1, .max = 1e6, .doc = "Normalised observations are clipped to +-this."});
  ppo.real("target_kl", p.target_kl,
           {.def = 0.0, .min = 0.0, .max = 10.0,
            .doc = "0: every epoch runs (the paper). > 0: an update ends after the epoch whose mean approximate KL "
                   "divergence passes 1.5 x this."});

  params::Block run = root.block("run", "Budget, parallelism and checkpoints.");
  RunParams& r = c.run;
  run.integer("seed", r.seed, {.def = 1, .min = 0, .max = 2'000'000'000, .doc = "Seed of the whole run."});
  run.integer("total_steps", r.total_steps,
              {.def = 1'000'000, .min = 1, .max = 2'000'000'000, .doc = "Environment steps of the run."});
  run.integer("environments", r.environments,
              {.def = 8, .min = 1, .max = 1024, .doc = "Environments stepped in parallel."});
  run.integer("threads", r.threads, {.def = 2, .min = 1, .max = 256, .doc = "Rollout threads."});
  run.integer("checkpoint_every_updates", r.checkpoint_every_updates,
              {.def = 10, .min = 1, .max = 1'000'000,
               .doc = "Updates between checkpoints; every environment starts a new episode after each."});
  run.integer("evaluate_every_updates", r.evaluate_every_updates,
              {.def = 0, .min = 0, .max = 1'000'000,
               .doc = "Updates between evaluations of the deterministic policy (0: none; a multiple of "
                      "checkpoint_every_updates). The best one is kept (strider-train: OUT/best)."});
  run.integer("evaluate_episodes", r.evaluate_episodes,
              {.def = 16, .min = 1, .max = 100'000, .doc = "Episodes of an evaluation, on the same seeds each time."});
  run.real("evaluate_cap_s", r.evaluate_cap_s,
           {.unit = params::kSeconds, .def = 0.0, .min = 0.0, .max = 1e5,
            .doc = "Time cap of an evaluation episode (0: the environment's own, stability.episode_cap_s)."});

  params::Block env = root.block(
      "stability", "The environment on the embedded simulator: the stability course (section 8.3) and random commands.");
  StabilityEnvParams& e = c.stability;
  env.choice("stage", e.stage, {{"arms", TrainStage::Arms}, {"arms_com_height", TrainStage::ArmsComHeight}},
             TrainStage::Arms, "Stage 1: the 8 arm residuals; stage 2: arms and the COM height.");
  env.real("arm_residual_scale_rad", e.arm_residual_scale_rad,
           {.unit = params::kRadians, .def = 0.1, .min = 0.0, .max = 2.0,
            .doc = "Arm residual per unit of network output."});
  env.real("com_height_scale_m", e.com_height_scale_m,
           {.unit = params::kMeters, .def = 0.01, .min = 0.0, .max = 0.1,
            .doc = "COM height offset per unit of network output (stage 2)."});
  env.real("com_height_init_log_std", e.com_height_init_log_std,
           {.def = -1.0, .min = -10.0, .max = 2.0,
            .doc = "Stage 2: the Gaussian log std (raw output units) the COM-height output starts with, "
                   "also when started from stage 1, which leaves that output untrained."});
  env.real("warm_up_max_s", e.warm_up_max_s,
           {.unit = params::kSeconds, .def = 0.0, .min = 0.0, .max = 600.0,
            .doc = "Training episodes start after the robot has walked the course for a time drawn uniformly from [0, this] "
                   "with the policy's mean action (not counted as steps; 0: from the start, as evaluations always do)."});
  env.real("command_fraction", e.command_fraction,
           {.def = 0.0, .min = 0.0, .max = 1.0,
            .doc = "Share of episodes steered by random command sequences (forward and back, sideways, turns to 90 deg/s, "
                   "stops; 2-5 s each, as the command-tracking scenario draws them) instead of the stability course."});
  env.real("corner_fraction", e.corner_fraction,
           {.def = 0.0, .min = 0.0, .max = 1.0,
            .doc = "Of the command episodes, the share whose commands jump between the range's corners (VX, VY each -1, 0 "
                   "or 1, turn -90, 0 or 90 deg/s, stops; as the command-changes scenario draws them)."});
  env.boolean("wire_perception", e.wire_perception,
              {.def = false, .doc = "The perception as a server sends it: its wire text (two decimals) decoded again."});
  env.boolean("noise", e.noise, {.def = false, .doc = "The server's beam and vision noise."});
  env.real("push_rate_per_s", e.push_rate_per_s,
           {.def = 0.0, .min = 0.0, .max = 10.0,
            .doc = "Mean rate of pushes of the torso during an episode (a Poisson process, evaluations alike; 0: none)."});
  env.real("push_max_n_s", e.push_max_n_s,
           {.def = 0.0, .min = 0.0, .max = 20.0,
            .doc = "A push's horizontal impulse is drawn uniformly from [0, this] N s, its direction uniformly."});
  env.real("turn_error_weight", e.turn_error_weight,
           {.def = 0.0, .min = 0.0, .max = 100.0,
            .doc = "Reward term for turning as commanded: minus this x |yaw rate - commanded yaw rate| (rad/s) x 0.02 s "
                   "per cycle, the yaw rate measured over the last two step periods (0: eq. (11) alone)."});
  env.real("episode_cap_s", e.episode_cap_s,
           {.unit = params::kSeconds, .def = 30.0, .min = 0.1, .max = 1e5, .doc = "Episode time cap."});
  env.integer("robot_type", e.robot_type, {.def = 0, .min = 0, .max = 4, .doc = "NAO robot type."});
  env.boolean("walk_emergency", e.walk_emergency,
              {.def = true,
               .doc = "The walk's Emergency state in the episodes: true, an episode also ends where the walk enters it; false, the trigger is off and only the fall (or the cap) ends an episode."});
}

TrainConfig load_train_config(const std::filesystem::path& file) { return params::load<TrainConfig>(file); }

}  // namespace strider::train
