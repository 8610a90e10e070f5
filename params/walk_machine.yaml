# The walk's state machine, command filter and residual policy (declared in
# include/strider/walk/walk_params.hpp / src/walk/walk_params.cpp; `strider-agent
# --describe-params` lists every key with its range). Step and double-support times are the
# planners' (params/walk.yaml).
walk_machine:
  startup_s: 1.0               # start-up: a gentle servo and no step for this long after the first tick
  startup_servo_gain_per_s: 5  # ... the servo's gain meanwhile
  initialize_s: 0.4            # Initialize: shift the COM over the first support foot
  initialize_shift_fraction: 0.5   # ... this part of the way from the feet's midpoint
  emergency:
    enabled: true              # false: no trigger is checked and the walk never enters Emergency
    max_torso_tilt_deg: 30     # trigger: torso tilt from vertical above this
    max_com_outside_support_m: 0.03  # trigger: COM projection this far outside the support polygon
    max_controller_error_m: 0.1      # trigger: |LQG estimated COM - reference| (x, y) above this (0.06 stopped turning walks upright)
    settle_tilt_deg: 8         # settled: tilt below this ...
    settle_rate_deg_s: 30      # ... torso angular speed below this ...
    settle_time_s: 0.5         # ... for this long without a break -> Idle
    crouch_time_s: 0.4         # time to lower into the crouch; the shortest Emergency
    crouch_depth_m: 0.03       # COM lowered by this in Emergency
  command:
    time_constant_s: 0.3       # first-order lag on (X, Y, alpha); 0 = none
    reversing_time_constant_s: 0.8   # ... on a component asked to reverse, until it crosses zero (docs/walk_tracking.md, "Changes of command")
  heading:                     # closed-loop turning on the IMU's heading (walk/heading_tracker.hpp)
    enabled: true              # false: the command's step angle as it is
    heading_gain: 0.5          # step angle per rad of heading error
    integral_gain_per_s: 1.0   # ... and per rad and second (takes up the walk's steady turn loss)
    max_error_deg: 20          # the heading reference stays this close to the measurement
    max_integral_deg: 16       # bound on the integral's share of the step angle
    max_correction_deg: 16     # bound on the whole correction (proportional + integral)
  lqg_output:                      # where the walk has the LQG on (walk.lqg.enabled)
    max_com_correction_m: 0.02     # the LQG's shift of the COM target, per axis, at most this
    max_lean_correction_deg: 5     # its change of the torso lean target (two-mass model)
  joint_servo:
    gain_per_s: 40             # hinge speed = gain x (target - predicted angle); 50 = one cycle
    limit_margin_deg: 0.5      # targets and predicted angles stay this far inside each limit
  policy:
    file: ""                   # residual-policy weights (params/policy/*.policy); empty = zero residuals
    min_com_height_m: 0.15     # bounds on the COM height the policy sets for the next cycle
    max_com_height_m: 0.35
  estimator:                   # the estimation stage (include/strider/estimation/)
    attitude:                  # torso attitude: gyro integration, corrected by the accelerometer
      correction_gain_per_s: 0.1   # ... at this gain (time constant 1/kp) ...
      accel_gate_ratio: 0.15       # ... from readings with | |a|/g - 1 | at most this ...
      still_rate_deg_s: 3          # ... only while |gyro| stays at most this ...
      still_time_s: 0.2            # ... for this long (a walk never does: walking is the gyro alone)
      relevel_angle_deg: 10        # readings this far off the estimate ...
      relevel_time_s: 0.5          # ... for this long reset the tilt (a teleport turns no gyro)
    support:                   # support foot from the foot force sensors
      contact_on_n: 5              # a foot's contact begins at this load ...
      contact_off_n: 2             # ... and ends below this
      switch_margin_n: 4           # the other foot takes the support with this much more load
    com_velocity_time_constant_s: 0.03  # first-order lag on the COM velocity
