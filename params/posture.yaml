# Strider parameters, written from their schema: every key is required.
# The standing posture strider-agent holds until the walk takes over.
posture:
  # Target angle per joint (the servo also keeps each inside its limits). (one real per joint label, each in [-130.0, 130.0] deg)
  angles_deg:
    HeadYaw: 0.0
    HeadPitch: 0.0
    LShoulderPitch: -90.0
    LShoulderRoll: 8.0
    LElbowYaw: 0.0
    LElbowRoll: 0.0
    RShoulderPitch: -90.0
    RShoulderRoll: -8.0
    RElbowYaw: 0.0
    RElbowRoll: 0.0
    LHipYawPitch: 0.0
    LHipRoll: 0.0
    LHipPitch: 20.0
    LKnee: -40.0
    LAnklePitch: 20.0
    LAnkleRoll: 0.0
    RHipYawPitch: 0.0
    RHipRoll: 0.0
    RHipPitch: 20.0
    RKnee: -40.0
    RAnklePitch: 20.0
    RAnkleRoll: 0.0
    LToe: 0.0
    RToe: 0.0
  # Joint servo: hinge speed = gain x (target - predicted angle), clamped.
  servo:
    # Servo gain: hinge speed = gain x (target - predicted angle); 50 /s (1 / cycle) reaches a still target in one command. (real in [0.0, 50.0] 1/s, default 40.0)
    gain_per_s: 5.0
    # Targets and predicted angles are kept this far inside each joint limit. (real in [0.0, 10.0] deg, default 0.5)
    limit_margin_deg: 0.5
