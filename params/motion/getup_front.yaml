# Get-up from lying face down (motion/keyframes.hpp: degrees, cosine blends, mirror = the right
# side copies the left). The hip yaw-pitch joints swing the legs in under the body, past what
# the hip pitch reaches; then the walk's standing posture.
motion:
  servo_gain_per_s: 14.7
  frames:
    - duration_s: 0.30   # arms along the body, legs straight
      mirror: true
      joints_deg: {LShoulderPitch: -90.0, LShoulderRoll: 0.0, LElbowYaw: 0.0, LElbowRoll: 0.0,
                   LHipYawPitch: 0.0, LHipRoll: 0.0, LHipPitch: 0.0, LKnee: 0.0, LAnklePitch: 0.0, LAnkleRoll: 0.0}
    - duration_s: 0.45   # arms push the chest up, hips flex
      mirror: true
      joints_deg: {LShoulderPitch: 25.0, LHipYawPitch: -11.0, LHipPitch: 45.9, LKnee: -40.7, LAnklePitch: -22.3}
    - duration_s: 0.18   # the hip yaw-pitch brings the feet forward
      mirror: true
      joints_deg: {LShoulderPitch: 65.7, LHipYawPitch: -88.8, LHipPitch: 92.9, LKnee: -19.6, LAnklePitch: 13.2}
    - duration_s: 0.16   # the torso rises over the feet
      mirror: true
      joints_deg: {LShoulderPitch: -105.6, LHipYawPitch: -68.5, LHipPitch: 79.0, LKnee: -76.0, LAnklePitch: -12.7}
    - duration_s: 0.47   # the walk's standing posture
      stance: true
