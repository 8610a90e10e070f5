# The walk tuned on what a player asks of it, for robot type 0 (docs/walk_tracking.md, "Tuning
# on the courses"): the GA of params/optimize/walk_stability_course.yaml from the eq. (10) walk
# (params/walk_ga_two_mass.yaml, closed loop), 702 candidates x 3 repeats, seed 1, 19 min on 2
# threads; fitness = the steered command course (turns, sideways, changes of command) and then
# 60 s of the stability course, on the wire perception:
#   strider-optimize --config params/optimize/walk_stability_course.yaml --out runs/optimize/stability-course
# It gave the turn shortening 42 deg instead of 32 (more speed while turning), arm swing and
# small changes elsewhere. It was the default walk until the open-loop walks.
walk:
  model: two_mass
  step_timing: as_given   # T_ss and T_ds as written (whole_cycles: the period in whole 20 ms cycles)
  single_support_s: 0.10666669139068988
  double_support_s: 0.0
  footstep:
    nominal_foot_distance_m: 0.1024974154676887
    max_step_length_m: 0.084040958691018922   # the tuned step: VX = 1 of the steering
    max_backward_step_length_m: 0.05   # VX = -1; 0.0826 m back fell in 3 of 3 minutes
    max_step_width_m: 0.05
    max_step_angle_deg: 28.0   # 20 when tuned; 28 turns 90 deg/s (walk_machine.heading closes the loop)
    turn_shortening_angle_deg: 42.193431779037354  # step length x (1 - |alpha| / this); 32 before the course tuning (docs/walk_tracking.md)
    min_foot_distance_m: 0.08
    max_foot_distance_m: 0.2
    sole_clearance_m: 0.02   # 0.01 when first tuned: turning steps only; with 0.01 the feet met while turning
    forward_speed_curve_m_s: [-1, -0.75, -0.5, -0.25, 0, 0.25, 0.5, 0.75, 1]   # in proportion to the step: not measured (held, some steps of this walk fall or slow down)
    sideways_speed_curve_m_s: [0.25, 0.5, 0.75, 1]   # in proportion to the step: not measured
    speed_envelope_turn_deg_s: [60, 90]   # full speed up to 60 deg/s of turn, half from 90 (the walk's range)
  swing:
    height_m: 0.029719067887524098
    ramp_fraction: 0.5   # the paper's cubic spline
  com:
    height_m: 0.24009351311610633
    amplitude_m: 0.00052513196451223253
    phase_deg: 0.0
  torso:
    inclination_deg: 0.63561912195183479
    amplitude_deg: -1.1501550813152097
    phase_deg: 90.0
    sway_amplitude_deg: 0.0
    sway_phase_deg: 90.0
  arms:
    offset_deg: 0.0
    amplitude_deg: 2.2711940654002887
    phase_deg: 0.0
  command:
    step_length_m: 0.084040958691018922
    step_width_m: 0.0     # -0.0294 when tuned: a trim against drift, now the heading tracker's
    step_angle_deg: 0.0   # -0.88 when tuned: likewise
  lqg:
    enabled: true   # the LQG corrects the planned COM and lean (tuned so)
    state_weight: [1.0, 0.1, 1.0, 0.1]
    integral_weight: [1.0, 1.0]
    input_weight: [1.0, 1e-04]
    process_noise_variance: [1e-06, 0.0001, 1e-06, 0.0001]
    measurement_noise_variance: [1e-06, 0.0001, 1e-06, 0.0001]
