# strider-train: PPO on the stability course and random commands (paper, sections 6 and 8.3), stage 2: arms and COM height,
# started from stage 1's network (strider-train --from STAGE1/best).
# The ppo block holds the paper's settings but for target_kl, and the COM step is 0.01 m per output
# unit. Stage 1 leaves the COM output at its starting log std of -1 (0.37 units, 3.7 mm per step),
# which halved the training episodes at once; stage 2 starts it at -2 (com_height_init_log_std;
# -3 did no better). Measured when the attitude estimate still drifted (500 episodes, seed 1,
# ending as in training, cap 60 s): from a stage 1 of 29.98 s, 2.46M steps gave 31.87 s at
# target_kl 0.01 (this file), 25.82 s at 0.02 and 22.69 s at 0.05; later evaluations of a run
# fell below its first ones, so the stage is short.
# The shipped policy (params/policy/stability_two_mass.policy) is this file's best/ from stage 1's
# best/ on the default walk (the speed walk): 0.25M steps, its best evaluation at update 40
# (0.16M steps), as on the course-tuned walk before (58 s on 2 cores); docs/residual_policies.md.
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
  total_steps: 245760      # 6 checkpoint intervals of 10 updates x 4096 steps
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
  walk_emergency: true      # episodes also end where the walk enters Emergency (false: trigger off)
  command_fraction: 0.5      # half the episodes steered by random commands (the command-tracking scenario's), half the course
  corner_fraction: 0.0        # ... of those, the share jumping between the range's corners (the command-changes scenario's)
  wire_perception: true     # the perception as a server sends it (two decimals)
  noise: true               # the server's beam and vision noise
  push_rate_per_s: 0.0       # pushes of the torso per second of episode (0: none)
  push_max_n_s: 0.0          # ... each up to this impulse, from any direction
  turn_error_weight: 0.0     # reward: minus this x |yaw rate over two steps - commanded| x 0.02 s (0: eq. (11) alone)
  warm_up_max_s: 0.0        # training episodes start after up to this long on the course (0: at the start)
  com_height_init_log_std: -2.0  # the COM output's exploration at the start (stage 1 left it at -1)
