# Get-up from lying face down (motion/keyframes.hpp: degrees, cosine blends, mirror = the right
# side copies the left). The hip yaw-pitch joints swing the legs in under the body, past what
# the hip pitch reaches; then the walk's crouch.
motion:
  servo_gain_per_s: 13.2
  frames:
    - duration_s: 0.30   # arms along the body, legs straight
      mirror: true
      joints_deg: {LShoulderPitch: -90.0, LShoulderRoll: 0.0, LElbowYaw: 0.0, LElbowRoll: 0.0,
                   LHipYawPitch: 0.0, LHipRoll: 0.0, LHipPitch: 0.0, LKnee: 0.0, LAnklePitch: 0.0, LAnkleRoll: 0.0}
    - duration_s: 0.37   # arms push the chest up, hips flex
      mirror: true
      joints_deg: {LShoulderPitch: 4.4, LHipYawPitch: -7.5, LHipPitch: 36.6, LKnee: -41.1, LAnklePitch: -31.7}
    - duration_s: 0.19   # the hip yaw-pitch brings the feet forward
      mirror: true
      joints_deg: {LShoulderPitch: 70.2, LHipYawPitch: -83.3, LHipPitch: 84.5, LKnee: -46.3, LAnklePitch: 21.7}
    - duration_s: 0.13   # the torso rises over the feet
      mirror: true
      joints_deg: {LShoulderPitch: -105.6, LHipYawPitch: -67.7, LHipPitch: 95.7, LKnee: -84.4, LAnklePitch: -2.8}
    - duration_s: 0.61   # the walk's crouch
      mirror: true
      joints_deg: {LShoulderPitch: -90.0, LHipYawPitch: 0.0, LHipPitch: 30.0, LKnee: -60.0, LAnklePitch: 30.0}
