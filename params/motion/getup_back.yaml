# Get-up from lying face up (motion/keyframes.hpp): sit up on the hands, feet in under the
# knees, the hands push the hips forward over the feet, then the walk's crouch.
motion:
  servo_gain_per_s: 20
  frames:
    - duration_s: 0.3   # arms along the body, legs straight
      mirror: true
      joints_deg: {LShoulderPitch: -90, LShoulderRoll: 0, LElbowYaw: 0, LElbowRoll: 0,
                   LHipYawPitch: 0, LHipRoll: 0, LHipPitch: 0, LKnee: 0, LAnklePitch: 0, LAnkleRoll: 0}
    - duration_s: 0.4   # hands behind push the torso up; hips flex: sit up
      mirror: true
      joints_deg: {LShoulderPitch: -120, LHipPitch: 60, LKnee: 0, LAnklePitch: 0}
    - duration_s: 0.4   # feet pulled in under the knees
      mirror: true
      joints_deg: {LShoulderPitch: -120, LHipPitch: 100, LKnee: -130, LAnklePitch: 75}
    - duration_s: 0.5   # hands push the hips forward over the feet
      mirror: true
      joints_deg: {LShoulderPitch: -60, LHipPitch: 100, LKnee: -130, LAnklePitch: 75}
    - duration_s: 0.5   # squat
      mirror: true
      joints_deg: {LShoulderPitch: -90, LHipPitch: 75, LKnee: -130, LAnklePitch: 60}
    - duration_s: 0.6
      mirror: true
      joints_deg: {LShoulderPitch: -90, LHipPitch: 30, LKnee: -60, LAnklePitch: 30}
