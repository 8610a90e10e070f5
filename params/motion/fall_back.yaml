# A deliberate fall onto the back (get-up trials): the hips fold, toes down; the body tips back.
motion:
  servo_gain_per_s: 30
  frames:
    - duration_s: 0.2
      mirror: true
      joints_deg: {LShoulderPitch: -90, LHipPitch: 60, LKnee: 0, LAnklePitch: -40}
    - duration_s: 1.0
      mirror: true
      joints_deg: {LHipPitch: 60}
