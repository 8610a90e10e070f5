# The walk of robot type 2 (type 0's legs; its ankles pitch faster and roll slower), tuned for it
# without the LQG's corrections (docs/walk_tracking.md, "Robot types 1-3 on walks of their own"):
# the GA of params/optimize/walk_open_loop_speed.yaml, 842 candidates x 3 repeats (30
# generations), seed 21, on robot type 2, from its walk before with the LQG off (the base file
# the same: the course-tuned walk, params/walk_ga_course.yaml, at a 0.06 m step):
#   strider-optimize --config params/optimize/walk_open_loop_speed.yaml --params DIR \
#     --start DIR/walk.yaml --robot-type 2 --generations 30 --seed 21 --out runs/optimize/type2-speed
# (DIR: a copy of params/ whose walk.yaml is that start). It steps 0.077 m every 0.104 s and
# sways the torso 2 deg. On the speed walk type 2 falls in every stability course. On
# rcssserver3d its walk before fell twice in 30 stability courses at 0.388 m/s, this walk once at
# 0.523 m/s. strider-agent and strider-scenario pick it for type 2 (walk::walk_file_for_type).
walk:
  model: two_mass
  step_timing: as_given   # T_ss and T_ds as written (whole_cycles: the period in whole 20 ms cycles)
  single_support_s: 0.10358660026245536
  double_support_s: 0
  footstep:
    nominal_foot_distance_m: 0.094117384032835372
    max_step_length_m: 0.076696016194212638
    max_backward_step_length_m: 0.05
    max_step_width_m: 0.05
    max_step_angle_deg: 28.0
    turn_shortening_angle_deg: 46.95795498411406
    min_foot_distance_m: 0.08
    max_foot_distance_m: 0.2
    sole_clearance_m: 0.02
    forward_speed_curve_m_s: [-0.404, -0.324, -0.244, -0.149, -0.043, 0.115, 0.276, 0.445, 0.585]   # measured: the speed with the step held at -1, -3/4, ..., 1 of the largest (strider-sim through the agent, 30 s, type 2)
    sideways_speed_curve_m_s: [0.022, 0.071, 0.120, 0.170]   # measured: the speed at 1/4, 1/2, 3/4, 1 of the widest step (strider-sim through the agent, 30 s, type 2)
    speed_envelope_turn_deg_s: [60, 90]   # full speed up to 60 deg/s of turn, half from 90 (the walk's range)
  swing:
    height_m: 0.036745591262932142
    ramp_fraction: 0.5   # the paper's cubic spline
  com:
    height_m: 0.24044192342508436
    amplitude_m: 0.00066152569718355844
    phase_deg: 0.0
  torso:
    inclination_deg: 0.41183690897769976
    amplitude_deg: -0.94414259786404964
    phase_deg: 90.0
    sway_amplitude_deg: 2.0552295129335367
    sway_phase_deg: 90.0
  arms:
    offset_deg: 0.0
    amplitude_deg: 3.7240186627853706
    phase_deg: 0.0
  command:
    step_length_m: 0.076696016194212638
    step_width_m: 0.0
    step_angle_deg: 0.0
  lqg:
    enabled: false
    state_weight: [1.0, 0.1, 1.0, 0.1]
    integral_weight: [1.0, 1.0]
    input_weight: [1.0, 1e-04]
    process_noise_variance: [1e-06, 0.0001, 1e-06, 0.0001]
    measurement_noise_variance: [1e-06, 0.0001, 1e-06, 0.0001]
