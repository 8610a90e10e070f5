# strider-train: PPO on the stability scenario (paper, sections 6 and 8.3), stage 2: arms and COM height,
# started from stage 1's network (strider-train --from STAGE1/checkpoint).
# The ppo block holds the paper's settings but for target_kl, and the COM step is 0.01 m per output
# unit (measured over 100 stability episodes ending at the walk's Emergency, both at 0.01 m: with
# every epoch run the KL per update was 0.2-0.4 and 3M steps gave +7.8 % episode length over the
# walk alone; with target_kl 0.05 and 1M steps, +30 %). From the shipped 4.9M-step stage 1
# (+133 % over 500 such episodes), these 4.9M steps give +100 %: exploring the COM height cuts
# the training episodes from 13.4 s to 8.2 s at first, and that is not made up; on the paper's rule
# (the fall alone ends an episode) stage 2 is level with stage 1 (+169 % against +165 %).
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
  target_kl: 0.05           # 0: every epoch runs (the paper); > 0: an update stops once the KL passes 1.5 x this
run:
  seed: 1
  total_steps: 4915200     # 120 checkpoint intervals of 10 updates x 4096 steps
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
  com_height_init_log_std: -1.0  # the COM output's exploration at the start (stage 1 left it at -1)
