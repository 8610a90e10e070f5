# The walk without the LQG's corrections, tuned on what a player asks of it, for robot type 0
# (docs/walk_tracking.md, "The LQG's corrections cost speed"): the GA of
# params/optimize/walk_open_loop_course.yaml, 1122 candidates x 3 repeats, seed 12, 36 min on 2
# threads; fitness = the steered command course and then 60 s of the stability course (its path
# speed weighted 2), on the wire perception, walk.lqg.enabled false:
#   strider-optimize --config params/optimize/walk_open_loop_course.yaml --out runs/optimize/open-loop-course
# Its start was the best of a first run of the same fitness with the LQG on; against the
# course-tuned walk before it (params/walk_ga_course.yaml) it steps 0.107 m instead of 0.084 m,
# every 0.111 s with 9 ms of double support, the COM 1 cm higher. It was the default walk until
# the second round, params/walk_ga_speed.yaml.
walk:
  model: two_mass
  step_timing: as_given   # T_ss and T_ds as written (whole_cycles: the period in whole 20 ms cycles)
  single_support_s: 0.11094043366770388
  double_support_s: 0.00906206093897978
  footstep:
    nominal_foot_distance_m: 0.10127119278336165
    max_step_length_m: 0.10708378343685473   # the tuned step: VX = 1 of the steering
    max_backward_step_length_m: 0.05   # VX = -1; 0.0826 m back fell in 3 of 3 minutes
    max_step_width_m: 0.05
    max_step_angle_deg: 28.0   # 20 when tuned; 28 turns 90 deg/s (walk_machine.heading closes the loop)
    turn_shortening_angle_deg: 48.582876612115385  # step length x (1 - |alpha| / this); 42.2 in the course-tuned walk, 32 before
    min_foot_distance_m: 0.08
    max_foot_distance_m: 0.2
    sole_clearance_m: 0.02   # 0.01 when first tuned: turning steps only; with 0.01 the feet met while turning
    forward_speed_curve_m_s: [-0.375, -0.286, -0.198, -0.105, -0.011, 0.190, 0.400, 0.621, 0.741]   # measured: the speed with the step held at -1, -3/4, ..., 1 of the largest (strider-sim through the agent, 30 s, type 0)
    sideways_speed_curve_m_s: [0.047, 0.093, 0.142, 0.190]   # measured: the speed at 1/4, 1/2, 3/4, 1 of the widest step (strider-sim through the agent, 30 s, type 0)
    speed_envelope_turn_deg_s: [60, 90]   # full speed up to 60 deg/s of turn, half from 90 (the walk's range)
  swing:
    height_m: 0.03505363445991933
    ramp_fraction: 0.5   # the paper's cubic spline
  com:
    height_m: 0.25017397764874066
    amplitude_m: -0.002602020966230363
    phase_deg: 0.0
  torso:
    inclination_deg: -0.13387118042684476
    amplitude_deg: -0.9805939424699928
    phase_deg: 90.0
    sway_amplitude_deg: 0.0
    sway_phase_deg: 90.0
  arms:
    offset_deg: 0.0
    amplitude_deg: 6.569205096690677
    phase_deg: 0.0
  command:
    step_length_m: 0.10708378343685473
    step_width_m: 0.0     # -0.0294 when tuned: a trim against drift, now the heading tracker's
    step_angle_deg: 0.0   # -0.88 when tuned: likewise
  lqg:
    enabled: false   # open loop: the walk was tuned so; with the LQG it falls more (docs/walk_tracking.md)
    state_weight: [1.0, 0.1, 1.0, 0.1]
    integral_weight: [1.0, 1.0]
    input_weight: [1.0, 1e-04]
    process_noise_variance: [1e-06, 0.0001, 1e-06, 0.0001]
    measurement_noise_variance: [1e-06, 0.0001, 1e-06, 0.0001]
