# A deliberate fall onto the front (get-up trials): toes up, hips back; the body tips forward.
motion:
  servo_gain_per_s: 30
  frames:
    - duration_s: 0.2
      mirror: true
      joints_deg: {LShoulderPitch: -90, LHipPitch: -25, LKnee: 0, LAnklePitch: 70}
    - duration_s: 1.0
      mirror: true
      joints_deg: {LHipPitch: -25}
