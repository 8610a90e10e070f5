# The walking engine: planners (section 5 of the paper) and LQG (section 4), declared in
# include/strider/planning/walk_params.hpp and include/strider/control/walk_params.hpp
# (`--describe-params` lists every key with its range; every key is required). The values are
# the schema defaults, the hand-tuned walk (params/walk.yaml was this set until the GA's walk
# turned and held its heading better; docs/walk_tracking.md); the paper's GA-tuned set is
# params/walk_paper_best.yaml. Use: --walk-params params/walk_hand_tuned.yaml.
# Walking engine: planners (section 5) and LQG (section 4).
walk:
  # Dynamics model: lipm (eq. 2), lipm_vertical_com (eq. 2 + eq. 3), two_mass (eq. 4 + eq. 3). (one of {lipm, lipm_vertical_com, two_mass}, default two_mass)
  model: two_mass
  # as_given: T_ss and T_ds as written; whole_cycles: the step period rounded to whole 20 ms cycles, T_ss taking the difference. (one of {as_given, whole_cycles}, default as_given)
  step_timing: as_given
  # T_ss: single-support time of a step (the paper's step time). (real in [0.06, 1.0] s, default 0.2)
  single_support_s: 0.2
  # T_ds: double-support time of eq. (7); 0 as in the paper. (real in [0.0, 0.5] s, default 0.0)
  double_support_s: 0.0
  # Footstep planner limits (per step, support-foot frame).
  footstep:
    # Lateral distance of the feet when walking in place. (real in [0.04, 0.3] m, default 0.1)
    nominal_foot_distance_m: 0.1
    # Limit on |X|. (real in [0.0, 0.3] m, default 0.1)
    max_step_length_m: 0.1
    max_backward_step_length_m: 0.1
    # Limit on |Y|. (real in [0.0, 0.2] m, default 0.05)
    max_step_width_m: 0.05
    # Limit on |alpha|. (real in [0.0, 60.0] deg, default 20.0)
    max_step_angle_deg: 20.0
    turn_shortening_angle_deg: 0.0   # step length x (1 - |alpha| / this); 0: never
    # Least lateral distance of the swing foot from the support foot (no crossing). (real in [0.02, 0.3] m, default 0.08)
    min_foot_distance_m: 0.08
    # Largest distance of the swing foot from the support foot. (real in [0.05, 0.5] m, default 0.2)
    max_foot_distance_m: 0.2
    # Least gap between the soles when a step turns the swing foot (the server freezes overlapping feet). (real in [0.0, 0.1] m, default 0.01)
    sole_clearance_m: 0.02
    forward_speed_curve_m_s: [-1, -0.75, -0.5, -0.25, 0, 0.25, 0.5, 0.75, 1]   # in proportion to the step: not measured (held, some steps of this walk fall or slow down)
    sideways_speed_curve_m_s: [0.25, 0.5, 0.75, 1]   # in proportion to the step: not measured
    speed_envelope_turn_deg_s: [60, 90]   # full speed up to 60 deg/s of turn, half from 90 (the walk's range)
  # Swing-leg planner.
  swing:
    # Z_swing: swing foot height at the apex, mid-step. (real in [0.0, 0.12] m, default 0.03)
    height_m: 0.03
    # Fraction of T_ss over which the swing foot speeds up (and slows down) horizontally; 0.5: the paper's cubic spline. (real in [0.05, 0.5], default 0.5)
    ramp_fraction: 0.5
  # COM height sinusoid, eq. (3).
  com:
    # z_0: mean COM height. (real in [0.1, 0.45] m, default 0.24)
    height_m: 0.24
    # A_z: amplitude (|A_z| (2 pi / T)^2 must stay below g). (real in [-0.03, 0.03] m, default 0.0)
    amplitude_m: 0.0
    # phi: phase shift. (real in [-180.0, 180.0] deg, default 0.0)
    phase_deg: 0.0
  # Torso lean sinusoids (sagittal per step, frontal per gait cycle).
  torso:
    # TI_to: forward lean offset of the torso. (real in [-20.0, 20.0] deg, default 0.0)
    inclination_deg: 0.0
    # A_to: sagittal lean amplitude, one period per step. (real in [-10.0, 10.0] deg, default 0.0)
    amplitude_deg: 0.0
    # Sagittal phase; +-90 crosses the offset at step boundaries (continuous velocity). (real in [-180.0, 180.0] deg, default 90.0)
    phase_deg: 90.0
    # Frontal lean amplitude, one period per two steps. (real in [-10.0, 10.0] deg, default 0.0)
    sway_amplitude_deg: 0.0
    # Frontal phase; 90 leans farthest over the support foot mid-step. (real in [-180.0, 180.0] deg, default 90.0)
    sway_phase_deg: 90.0
  # Arm swing sinusoid (left shoulder pitch; right opposite).
  arms:
    # Shoulder pitch offset. (real in [-45.0, 45.0] deg, default 0.0)
    offset_deg: 0.0
    # Swing amplitude, one period per two steps. (real in [-45.0, 45.0] deg, default 0.0)
    amplitude_deg: 0.0
    # Swing phase. (real in [-180.0, 180.0] deg, default 0.0)
    phase_deg: 0.0
  # Walk command (per step) used when the caller gives none.
  command:
    # X: step length. (real in [-0.3, 0.3] m, default 0.0)
    step_length_m: 0.0
    # Y: step width (left +). (real in [-0.2, 0.2] m, default 0.0)
    step_width_m: 0.0
    # alpha: step angle (counter-clockwise +). (real in [-60.0, 60.0] deg, default 0.0)
    step_angle_deg: 0.0
  # LQG controller with integral action, per axis.
  lqg:
    enabled: true   # the LQG corrects the planned COM and lean (tuned so)
    # Q on [x_c, x_c', theta_to, theta_to'] errors (LIPM models use the first two). (list of 4 reals, each in [1e-09, 1e+09])
    state_weight: [1.0, 0.1, 1.0, 0.1]
    # Q on the integrated x_c and theta_to errors (LIPM models use the first). (list of 2 reals, each in [1e-09, 1e+09])
    integral_weight: [1.0, 1.0]
    # R on the ZMP and torso angular acceleration corrections. (list of 2 reals, each in [1e-12, 1e+09])
    input_weight: [1.0, 1e-04]
    # Kalman W, per cycle: [m^2, (m/s)^2, rad^2, (rad/s)^2]: how far the robot departs from the model. (list of 4 reals, each in [1e-16, 1.0])
    process_noise_variance: [1e-06, 0.0001, 1e-06, 0.0001]
    # Kalman V: [m^2, (m/s)^2, rad^2, (rad/s)^2]: FK + IMU measurement noise (the paper's Fig. 4 uses 6.25e-4). (list of 4 reals, each in [1e-16, 1.0])
    measurement_noise_variance: [1e-06, 0.0001, 1e-06, 0.0001]
