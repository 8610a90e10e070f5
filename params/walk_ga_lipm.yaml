# The walk tuned by the GA for robot type 0, LIPM (eq. 2) (issue: tuning the walk; paper, section 8.2 and Table 4).
# Produced by:
#   strider-optimize --config params/optimize/walk_max_speed.yaml --generations 30 --model lipm --out runs/optimize/ga-lipm
# fitness eq. (10) = -5.381 after 1142 evaluations (3 repeats each), seed 1, before the walk's gentle start-up (walk_machine.startup_s);
# with it: max-speed scenario 0.527 m/s to the line (4.4 m lateral deviation), eq. (10) over its 10 s walk -2.96.
# Use: strider-scenario max-speed --params params/walk_ga_lipm.yaml (with params/walk_machine.yaml).
walk:
  model: lipm
  step_timing: as_given   # T_ss and T_ds as written (whole_cycles: the period in whole 20 ms cycles)
  single_support_s: 0.12430232188184692
  double_support_s: 0.0
  footstep:
    nominal_foot_distance_m: 0.1
    max_step_length_m: 0.1
    max_backward_step_length_m: 0.1
    max_step_width_m: 0.05
    max_step_angle_deg: 20.0
    turn_shortening_angle_deg: 0.0   # step length x (1 - |alpha| / this); 0: never
    min_foot_distance_m: 0.08
    max_foot_distance_m: 0.2
    sole_clearance_m: 0.02   # 0.01 when tuned: turning steps only; with 0.01 the feet met while turning
    forward_speed_curve_m_s: [-1, -0.75, -0.5, -0.25, 0, 0.25, 0.5, 0.75, 1]   # in proportion to the step: not measured (held, some steps of this walk fall or slow down)
    sideways_speed_curve_m_s: [0.25, 0.5, 0.75, 1]   # in proportion to the step: not measured
    speed_envelope_turn_deg_s: [60, 90]   # full speed up to 60 deg/s of turn, half from 90 (the walk's range)
  swing:
    height_m: 0.025836515198830456
    ramp_fraction: 0.5   # the paper's cubic spline
  com:
    height_m: 0.24
    amplitude_m: 0.0011688018091532209
    phase_deg: 0.0
  torso:
    inclination_deg: 2.1930349031763017
    amplitude_deg: -3.0256576296648996
    phase_deg: 90.0
    sway_amplitude_deg: 0.0
    sway_phase_deg: 90.0
  arms:
    offset_deg: 0.0
    amplitude_deg: 0.0
    phase_deg: 0.0
  command:
    step_length_m: 0.085790791451747603
    step_width_m: -0.0027865219702774774
    step_angle_deg: -0.090367974789947805
  lqg:
    enabled: true   # the LQG corrects the planned COM and lean (tuned so)
    state_weight: [1.0, 0.1, 1.0, 0.1]
    integral_weight: [1.0, 1.0]
    input_weight: [1.0, 1e-04]
    process_noise_variance: [1e-06, 0.0001, 1e-06, 0.0001]
    measurement_noise_variance: [1e-06, 0.0001, 1e-06, 0.0001]
