# The walk tuned by the GA for robot type 0, two-mass model (issue: tuning the walk; paper, section 8.2).
# Produced by (a 30-generation run resumed to 80; a resumed run equals an unbroken one):
#   strider-optimize --config params/optimize/walk_max_speed.yaml --generations 80 --out runs/optimize/ga-two_mass
# fitness eq. (10) = -5.547 after 3042 evaluations (3 repeats each), seed 1; max-speed scenario: 0.573 m/s.
# Use: strider-scenario max-speed --params params/walk_ga_two_mass.yaml (with params/walk_machine.yaml).
walk:
  model: two_mass
  single_support_s: 0.13077622048244933
  double_support_s: 0.0
  footstep:
    nominal_foot_distance_m: 0.1
    max_step_length_m: 0.1
    max_step_width_m: 0.05
    max_step_angle_deg: 20.0
    min_foot_distance_m: 0.08
    max_foot_distance_m: 0.2
    sole_clearance_m: 0.01
  swing:
    height_m: 0.03491230595233101
  com:
    height_m: 0.24
    amplitude_m: -0.0020615530082714385
    phase_deg: 0.0
  torso:
    inclination_deg: -0.801292096732655
    amplitude_deg: -0.83223044280080438
    phase_deg: 90.0
    sway_amplitude_deg: 0.0
    sway_phase_deg: 90.0
  arms:
    offset_deg: 0.0
    amplitude_deg: 0.0
    phase_deg: 0.0
  command:
    step_length_m: 0.092021849481644311
    step_width_m: -0.026603295240260956
    step_angle_deg: -0.2047428520015622
  lqg:
    state_weight: [1.0, 0.1, 1.0, 0.1]
    integral_weight: [1.0, 1.0]
    input_weight: [1.0, 1e-04]
    process_noise_variance: [1e-06, 0.0001, 1e-06, 0.0001]
    measurement_noise_variance: [1e-06, 0.0001, 1e-06, 0.0001]
