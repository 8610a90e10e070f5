# strider-train: PPO on the stability course and random commands (paper, sections 6 and 8.3), stage 1: the arms.
# The ppo block holds the paper's settings but for target_kl. Measured when the estimator's
# attitude estimate still drifted over an episode (500 episodes of strider-scenario stability,
# seed 1, ending as in training, cap 60 s; the walk alone 8.49 s then):
# - with every epoch run the KL per update grew to 0.2 as the exploration std shrank to 0.09 and
#   the policy got worse after 0.8M steps (100 episodes: 14.9 s at 0.76M, 10.5 s at 1.56M);
# - at target_kl 0.05 the whole budget gave 29.98 s in one run and 15.25 s in a second, whose only
#   difference was the last observation of the episodes that end at an Emergency;
# - at 0.02 (this file) 31.29 s; the exploration std ended at 0.29 (0.16 at 0.05).
# The shipped policy (params/policy/stability_two_mass_arms.policy) is this file's best/ on the
# default walk (the speed walk, open loop), trained on the course and on random commands: its
# best evaluation at update 160 (0.66M of 0.82M steps); on the course-tuned walk it peaked at
# update 120, on the walk before at 0.66M of 2.46M; the runs and their results:
# docs/residual_policies.md.
# scripts/train.sh runs this stage on that walk (params/walk_ga_speed.yaml), then ppo_stage2.yaml from its best/.
# Schema and ranges: src/train/ppo_config.cpp.
ppo:
  hidden_layers: 2          # policy and value network: two hidden layers of 64 (tanh)
  hidden_width: 64
  init_log_std: -1.0        # Gaussian log std at the start (raw output units, state independent)
  learning_rate: 2.5e-4     # Adam, constant
  adam_epsilon: 1.0e-5
  epochs: 10
  minibatch_size: 64
  steps_per_update: 4096
  gamma: 0.99
  gae_lambda: 0.95
  clip: 0.2
  entropy_coef: 0.0         # no entropy bonus
  value_coef: 0.5
  max_grad_norm: 0.5
  normalize_advantages: true
  observation_clip: 10.0
  target_kl: 0.02           # 0: every epoch runs (the paper); > 0: an update stops once the KL passes 1.5 x this
run:
  seed: 1
  total_steps: 819200      # 20 checkpoint intervals of 10 updates x 4096 steps
  environments: 8
  threads: 2
  checkpoint_every_updates: 10
  evaluate_every_updates: 40   # the mean action's evaluation; the best is kept in OUT/best (scripts/train.sh ships it)
  evaluate_episodes: 24
  evaluate_cap_s: 60.0
stability:
  stage: arms               # arms (stage 1) | arms_com_height (stage 2)
  arm_residual_scale_rad: 0.2
  com_height_scale_m: 0.01
  episode_cap_s: 30.0
  robot_type: 0
  walk_emergency: true      # episodes also end where the walk enters Emergency (false: trigger off)
  command_fraction: 0.5      # half the episodes steered by random commands (the command-tracking scenario's), half the course
  corner_fraction: 0.0        # ... of those, the share jumping between the range's corners (the command-changes scenario's)
  wire_perception: true     # the perception as a server sends it (two decimals)
  noise: true               # the server's beam and vision noise
  push_rate_per_s: 0.0       # pushes of the torso per second of episode (0: none)
  push_max_n_s: 0.0          # ... each up to this impulse, from any direction
  turn_error_weight: 0.0     # reward: minus this x |yaw rate over two steps - commanded| x 0.02 s (0: eq. (11) alone)
  warm_up_max_s: 0.0        # training episodes start after up to this long on the course (0: at the start;
                            # 40 s for 0.98M steps on from best/ did no better, see README)
  com_height_init_log_std: -1.0  # stage 2 only (the COM output is off in stage 1 and keeps its start)
