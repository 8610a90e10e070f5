# The kick with the left foot (motion/keyframes.hpp; the right foot's mirrors it): the weight onto
# the right leg by the hip and ankle rolls, the left foot drawn back and up (kept out to the side,
# clear of the right leg), swung through the ball, set down again; then the walk's standing
# posture. Joints a frame does not name keep their target. The ball lies 0.13-0.19 m ahead of the
# kicking foot's centre. Tuned by strider-optimize --config params/optimize/kick.yaml (docs/soccer.md).
motion:
  servo_gain_per_s: 40.3
  frames:
    - duration_s: 0.200   # the walk's standing posture
      stance: true
    - duration_s: 0.695   # the weight onto the right foot, the legs straighter
      joints_deg: {LHipRoll: 4.0, RHipRoll: 11.6, LAnkleRoll: -11.0, RAnkleRoll: -14.3, LHipPitch: 17.4,
                   LKnee: -7.4, LAnklePitch: 20.8, RHipPitch: 9.3, RKnee: -9.8, RAnklePitch: 14.1}
    - duration_s: 0.258   # the left foot back and up, out to the side
      joints_deg: {LHipRoll: 10.6, LAnkleRoll: -16.0, LHipPitch: 2.2, LKnee: -95.5, LAnklePitch: 37.8}
    - duration_s: 0.190   # the swing through the ball
      joints_deg: {LHipPitch: 63.1, LKnee: -37.3, LAnklePitch: 27.4, RHipPitch: -10.0, RAnklePitch: 9.4}
    - duration_s: 0.113   # the foot back under the hip
      joints_deg: {LHipPitch: 22.3, LKnee: -87.4, LAnklePitch: 56.0}
    - duration_s: 0.320   # down on both feet: the standing posture
      stance: true
