# Get-up from lying on the left side (the right side plays the mirror image): the upper arm and
# leg reach back and roll the robot onto its back, then the back get-up's frames
# (getup_back.yaml's, tuned on their own by get-up-side), into the walk's standing posture.
motion:
  servo_gain_per_s: 15.1
  frames:
    - duration_s: 0.29   # roll onto the back: the upper (right) arm and leg reach back
      mirror: false
      joints_deg: {RShoulderPitch: -104.2, RShoulderRoll: -73.4, RHipPitch: -25.0, LShoulderPitch: -52.9,
                   LShoulderRoll: 0.0}
    - duration_s: 0.13   # arms along the body, legs straight
      mirror: true
      joints_deg: {LShoulderPitch: -90.0, LShoulderRoll: 0.0, LElbowYaw: 0.0, LElbowRoll: 0.0,
                   LHipYawPitch: 0.0, LHipRoll: 0.0, LHipPitch: 0.0, LKnee: 0.0, LAnklePitch: 0.0, LAnkleRoll: 0.0}
    - duration_s: 0.67   # arms behind and out, elbows bent, hips flex: sit up on the hands
      mirror: true
      joints_deg: {LShoulderPitch: 13.8, LShoulderRoll: 30.0, LElbowRoll: -30.0, LHipYawPitch: -11.7, LHipPitch: 97.3,
                   LKnee: -94.8, LAnklePitch: -28.3}
    - duration_s: 0.27   # legs fold further
      mirror: true
      joints_deg: {LShoulderPitch: -103.2, LHipYawPitch: -50.9, LHipPitch: -6.2, LKnee: -49.0, LAnklePitch: 30.0}
    - duration_s: 0.37   # arms forward, the hip yaw-pitch swings the feet in
      mirror: true
      joints_deg: {LShoulderPitch: 38.5, LShoulderRoll: 0.0, LElbowRoll: 0.0, LHipYawPitch: -44.4, LHipPitch: 70.5,
                   LKnee: -65.6, LAnklePitch: -4.6}
    - duration_s: 0.19   # feet under the body: knees, ankles
      mirror: true
      joints_deg: {LShoulderPitch: 49.0, LHipYawPitch: -76.2, LHipPitch: 35.2, LKnee: -68.2, LAnklePitch: -24.4}
    - duration_s: 0.76   # the walk's standing posture
      stance: true
