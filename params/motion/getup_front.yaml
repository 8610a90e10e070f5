# Get-up from lying face down (motion/keyframes.hpp: degrees, cosine blends, mirror = the right
# side copies the left): the arms lift the hips into a pike, the feet step up under the hips,
# then the torso rises over the feet into the walk's crouch.
motion:
  servo_gain_per_s: 20
  frames:
    - duration_s: 0.3   # arms along the body, legs straight
      mirror: true
      joints_deg: {LShoulderPitch: -90, LShoulderRoll: 0, LElbowYaw: 0, LElbowRoll: 0,
                   LHipYawPitch: 0, LHipRoll: 0, LHipPitch: 0, LKnee: 0, LAnklePitch: 0, LAnkleRoll: 0}
    - duration_s: 0.4   # arms down into the ground: the hips rise (a pike)
      mirror: true
      joints_deg: {LShoulderPitch: 0, LHipPitch: 0, LKnee: 0, LAnklePitch: 0}
    - duration_s: 0.5   # the feet come forward under the hips
      mirror: true
      joints_deg: {LShoulderPitch: 0, LHipPitch: 100, LKnee: -40, LAnklePitch: 74}
    - duration_s: 0.5   # the torso starts to rise over the feet
      mirror: true
      joints_deg: {LShoulderPitch: -30, LHipPitch: 95, LKnee: -100, LAnklePitch: 70}
    - duration_s: 0.5   # squat
      mirror: true
      joints_deg: {LShoulderPitch: -90, LHipPitch: 80, LKnee: -120, LAnklePitch: 45}
    - duration_s: 0.6   # the walk's crouch
      mirror: true
      joints_deg: {LShoulderPitch: -90, LHipPitch: 30, LKnee: -60, LAnklePitch: 30}
