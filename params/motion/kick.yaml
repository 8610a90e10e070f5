# The kick with the left foot (motion/keyframes.hpp; the right foot's mirrors it): the weight onto
# the right leg by the hip and ankle rolls, the left foot drawn back and up (kept out to the side,
# clear of the right leg), swung through the ball, set down again; then the walk's standing
# posture. Joints a frame does not name keep their target. The ball lies 0.13-0.19 m ahead of the
# kicking foot's centre. Tuned by strider-optimize --config params/optimize/kick.yaml (docs/soccer.md).
motion:
  servo_gain_per_s: 41.8
  frames:
    - duration_s: 0.200   # the walk's standing posture
      stance: true
    - duration_s: 0.575   # the weight onto the right foot, the legs straighter
      joints_deg: {LHipRoll: 7.6, RHipRoll: 11.0, LAnkleRoll: -15.5, RAnkleRoll: -16.5, LHipPitch: 10.0,
                   LKnee: -25.0, LAnklePitch: 15.0, RHipPitch: 1.0, RKnee: -6.4, RAnklePitch: 16.2}
    - duration_s: 0.238   # the left foot back and up, out to the side
      joints_deg: {LHipRoll: 15.2, LAnkleRoll: -16.0, LHipPitch: -3.3, LKnee: -88.4, LAnklePitch: 44.4}
    - duration_s: 0.142   # the swing through the ball
      joints_deg: {LHipPitch: 67.3, LKnee: -34.0, LAnklePitch: 20.8, RHipPitch: 8.9, RAnklePitch: 15.6}
    - duration_s: 0.332   # the foot back under the hip
      joints_deg: {LHipPitch: 26.5, LKnee: -79.9, LAnklePitch: 62.0}
    - duration_s: 0.487   # down on both feet: the standing posture
      stance: true
