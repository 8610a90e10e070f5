# The walk without the LQG's corrections, tuned a second time on what a player asks of it, for
# robot types 0 and 4 (docs/walk_tracking.md, "A second round on the courses: the speed walk"):
# the GA of params/optimize/walk_open_loop_speed.yaml from the open-loop walk
# (params/walk_ga_open_loop.yaml), 1122 candidates x 3 repeats, seed 13, 21 min on 2 threads;
# fitness = the steered command course (its straight speed weighted 2) and then 60 s of the
# stability course (its path speed weighted 2), on the wire perception, walk.lqg.enabled false:
#   strider-optimize --config params/optimize/walk_open_loop_speed.yaml --out runs/optimize/open-loop-speed
# Against the open-loop walk it steps 0.122 m instead of 0.107 m at the same timing, lifts the
# swing foot 4.2 cm instead of 3.5, carries the COM 9 mm higher and the torso 2.2 deg forward,
# and swings the arms 18 deg instead of 6.6. params/walk.yaml is this walk, value for value (a
# test keeps them so).
walk:
  model: two_mass
  step_timing: whole_cycles   # the period in whole 20 ms cycles: 0.12 s, six cycles (docs/walk_tracking.md, "The step period in whole cycles")
  single_support_s: 0.11094043366770391
  double_support_s: 0.009062060938945283
  footstep:
    nominal_foot_distance_m: 0.09973461947745929
    max_step_length_m: 0.12189877875672223   # the tuned step: VX = 1 of the steering
    max_backward_step_length_m: 0.05   # VX = -1; 0.0826 m back fell in 3 of 3 minutes
    max_step_width_m: 0.05
    max_step_angle_deg: 28.0   # 20 when tuned; 28 turns 90 deg/s (walk_machine.heading closes the loop)
    turn_shortening_angle_deg: 53.72403960928779  # step length x (1 - |alpha| / this); 48.6 in the open-loop walk, 42.2 course-tuned
    min_foot_distance_m: 0.08
    max_foot_distance_m: 0.2
    sole_clearance_m: 0.02   # 0.01 when first tuned: turning steps only; with 0.01 the feet met while turning
    forward_speed_curve_m_s: [-0.372, -0.286, -0.207, -0.117, -0.027, 0.209, 0.437, 0.696, 0.809]   # measured: the speed with the step held at -1, -3/4, ..., 1 of the largest (strider-sim through the agent, 30 s, type 0; type 4 within 0.01 m/s)
    sideways_speed_curve_m_s: [0.040, 0.091, 0.139, 0.183]   # measured: the speed at 1/4, 1/2, 3/4, 1 of the widest step (strider-sim through the agent, 30 s, type 0)
    speed_envelope_turn_deg_s: [60, 90]   # full speed up to 60 deg/s of turn, half from 90 (the walk's range)
  swing:
    height_m: 0.04172944617753563
    ramp_fraction: 0.5   # the paper's cubic spline
  com:
    height_m: 0.25897277294425913
    amplitude_m: -0.0035145191547457984
    phase_deg: 0.0
  torso:
    inclination_deg: 2.2101843975026143
    amplitude_deg: -0.6063991507910117
    phase_deg: 90.0
    sway_amplitude_deg: 0.24294897356964584
    sway_phase_deg: 90.0
  arms:
    offset_deg: 0.0
    amplitude_deg: 17.961719183170825
    phase_deg: 0.0
  command:
    step_length_m: 0.12189877875672223
    step_width_m: 0.0     # -0.0294 when tuned: a trim against drift, now the heading tracker's
    step_angle_deg: 0.0   # -0.88 when tuned: likewise
  lqg:
    enabled: false   # open loop: the walk was tuned so; with the LQG it falls more (docs/walk_tracking.md)
    state_weight: [1.0, 0.1, 1.0, 0.1]
    integral_weight: [1.0, 1.0]
    input_weight: [1.0, 1e-04]
    process_noise_variance: [1e-06, 0.0001, 1e-06, 0.0001]
    measurement_noise_variance: [1e-06, 0.0001, 1e-06, 0.0001]
