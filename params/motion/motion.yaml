# The motion stage (declared in include/strider/motion/motion_config.hpp; `strider-agent
# --describe-params` lists every key with its range). The motions are the keyframe files beside
# this one: getup_*.yaml, fall_*.yaml, kick.yaml.
motion:
  fall_detector:
    accel_time_constant_s: 0.1   # low-pass on the accelerometer
    fallen_tilt_deg: 57.3        # down: "up" this far from the torso's z axis
    settled_rate_deg_s: 57.3     # settled: the gyro below this ...
    settled_time_s: 0.1          # ... for this long
  get_up:
    fallen_timeout_s: 2.0        # start the get-up after this even if never settled
    min_lying_s: 0.2             # lie at least this long first
    upright_tilt_deg: 20         # after a get-up: upright enough for the walk
    limp_gain_per_s: 5           # the servo's gain while lying
  kick:
    request_s: 0.5               # a kick request lapses this long after it was last made
    settle_s: 0.3                # the walk stands this long before a kick begins
  head:
    scan_amplitude_deg: 90       # yaw sweep, either side
    scan_period_s: 4.0           # one sweep left-right-left
    scan_pitch_deg: -8.6         # looking slightly down while scanning
    scan_every_s: 6.0            # with a ball: a sweep this often ...
    unsure_sd_m: 0.3             # ... and scanning while the position's SD is above this
    max_yaw_deg: 109             # tracking the ball stays within this yaw
    camera_height_m: 0.5         # for the pitch towards the ball
