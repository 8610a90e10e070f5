# strider-train: PPO on the stability scenario, stage 2 on the faster walk (params/walk_ga_two_mass_fast.yaml):
# arms and COM height, from stage 1's best/ (params/train/ppo_fast.yaml; scripts/train.sh --fast).
# Every value as in ppo_stage2.yaml but walk_emergency (episodes end at a fall or a freeze only, as
# in ppo_fast.yaml) and evaluate_cap_s (60 s). Measured: 0.49M steps in 204 s on 2 cores; the best
# evaluation (best/) is the last, at update 120 (24.30 s on its 24 episodes). 100 episodes of
# strider-scenario stability --params params/walk_ga_two_mass_fast.yaml --no-emergency
# --stability-cap-s 3600 (seed 1): the walk alone 9.96 +- 10.07 s, 0.509 m/s; best/ 23.53 +- 13.49
# s, 0.643 +- 0.030 m/s (+136.2 %, +26.5 %).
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
  target_kl: 0.01           # 0: every epoch runs (the paper); > 0: an update stops once the KL passes 1.5 x this
run:
  seed: 1
  total_steps: 491520      # 12 checkpoint intervals of 10 updates x 4096 steps
  environments: 8
  threads: 2
  checkpoint_every_updates: 10
  evaluate_every_updates: 20   # the mean action's evaluation; the best is kept in OUT/best (scripts/train.sh ships it)
  evaluate_episodes: 24
  evaluate_cap_s: 60.0
stability:
  stage: arms_com_height    # arms (stage 1) | arms_com_height (stage 2)
  arm_residual_scale_rad: 0.2
  com_height_scale_m: 0.01
  episode_cap_s: 30.0
  robot_type: 0
  walk_emergency: false     # episodes end at a fall or a freeze only (the paper); true: also where the walk enters Emergency
  command_fraction: 0.0      # the stability course alone (as this walk's policies were trained)
  corner_fraction: 0.0        # ... of those, the share jumping between the range's corners (the command-changes scenario's)
  wire_perception: false
  noise: false
  push_rate_per_s: 0.0       # pushes of the torso per second of episode (0: none)
  push_max_n_s: 0.0          # ... each up to this impulse, from any direction
  turn_error_weight: 0.0     # reward: minus this x |yaw rate over two steps - commanded| x 0.02 s (0: eq. (11) alone)
  warm_up_max_s: 0.0        # training episodes start after up to this long on the course (0: at the start)
  com_height_init_log_std: -2.0  # the COM output's exploration at the start (stage 1 left it at -1)
