# strider-train: PPO on the stability scenario (paper, sections 6 and 8.3), stage 2: arms and COM height,
# started from stage 1's network (strider-train --from STAGE1/checkpoint).
# The ppo block holds the paper's settings but for target_kl, and the COM step is 0.01 m per output
# unit (measured over 100 stability episodes ending at the walk's Emergency, both at 0.01 m: with
# every epoch run the KL per update was 0.2-0.4 and 3M steps gave +7.8 % episode length over the
# walk alone; with target_kl 0.05 and 1M steps, +30 %). Stage 1 leaves the COM output at its
# starting log std of -1 (0.37 units, 3.7 mm per step): from the 9.8M-step stage 1 (17.6 s training
# episodes at its end) that exploration cut the training episodes to 8-9 s at once, while the same
# network without exploration still lasted 27.3 s of stage 1's 28.9 s (100 episodes, seed 1).
# Started at -2 (1.4 mm) the first training episodes last 14-15 s, at -3 (0.5 mm) 17 s; both then
# drift to 11-14 s.
# On the 100 episodes (stage 1: 28.9 s; 37.2 s where only the fall ends an episode), stage 2 at
# -2 gave 16.6 s after 1M steps, 25.4 s / 33.5 s after 2.46M and 17.3 s / 30.1 s after 4.9M; at
# -3, 22.2 s, 23.0 / 33.2 s and 17.7 / 22.2 s. Stage 2 trailed stage 1 at every snapshot measured
# there; it runs 2.46M steps, the best of them.
# (Those snapshots ran at target_kl 0.05; the 2.46M-step policy shipped from them measures 21.68 s
# on the 100 episodes with strider-scenario today, not 25.4 s.) Its updates are bounded tighter
# than stage 1's (target_kl 0.01): over 500 episodes of strider-scenario stability (seed 1, ending
# as in training, cap 60 s) the 2.46M steps gave 31.87 s at 0.01, 25.82 s at 0.02 and 22.69 s at
# 0.05 (stage 1: 29.98 s); a smaller step size instead (learning_rate 1e-4 at 0.05) gave 21.05 s
# on the first 100 of them, where 0.05 gave 21.68 s and 0.02 23.91 s.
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
  total_steps: 2457600     # 60 checkpoint intervals of 10 updates x 4096 steps
  environments: 8
  threads: 2
  checkpoint_every_updates: 10
stability:
  stage: arms_com_height    # arms (stage 1) | arms_com_height (stage 2)
  arm_residual_scale_rad: 0.2
  com_height_scale_m: 0.01
  episode_cap_s: 30.0
  robot_type: 0
  walk_emergency: true      # episodes also end where the walk enters Emergency (false: trigger off)
  com_height_init_log_std: -2.0  # the COM output's exploration at the start (stage 1 left it at -1)
