# A deliberate fall onto the left side (fall_right is its mirror image): both legs lean left.
motion:
  servo_gain_per_s: 30
  frames:
    - duration_s: 0.2
      mirror: false
      joints_deg: {LShoulderPitch: -90, RShoulderPitch: -90, LHipRoll: -25, RHipRoll: -40, LAnkleRoll: 25, RAnkleRoll: 40}
    - duration_s: 1.0
      mirror: false
      joints_deg: {RHipRoll: -40}
