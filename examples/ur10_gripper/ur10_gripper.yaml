# Your own robot and hand: a UR10 arm (example-robot-data) with the parallel gripper of
# gripper.urdf (a file next to this one) on its flange, and the grasp map gripper_map.yaml.
# Relative paths are relative to this file.
format: lfo-robot
version: 1
name: ur10_gripper
description: Universal Robots UR10 with a two-finger parallel gripper (8 cm stroke) on tool0
model: ur10                         # the arm: example-robot-data's UR10
arm_joints: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint]
attach:
  urdf: gripper.urdf                # the hand: a URDF of your own
  parent_frame: tool0
  mount: {position: [0, 0, 0], rotation: [[1, 0, 0], [0, 1, 0], [0, 0, 1]]}   # gripper z = tool0 z
hand_joints: [finger_left_joint, finger_right_joint]
tool_frame: gripper_tcp             # between the finger pads; z out of the gripper (the approach)
hand: gripper_map.yaml              # the grasp map: grasp type -> finger opening, efforts, grasp frame
home:                               # rad: a bent elbow, away from the UR10's singular zero posture
  shoulder_pan_joint: 0.0
  shoulder_lift_joint: -1.4
  elbow_joint: 1.6
  wrist_1_joint: -1.77
  wrist_2_joint: -1.5708
  wrist_3_joint: 0.0
limits:                             # rad: the elbow bends one way only (optional; within the URDF's)
  elbow_joint: [0.0, 3.14]
