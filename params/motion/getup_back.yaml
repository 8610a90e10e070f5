# Get-up from lying face up (motion/keyframes.hpp): the arms prop the torso up, the hips fold,
# the hip yaw-pitch joints swing the feet in under the body; then the walk's crouch.
motion:
  servo_gain_per_s: 14.2
  frames:
    - duration_s: 0.30   # arms along the body, legs straight
      mirror: true
      joints_deg: {LShoulderPitch: -90.0, LShoulderRoll: 0.0, LElbowYaw: 0.0, LElbowRoll: 0.0,
                   LHipYawPitch: 0.0, LHipRoll: 0.0, LHipPitch: 0.0, LKnee: 0.0, LAnklePitch: 0.0, LAnkleRoll: 0.0}
    - duration_s: 0.59   # arms behind and out, elbows bent, hips flex: sit up on the hands
      mirror: true
      joints_deg: {LShoulderPitch: -70.3, LShoulderRoll: 30.0, LElbowRoll: -30.0, LHipYawPitch: -1.7, LHipPitch: 51.7,
                   LKnee: -25.7, LAnklePitch: -41.6}
    - duration_s: 0.50   # legs fold further
      mirror: true
      joints_deg: {LShoulderPitch: -90.7, LHipYawPitch: -54.5, LHipPitch: 80.1, LKnee: -13.8, LAnklePitch: -20.8}
    - duration_s: 0.39   # arms forward, the hip yaw-pitch swings the feet in
      mirror: true
      joints_deg: {LShoulderPitch: 52.4, LShoulderRoll: 0.0, LElbowRoll: 0.0, LHipYawPitch: -86.0, LHipPitch: 100.0,
                   LKnee: -47.4, LAnklePitch: -12.1}
    - duration_s: 0.11   # feet under the body: knees, ankles
      mirror: true
      joints_deg: {LShoulderPitch: 64.8, LHipYawPitch: -84.5, LHipPitch: 75.4, LKnee: -84.3, LAnklePitch: -11.7}
    - duration_s: 0.84   # the walk's crouch
      mirror: true
      joints_deg: {LShoulderPitch: -90.0, LHipYawPitch: 0.0, LHipPitch: 30.0, LKnee: -60.0, LAnklePitch: 30.0}
