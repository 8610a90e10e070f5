# The simulated NAO of rcssserver3d 0.7.3 (rsg/agent/nao/nao_hetero.rsg), robot types 0-4,
# written once: the base description below plus each type's differences (robot_types).
# Read by strider::robot::load_robot_model(path, type); checked number by number against the
# server's model files by tests/robot/test_rsg_check.cpp.
#
# FRAME: Strider's robot frame, x forward, y left, z up (the rsg's x right, y forward, z up,
# converted). Box sizes [x, y, z] in that frame. Lengths m, masses kg, angles deg (converted to
# rad by the loader), speeds rad/s.
#   offset_from_parent_m: body centre minus the parent body's centre at the zero pose (the rsg's
#                         <Child>Rel<Parent> offsets); the loader sums them from the torso at 0.
#   hinge.anchor_from_child_m: hinge anchor relative to THIS (the child) body's centre, as the
#                         rsg's setAnchor (the HingeJoint node sits in the child: ODE body1).
#   hinge.axis: the rsg's axis, converted; the loader normalises it, as ODE does.
# A number may instead name a robot-type parameter ("thigh_rel_hip2_z_m"), optionally negated
# ("-thigh_rel_hip2_z_m"). only_types: [..] keeps a body (and its hinge, collider, sensor) for
# those types only. Freeze joints of a type that lacks them (the toes of types 0-3) are skipped.
# Every body's collider, when it has one, has the body's shape unless collider.shape says
# otherwise.

defaults:
  body:
    linear_drag: 0.01        # dragcontroller.rsg
    angular_drag: 0.01
  hinge:                     # hingejoint.rsg
    max_speed_rad_s: 6.139544702725001   # 3.14159265 * 351.77 / 180
    max_motor_force_n_m: 10
    cfm: 1.0e-8
    stop_cfm: 1.0e-8
    stop_erp: 0.8
    fudge_factor: 1.0e-5
    bounce: 1
  contact_surface:           # contactjointhandler.rsg and touchperceptorhandler.rsg
    bounce_mode: false
    bounce_value: 0.001
    min_bounce_vel_m_s: 10
    soft_erp_mode: true
    soft_erp: 0.6
    soft_cfm_mode: true
    soft_cfm: 1.0e-4
    slip_mode: true
    slip: 5.0e-3

# The server's robot type table (robot_types.csv), named for the robot frame:
# hip1_rel_torso_lateral_m = Hip1RelTorso_X (|y|), elbow_rel_upperarm_forward_m =
# ElbowRelUpperArm_Y (x). toe_length_m only where the type has toes (UseToe).
robot_types:
  0:
    hip1_rel_torso_lateral_m: 0.055
    hip1_rel_torso_z_m: -0.115
    thigh_rel_hip2_z_m: -0.04
    ankle_rel_shank_z_m: -0.055
    elbow_rel_upperarm_forward_m: 0.07
    ankle_pitch_max_speed_rad_s: 6.1395
    ankle_roll_max_speed_rad_s: 6.1395
  1:
    hip1_rel_torso_lateral_m: 0.055
    hip1_rel_torso_z_m: -0.115
    thigh_rel_hip2_z_m: -0.05832
    ankle_rel_shank_z_m: -0.07332
    elbow_rel_upperarm_forward_m: 0.10664
    ankle_pitch_max_speed_rad_s: 6.1395
    ankle_roll_max_speed_rad_s: 6.1395
  2:
    hip1_rel_torso_lateral_m: 0.055
    hip1_rel_torso_z_m: -0.115
    thigh_rel_hip2_z_m: -0.04
    ankle_rel_shank_z_m: -0.055
    elbow_rel_upperarm_forward_m: 0.07
    ankle_pitch_max_speed_rad_s: 8.80667
    ankle_roll_max_speed_rad_s: 3.47234
  3:
    hip1_rel_torso_lateral_m: 0.072954143
    hip1_rel_torso_z_m: -0.115
    thigh_rel_hip2_z_m: -0.067868424
    ankle_rel_shank_z_m: -0.082868424
    elbow_rel_upperarm_forward_m: 0.125736848
    ankle_pitch_max_speed_rad_s: 6.1395
    ankle_roll_max_speed_rad_s: 6.1395
  4:
    hip1_rel_torso_lateral_m: 0.055
    hip1_rel_torso_z_m: -0.115
    thigh_rel_hip2_z_m: -0.04
    ankle_rel_shank_z_m: -0.055
    elbow_rel_upperarm_forward_m: 0.07
    ankle_pitch_max_speed_rad_s: 6.1395
    ankle_roll_max_speed_rad_s: 6.1395
    toe_length_m: 0.035517656
    # naolegtoe.rsg: the foot box loses the toe's length (T = toe_length_m):
    # length 0.16 - T, mass (1 - T / 0.32) * 0.2, centre (0.16 - T) / 2 - 0.05 ahead of the ankle.
    overrides:
      lfoot:
        offset_from_parent_m: [0.012241172, 0.0, -0.04]
        shape: {box: [0.124482344, 0.08, 0.02]}
        mass_kg: 0.177801465
      rfoot:
        offset_from_parent_m: [0.012241172, 0.0, -0.04]
        shape: {box: [0.124482344, 0.08, 0.02]}
        mass_kg: 0.177801465

bodies:
  # ---- torso, neck, head (nao_hetero.rsg, naoneckhead.rsg)
  body:
    shape: {box: [0.1, 0.1, 0.18]}
    mass_kg: 1.2171
    collider: {name: TorsoCollider}
  neck:
    parent: body
    offset_from_parent_m: [0.0, 0.0, 0.09]
    shape: {capsule: {radius: 0.015, length: 0.08}}
    mass_kg: 0.05
    hinge: {joint: hj1, anchor_from_child_m: [0.0, 0.0, 0.0], axis: [0, 0, 1], limits_deg: [-120, 120]}
    collider: {}
  head:
    parent: neck
    offset_from_parent_m: [0.0, 0.0, 0.065]
    shape: {sphere: {radius: 0.065}}
    mass_kg: 0.35
    hinge: {joint: hj2, anchor_from_child_m: [0.0, 0.0, -0.005], axis: [0, -1, 0], limits_deg: [-45, 45]}
    collider: {}

  # ---- left arm (naoarm.rsg, LRFactor -1)
  lshoulder:
    parent: body
    offset_from_parent_m: [0.0, 0.098, 0.075]
    shape: {sphere: {radius: 0.01}}
    mass_kg: 0.07
    hinge: {joint: laj1, anchor_from_child_m: [0.0, 0.0, 0.0], axis: [0, -1, 0], limits_deg: [-120, 120]}
  lupperarm:
    parent: lshoulder
    offset_from_parent_m: [0.02, 0.01, 0.0]
    shape: {box: [0.08, 0.07, 0.06]}
    mass_kg: 0.15
    hinge: {joint: laj2, anchor_from_child_m: [-0.02, -0.01, 0.0], axis: [0, 0, 1], limits_deg: [-1, 95]}
    collider: {self_collision_freeze: [lae1, lae2, lae3, lae4]}
  lelbow:
    parent: lupperarm
    offset_from_parent_m: [elbow_rel_upperarm_forward_m, -0.01, 0.009]
    shape: {sphere: {radius: 0.01}}
    mass_kg: 0.035
    hinge: {joint: laj3, anchor_from_child_m: [0.0, 0.0, 0.0], axis: [1, 0, 0], limits_deg: [-120, 120]}
  llowerarm:
    parent: lelbow
    offset_from_parent_m: [0.05, 0.0, 0.0]
    shape: {box: [0.11, 0.05, 0.05]}
    mass_kg: 0.2
    hinge: {joint: laj4, anchor_from_child_m: [-0.05, 0.0, 0.0], axis: [0, 0, 1], limits_deg: [-90, 1]}
    collider: {self_collision_freeze: [lae1, lae2, lae3, lae4]}

  # ---- right arm (naoarm.rsg, LRFactor 1)
  rshoulder:
    parent: body
    offset_from_parent_m: [0.0, -0.098, 0.075]
    shape: {sphere: {radius: 0.01}}
    mass_kg: 0.07
    hinge: {joint: raj1, anchor_from_child_m: [0.0, 0.0, 0.0], axis: [0, -1, 0], limits_deg: [-120, 120]}
  rupperarm:
    parent: rshoulder
    offset_from_parent_m: [0.02, -0.01, 0.0]
    shape: {box: [0.08, 0.07, 0.06]}
    mass_kg: 0.15
    hinge: {joint: raj2, anchor_from_child_m: [-0.02, 0.01, 0.0], axis: [0, 0, 1], limits_deg: [-95, 1]}
    collider: {self_collision_freeze: [rae1, rae2, rae3, rae4]}
  relbow:
    parent: rupperarm
    offset_from_parent_m: [elbow_rel_upperarm_forward_m, 0.01, 0.009]
    shape: {sphere: {radius: 0.01}}
    mass_kg: 0.035
    hinge: {joint: raj3, anchor_from_child_m: [0.0, 0.0, 0.0], axis: [1, 0, 0], limits_deg: [-120, 120]}
  rlowerarm:
    parent: relbow
    offset_from_parent_m: [0.05, 0.0, 0.0]
    shape: {box: [0.11, 0.05, 0.05]}
    mass_kg: 0.2
    hinge: {joint: raj4, anchor_from_child_m: [-0.05, 0.0, 0.0], axis: [0, 0, 1], limits_deg: [-1, 90]}
    collider: {self_collision_freeze: [rae1, rae2, rae3, rae4]}

  # ---- left leg (naoleg.rsg / naolegtoe.rsg, LRFactor -1)
  lhip1:
    parent: body
    offset_from_parent_m: [-0.01, hip1_rel_torso_lateral_m, hip1_rel_torso_z_m]
    shape: {sphere: {radius: 0.01}}
    mass_kg: 0.09
    hinge: {joint: llj1, anchor_from_child_m: [0.0, 0.0, 0.0], axis: [0, 0.7071, -0.7071], limits_deg: [-90, 1]}
  lhip2:
    parent: lhip1
    offset_from_parent_m: [0.0, 0.0, 0.0]
    shape: {sphere: {radius: 0.01}}
    mass_kg: 0.125
    hinge: {joint: llj2, anchor_from_child_m: [0.0, 0.0, 0.0], axis: [1, 0, 0], limits_deg: [-25, 45]}
  lthigh:
    parent: lhip2
    offset_from_parent_m: [0.01, 0.0, thigh_rel_hip2_z_m]
    shape: {box: [0.07, 0.07, 0.14]}
    mass_kg: 0.275
    hinge: {joint: llj3, anchor_from_child_m: [-0.01, 0.0, -thigh_rel_hip2_z_m], axis: [0, -1, 0], limits_deg: [-25, 100]}
    collider:
      name: lThighCollider
      not_collide_with: [TorsoCollider]
      self_collision_freeze: [lle1, lle2, lle3, lle4, lle5, lle6, lle7]
  lshank:
    parent: lthigh
    offset_from_parent_m: [0.005, 0.0, -0.125]
    shape: {box: [0.07, 0.08, 0.11]}
    mass_kg: 0.225
    hinge: {joint: llj4, anchor_from_child_m: [-0.01, 0.0, 0.045], axis: [0, -1, 0], limits_deg: [-130, 1]}
    collider:
      name: lShankCollider
      not_collide_with: [lThighCollider]
      self_collision_freeze: [lle1, lle2, lle3, lle4, lle5, lle6, lle7]
  lankle:
    parent: lshank
    offset_from_parent_m: [-0.01, 0.0, ankle_rel_shank_z_m]
    shape: {sphere: {radius: 0.01}}
    mass_kg: 0.125
    hinge: {joint: llj5, anchor_from_child_m: [0.0, 0.0, 0.0], axis: [0, -1, 0], limits_deg: [-45, 75],
            max_speed_rad_s: ankle_pitch_max_speed_rad_s}
  lfoot:
    parent: lankle
    offset_from_parent_m: [0.03, 0.0, -0.04]
    shape: {box: [0.16, 0.08, 0.02]}
    mass_kg: 0.2
    hinge: {joint: llj6, anchor_from_child_m: [-0.03, 0.0, 0.035], axis: [1, 0, 0], limits_deg: [-45, 25],
            max_speed_rad_s: ankle_roll_max_speed_rad_s}
    collider:
      name: lFootCollider
      handler: touch_perceptor
      not_collide_with: [lShankCollider]
      self_collision_freeze: [lle1, lle2, lle3, lle4, lle5, lle6, lle7]
    force_sensor: lf
  ltoe:
    only_types: [4]
    parent: lfoot
    offset_from_parent_m: [0.08, 0.0, -0.005]
    shape: {box: [toe_length_m, 0.08, 0.01]}
    mass_kg: 0.022198535
    hinge: {joint: llj7, anchor_from_child_m: [-0.017758828, 0.0, -0.005], axis: [0, -1, 0], limits_deg: [-1, 70]}
    collider:
      name: lToeCollider
      handler: touch_perceptor
      not_collide_with: [lFootCollider]
      self_collision_freeze: [lle1, lle2, lle3, lle4, lle5, lle6, lle7]
    force_sensor: lf1

  # ---- right leg (naoleg.rsg / naolegtoe.rsg, LRFactor 1)
  rhip1:
    parent: body
    offset_from_parent_m: [-0.01, -hip1_rel_torso_lateral_m, hip1_rel_torso_z_m]
    shape: {sphere: {radius: 0.01}}
    mass_kg: 0.09
    hinge: {joint: rlj1, anchor_from_child_m: [0.0, 0.0, 0.0], axis: [0, 0.7071, 0.7071], limits_deg: [-90, 1]}
  rhip2:
    parent: rhip1
    offset_from_parent_m: [0.0, 0.0, 0.0]
    shape: {sphere: {radius: 0.01}}
    mass_kg: 0.125
    hinge: {joint: rlj2, anchor_from_child_m: [0.0, 0.0, 0.0], axis: [1, 0, 0], limits_deg: [-45, 25]}
  rthigh:
    parent: rhip2
    offset_from_parent_m: [0.01, 0.0, thigh_rel_hip2_z_m]
    shape: {box: [0.07, 0.07, 0.14]}
    mass_kg: 0.275
    hinge: {joint: rlj3, anchor_from_child_m: [-0.01, 0.0, -thigh_rel_hip2_z_m], axis: [0, -1, 0], limits_deg: [-25, 100]}
    collider:
      name: rThighCollider
      not_collide_with: [TorsoCollider]
      self_collision_freeze: [rle1, rle2, rle3, rle4, rle5, rle6, rle7]
  rshank:
    parent: rthigh
    offset_from_parent_m: [0.005, 0.0, -0.125]
    shape: {box: [0.07, 0.08, 0.11]}
    mass_kg: 0.225
    hinge: {joint: rlj4, anchor_from_child_m: [-0.01, 0.0, 0.045], axis: [0, -1, 0], limits_deg: [-130, 1]}
    collider:
      name: rShankCollider
      not_collide_with: [rThighCollider]
      self_collision_freeze: [rle1, rle2, rle3, rle4, rle5, rle6, rle7]
  rankle:
    parent: rshank
    offset_from_parent_m: [-0.01, 0.0, ankle_rel_shank_z_m]
    shape: {sphere: {radius: 0.01}}
    mass_kg: 0.125
    hinge: {joint: rlj5, anchor_from_child_m: [0.0, 0.0, 0.0], axis: [0, -1, 0], limits_deg: [-45, 75],
            max_speed_rad_s: ankle_pitch_max_speed_rad_s}
  rfoot:
    parent: rankle
    offset_from_parent_m: [0.03, 0.0, -0.04]
    shape: {box: [0.16, 0.08, 0.02]}
    mass_kg: 0.2
    hinge: {joint: rlj6, anchor_from_child_m: [-0.03, 0.0, 0.035], axis: [1, 0, 0], limits_deg: [-25, 45],
            max_speed_rad_s: ankle_roll_max_speed_rad_s}
    collider:
      name: rFootCollider
      handler: touch_perceptor
      not_collide_with: [rShankCollider]
      self_collision_freeze: [rle1, rle2, rle3, rle4, rle5, rle6, rle7]
    force_sensor: rf
  rtoe:
    only_types: [4]
    parent: rfoot
    offset_from_parent_m: [0.08, 0.0, -0.005]
    shape: {box: [toe_length_m, 0.08, 0.01]}
    mass_kg: 0.022198535
    hinge: {joint: rlj7, anchor_from_child_m: [-0.017758828, 0.0, -0.005], axis: [0, -1, 0], limits_deg: [-1, 70]}
    collider:
      name: rToeCollider
      handler: touch_perceptor
      not_collide_with: [rFootCollider]
      self_collision_freeze: [rle1, rle2, rle3, rle4, rle5, rle6, rle7]
    force_sensor: rf1

# The server's creation order of the bodies (nao_hetero.rsg's scene graph); bodies the type
# lacks are skipped.
creation_order: [body, neck, head,
                 rshoulder, rupperarm, relbow, rlowerarm,
                 lshoulder, lupperarm, lelbow, llowerarm,
                 rhip1, rhip2, rthigh, rshank, rankle, rfoot, rtoe,
                 lhip1, lhip2, lthigh, lshank, lankle, lfoot, ltoe]

sensors:
  imu: {body: body, gyro: torso, accelerometer: torso}
  camera: {body: head, view_cone_horizontal_deg: 120, view_cone_vertical_deg: 120, interval_cycles: 3}
