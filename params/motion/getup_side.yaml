# Get-up from lying on the left side (the right side plays the mirror image): the upper arm and
# leg reach back, the lower arm pushes out, and the robot rolls onto its back. The motion stage
# then finds it lying on its back and plays the back get-up (getup_back.yaml). Tuned by
# params/optimize/get_up_side.yaml.
motion:
  servo_gain_per_s: 18.0
  frames:
    - duration_s: 0.10   # the upper (right) arm and leg reach back, the lower arm pushes out
      mirror: false
      joints_deg: {RShoulderPitch: -117.0, RShoulderRoll: -76.9, RHipPitch: -19.6, LShoulderPitch: -75.0,
                   LShoulderRoll: 42.7}
    - duration_s: 0.25   # arms back along the body, hips half flexed: it tips onto its back
      mirror: true
      joints_deg: {LShoulderPitch: -104.5, LShoulderRoll: 0.0, LElbowYaw: 0.0, LElbowRoll: 0.0,
                   LHipYawPitch: 0.0, LHipRoll: 0.0, LHipPitch: 42.1, LKnee: 0.0, LAnklePitch: 0.0, LAnkleRoll: 0.0}
    - duration_s: 0.06   # arms along the body, legs straight: lying flat
      mirror: true
      joints_deg: {LShoulderPitch: -90.0, LShoulderRoll: 0.0, LElbowYaw: 0.0, LElbowRoll: 0.0,
                   LHipYawPitch: 0.0, LHipRoll: 0.0, LHipPitch: 0.0, LKnee: 0.0, LAnklePitch: 0.0, LAnkleRoll: 0.0}
