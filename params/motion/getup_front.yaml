# Get-up from lying face down (motion/keyframes.hpp: degrees, cosine blends, mirror = the right
# side copies the left). The hip yaw-pitch joints swing the legs in under the body, past what
# the hip pitch reaches; then the walk's standing posture. Retuned for the speed walk's stance
# (params/optimize/get_up_front.yaml; docs/get_up_and_world_model.md).
motion:
  servo_gain_per_s: 14.6
  frames:
    - duration_s: 0.30   # arms along the body, legs straight
      mirror: true
      joints_deg: {LShoulderPitch: -90.0, LShoulderRoll: 0.0, LElbowYaw: 0.0, LElbowRoll: 0.0,
                   LHipYawPitch: 0.0, LHipRoll: 0.0, LHipPitch: 0.0, LKnee: 0.0, LAnklePitch: 0.0, LAnkleRoll: 0.0}
    - duration_s: 0.44   # arms push the chest up, hips flex
      mirror: true
      joints_deg: {LShoulderPitch: 24.7, LHipYawPitch: -10.5, LHipPitch: 41.8, LKnee: -40.9, LAnklePitch: -9.5}
    - duration_s: 0.15   # the hip yaw-pitch brings the feet forward
      mirror: true
      joints_deg: {LShoulderPitch: 66.0, LHipYawPitch: -89.9, LHipPitch: 93.1, LKnee: -3.5, LAnklePitch: 12.7}
    - duration_s: 0.15   # the torso rises over the feet
      mirror: true
      joints_deg: {LShoulderPitch: -94.7, LHipYawPitch: -63.1, LHipPitch: 78.4, LKnee: -66.0, LAnklePitch: -13.3}
    - duration_s: 0.47   # the walk's standing posture
      stance: true
