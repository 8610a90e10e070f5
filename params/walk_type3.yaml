# The walk of robot type 3 (longer legs, wider hips), tuned for it without the LQG's corrections
# (docs/walk_tracking.md, "Robot types 1-3 on walks of their own"): the GA of
# params/optimize/walk_open_loop_speed.yaml from the speed walk (params/walk_ga_speed.yaml),
# 842 candidates x 3 repeats (30 generations), seed 31, on robot type 3:
#   strider-optimize --config params/optimize/walk_open_loop_speed.yaml --start params/walk_ga_speed.yaml \
#     --robot-type 3 --generations 30 --seed 31 --out runs/optimize/type3-speed
# Against the speed walk it takes longer steps (0.130 m) more slowly (0.122 s of single support),
# lifts the swing foot 5 cm and carries the COM 1 cm higher. Before it type 3 walked the GA's
# eq. (10) walk (params/walk_ga_two_mass.yaml, with the LQG): on rcssserver3d 0.510 m/s on the
# stability course, this walk 0.675 m/s with no fall in 30 episodes. strider-agent and
# strider-scenario pick it for type 3 (walk::walk_file_for_type).
walk:
  model: two_mass
  step_timing: as_given   # T_ss and T_ds as written (whole_cycles: the period in whole 20 ms cycles)
  single_support_s: 0.12251249055654681
  double_support_s: 0.010847815215395264
  footstep:
    nominal_foot_distance_m: 0.099859772171757538
    max_step_length_m: 0.13028013319202347
    max_backward_step_length_m: 0.05
    max_step_width_m: 0.05
    max_step_angle_deg: 28.0
    turn_shortening_angle_deg: 53.18684910732
    min_foot_distance_m: 0.08
    max_foot_distance_m: 0.2
    sole_clearance_m: 0.02
    forward_speed_curve_m_s: [-0.337, -0.265, -0.186, -0.100, -0.013, 0.218, 0.445, 0.679, 0.747]   # measured: the speed with the step held at -1, -3/4, ..., 1 of the largest (strider-sim through the agent, 30 s, type 3)
    sideways_speed_curve_m_s: [0.041, 0.087, 0.129, 0.176]   # measured: the speed at 1/4, 1/2, 3/4, 1 of the widest step (strider-sim through the agent, 30 s, type 3)
    speed_envelope_turn_deg_s: [60, 90]   # full speed up to 60 deg/s of turn, half from 90 (the walk's range)
  swing:
    height_m: 0.0498565118460704
    ramp_fraction: 0.5   # the paper's cubic spline
  com:
    height_m: 0.26951732369341586
    amplitude_m: -0.0028316352849428218
    phase_deg: 0.0
  torso:
    inclination_deg: 0.78686170119363952
    amplitude_deg: -1.2750109344352507
    phase_deg: 90.0
    sway_amplitude_deg: 1.1726889522278221
    sway_phase_deg: 90.0
  arms:
    offset_deg: 0.0
    amplitude_deg: 20
    phase_deg: 0.0
  command:
    step_length_m: 0.13028013319202347
    step_width_m: 0.0
    step_angle_deg: 0.0
  lqg:
    enabled: false
    state_weight: [1.0, 0.1, 1.0, 0.1]
    integral_weight: [1.0, 1.0]
    input_weight: [1.0, 1e-04]
    process_noise_variance: [1e-06, 0.0001, 1e-06, 0.0001]
    measurement_noise_variance: [1e-06, 0.0001, 1e-06, 0.0001]
