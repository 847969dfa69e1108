# Franka Emika Panda: 7-DoF arm with its parallel gripper, from example-robot-data.
format: lfo-robot
version: 1
name: panda
description: Franka Emika Panda arm with its two-finger parallel gripper
model: panda                      # example-robot-data loader name (URDF, and SRDF for the home pose)
arm_joints: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7]
hand_joints: [panda_finger_joint1, panda_finger_joint2]   # prismatic, 0 .. 0.04 m each; finger 2 mirrors finger 1
tool_frame: panda_hand_tcp        # between the finger pads; z points out of the hand (the approach axis)
hand: panda_gripper               # grasp map in grasp_map/data/hands/
home: srdf                        # the SRDF "default" posture: the URDF's zero violates joint 4's limits
limits: urdf
