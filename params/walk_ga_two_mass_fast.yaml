# The GA-tuned two-mass walk (params/walk_ga_two_mass.yaml) with a longer step: 0.09 m instead of
# the tuned 0.0826 m, every other value the same. Its commanded speed is 0.09 m per 0.1067 s step,
# 0.844 m/s (the tuned walk's 0.775 m/s). The walk alone falls sooner on it and reaches less of its
# command; it is the walk the faster residual policies are trained on (params/train/ppo_fast.yaml).
walk:
  model: two_mass
  step_timing: as_given   # T_ss and T_ds as written (whole_cycles: the period in whole 20 ms cycles)
  single_support_s: 0.10666196219193735
  double_support_s: 0.0
  footstep:
    nominal_foot_distance_m: 0.1
    max_step_length_m: 0.09   # VX = 1 of the steering
    max_backward_step_length_m: 0.05   # VX = -1; 0.0826 m back fell in 3 of 3 minutes
    max_step_width_m: 0.05
    max_step_angle_deg: 28.0   # 20 when tuned; 28 turns 90 deg/s (walk_machine.heading closes the loop)
    turn_shortening_angle_deg: 32.0  # step length x (1 - |alpha| / this): 60 deg/s at 0.35 m/s, no fall (docs/walk_tracking.md)
    min_foot_distance_m: 0.08
    max_foot_distance_m: 0.2
    sole_clearance_m: 0.02   # 0.01 when tuned: turning steps only; with 0.01 the feet met while turning
    forward_speed_curve_m_s: [-1, -0.75, -0.5, -0.25, 0, 0.25, 0.5, 0.75, 1]   # in proportion to the step: not measured (held, some steps of this walk fall or slow down)
    sideways_speed_curve_m_s: [0.25, 0.5, 0.75, 1]   # in proportion to the step: not measured
    speed_envelope_turn_deg_s: [60, 90]   # full speed up to 60 deg/s of turn, half from 90 (the walk's range)
  swing:
    height_m: 0.030770951815108652
    ramp_fraction: 0.5   # the paper's cubic spline
  com:
    height_m: 0.24
    amplitude_m: 0.00054692943361857142
    phase_deg: 0.0
  torso:
    inclination_deg: 0.97698868890524526
    amplitude_deg: -1.0998886901537444
    phase_deg: 90.0
    sway_amplitude_deg: 0.0
    sway_phase_deg: 90.0
  arms:
    offset_deg: 0.0
    amplitude_deg: 0.0
    phase_deg: 0.0
  command:
    step_length_m: 0.09
    step_width_m: 0.0     # -0.0294 when tuned: a trim against drift, now the heading tracker's
    step_angle_deg: 0.0   # -0.88 when tuned: likewise
  lqg:
    enabled: true   # the LQG corrects the planned COM and lean (tuned so)
    state_weight: [1.0, 0.1, 1.0, 0.1]
    integral_weight: [1.0, 1.0]
    input_weight: [1.0, 1e-04]
    process_noise_variance: [1e-06, 0.0001, 1e-06, 0.0001]
    measurement_noise_variance: [1e-06, 0.0001, 1e-06, 0.0001]
