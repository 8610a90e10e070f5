# Get-up from lying on the left side (the right side plays the mirror image): the upper arm and
# leg reach back and roll the robot onto its back, then the back get-up's frames
# (getup_back.yaml's, tuned on their own by get-up-side), into the walk's standing posture.
motion:
  servo_gain_per_s: 11.0
  frames:
    - duration_s: 0.40   # roll onto the back: the upper (right) arm and leg reach back
      mirror: false
      joints_deg: {RShoulderPitch: -120.0, RShoulderRoll: -60.0, RHipPitch: -20.0, LShoulderPitch: -90.0,
                   LShoulderRoll: 0.0}
    - duration_s: 0.30   # arms along the body, legs straight
      mirror: true
      joints_deg: {LShoulderPitch: -90.0, LShoulderRoll: 0.0, LElbowYaw: 0.0, LElbowRoll: 0.0,
                   LHipYawPitch: 0.0, LHipRoll: 0.0, LHipPitch: 0.0, LKnee: 0.0, LAnklePitch: 0.0, LAnkleRoll: 0.0}
    - duration_s: 0.65   # arms behind and out, elbows bent, hips flex: sit up on the hands
      mirror: true
      joints_deg: {LShoulderPitch: -54.7, LShoulderRoll: 30.0, LElbowRoll: -30.0, LHipYawPitch: -1.1, LHipPitch: 74.1,
                   LKnee: -25.4, LAnklePitch: -38.2}
    - duration_s: 0.57   # legs fold further
      mirror: true
      joints_deg: {LShoulderPitch: -102.1, LHipYawPitch: -60.4, LHipPitch: 66.3, LKnee: -36.6, LAnklePitch: 11.6}
    - duration_s: 0.35   # arms forward, the hip yaw-pitch swings the feet in
      mirror: true
      joints_deg: {LShoulderPitch: 86.4, LShoulderRoll: 0.0, LElbowRoll: 0.0, LHipYawPitch: -78.6, LHipPitch: 96.3,
                   LKnee: -67.0, LAnklePitch: -6.4}
    - duration_s: 0.15   # feet under the body: knees, ankles
      mirror: true
      joints_deg: {LShoulderPitch: 59.1, LHipYawPitch: -74.4, LHipPitch: 68.5, LKnee: -92.7, LAnklePitch: 0.0}
    - duration_s: 0.61   # the walk's standing posture
      stance: true
