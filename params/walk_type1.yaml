# The walk of robot type 1 (longer legs and arms), tuned for it without the LQG's corrections
# (docs/walk_tracking.md, "Robot types 1-3 on walks of their own"): the GA of
# params/optimize/walk_open_loop_speed.yaml from the speed walk (params/walk_ga_speed.yaml),
# 842 candidates x 3 repeats (30 generations), seed 11, on robot type 1:
#   strider-optimize --config params/optimize/walk_open_loop_speed.yaml --start params/walk_ga_speed.yaml \
#     --robot-type 1 --generations 30 --seed 11 --out runs/optimize/type1-speed
# then the step angle's bound raised from 28 to 36 deg by hand (at 28 it turned 90 deg/s in place
# at 0.86 of the command: its slower steps need more angle each). Against the speed walk it steps
# 0.123 m every 0.133 s, lifts the swing foot 4.8 cm and carries the COM 1 cm higher. Before it
# type 1 walked the course-tuned walk with the LQG (params/walk_ga_course.yaml): on rcssserver3d 4
# falls in 30 stability courses at 0.536 m/s; this walk none at 0.699 m/s. Then the turn
# shortening lowered from 70.2 to 55 deg by hand: changes of command into full speed and 90 deg/s
# fell (docs/walk_tracking.md, "Changes of command"); on rcssserver3d the course stays without a
# fall, at 0.677 m/s.
walk:
  model: two_mass
  step_timing: as_given   # T_ss and T_ds as written (whole_cycles: the period in whole 20 ms cycles)
  single_support_s: 0.12933637315159804
  double_support_s: 0.0040431991534419605
  footstep:
    nominal_foot_distance_m: 0.094998213609268523
    max_step_length_m: 0.12314532241550329
    max_backward_step_length_m: 0.05
    max_step_width_m: 0.05
    max_step_angle_deg: 36.0
    turn_shortening_angle_deg: 60.0   # 70.2 as tuned: full speed into a 90 deg/s turn fell; 55 fell at half speed (docs/walk_tracking.md, "Changes of command", "Type 1 at 90 deg/s")
    min_foot_distance_m: 0.08
    max_foot_distance_m: 0.2
    sole_clearance_m: 0.02
    forward_speed_curve_m_s: [-0.343, -0.271, -0.194, -0.112, -0.029, 0.179, 0.393, 0.582, 0.754]   # measured: the speed with the step held at -1, -3/4, ..., 1 of the largest (strider-sim through the agent, 30 s, type 1)
    sideways_speed_curve_m_s: [0.027, 0.065, 0.110, 0.152]   # measured: the speed at 1/4, 1/2, 3/4, 1 of the widest step (strider-sim through the agent, 30 s, type 1)
    speed_envelope_turn_deg_s: [60, 90]   # full speed up to 60 deg/s of turn, half from 90 (the walk's range)
  swing:
    height_m: 0.047922560235881928
    ramp_fraction: 0.5   # the paper's cubic spline
  com:
    height_m: 0.26979301453033372
    amplitude_m: -0.0023181303780870329
    phase_deg: 0.0
  torso:
    inclination_deg: 3.7629793698967098
    amplitude_deg: -1.424800284756679
    phase_deg: 90.0
    sway_amplitude_deg: 0.55121842321068659
    sway_phase_deg: 90.0
  arms:
    offset_deg: 0.0
    amplitude_deg: 19.679088813605755
    phase_deg: 0.0
  command:
    step_length_m: 0.12314532241550329
    step_width_m: 0.0
    step_angle_deg: 0.0
  lqg:
    enabled: false
    state_weight: [1.0, 0.1, 1.0, 0.1]
    integral_weight: [1.0, 1.0]
    input_weight: [1.0, 1e-04]
    process_noise_variance: [1e-06, 0.0001, 1e-06, 0.0001]
    measurement_noise_variance: [1e-06, 0.0001, 1e-06, 0.0001]
