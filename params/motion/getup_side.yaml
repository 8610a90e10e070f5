# Lying on the left side: roll onto the front (the right side plays the mirror image).
motion:
  servo_gain_per_s: 20
  frames:
    - duration_s: 0.4
      mirror: false
      joints_deg: {RShoulderPitch: 90, RShoulderRoll: 0, LShoulderPitch: -90, LHipPitch: 40, RHipPitch: 40}
    - duration_s: 0.4
      mirror: false
      joints_deg: {RShoulderPitch: 0, LHipPitch: 0, RHipPitch: 0}
