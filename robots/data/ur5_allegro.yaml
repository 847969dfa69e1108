# UR5 arm with the Allegro right hand on its flange, both from example-robot-data.
format: lfo-robot
version: 1
name: ur5_allegro
description: Universal Robots UR5 with a Wonik Allegro right hand (16 DoF) mounted on tool0
model: ur5                        # the arm: example-robot-data loader name
arm_joints: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint]
attach:
  model: allegro_right_hand       # the hand: example-robot-data loader name
  parent_frame: tool0
  # The hand's palm_link in tool0 coordinates: the palm faces along the tool axis, as on a
  # right-angle palm bracket. palm_link x (the palm normal; the fingers flex toward +x) = tool0 z,
  # palm_link z (toward the fingers) = tool0 x. The palm (a 41 x 113 x 95 mm box in the URDF,
  # centred 47.5 mm below palm_link along its z) is centred on the tool axis, its back 10 mm
  # (the bracket plate) in front of the flange.
  mount:
    position: [0.0475, 0.0, 0.0397]   # m, palm_link origin in tool0
    rotation: [[0, 0, 1], [0, -1, 0], [1, 0, 0]]   # rotation matrix (rows); its columns are palm_link x, y, z in tool0
hand_joints: [joint_0.0, joint_1.0, joint_2.0, joint_3.0, joint_4.0, joint_5.0, joint_6.0, joint_7.0,
              joint_8.0, joint_9.0, joint_10.0, joint_11.0, joint_12.0, joint_13.0, joint_14.0, joint_15.0]
tool_frame: palm_link             # x out of the palm, z along the fingers, y toward the thumb side
ee_parent_link: tool0             # MoveIt's end effector hangs from the flange (the UR5's SRDF declares none)
hand: allegro_right
home:                             # rad; a bent-elbow pose away from the UR5's singular zero
  shoulder_pan_joint: 0.0
  shoulder_lift_joint: -1.2
  elbow_joint: 1.5
  wrist_1_joint: -1.9
  wrist_2_joint: -1.5708
  wrist_3_joint: 0.0
limits: urdf
# Link pairs left out of the self-collision check beyond the UR5's SRDF: the thumb's rotation
# link sits inside the palm's collision box by construction (10 mm at every posture).
disabled_collisions:
  - [palm_link, link_13.0]
