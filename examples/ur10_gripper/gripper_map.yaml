# The grasp map of the parallel gripper in gripper.urdf: every grasp type becomes a two-jaw
# grasp across the object's span; all but the two-finger pinch are approximated, and say how.
format: lfo-grasp-map
version: 1
hand: parallel_gripper
joints: [finger_left_joint, finger_right_joint]
tips: {thumb: finger_left, index: finger_right}
# The grasp frame: gripper_tcp, between the pads. The jaws close along its y axis; z points
# out of the gripper, so the approach ("normal" and "fingers") is +z; x is across the jaws.
frame: {link: gripper_tcp, palm: [0, 0, 0], normal: [0, 0, 1], fingers: [0, 0, 1], across: [1, 0, 0],
        pads: [0, 0, 0], max_aperture: 0.08}
# The links that may touch the object once it is grasped (everything else must keep clear).
contact_links: [gripper_base, finger_left, finger_right]
rest: {finger_left_joint: 0.04, finger_right_joint: 0.04}
grasps:
  prismatic_2_finger: &jaws
    contact: pads
    fingers: [thumb, index]
    aperture: [0.0, 0.08]           # jaw opening = object span (each finger moves span / 2)
    grasp: {finger_left_joint: 0.0, finger_right_joint: 0.0}
    grasp_wide: {finger_left_joint: 0.04, finger_right_joint: 0.04}
    pregrasp: {finger_left_joint: 0.04, finger_right_joint: 0.04}
    efforts: {finger_left_joint: 30.0, finger_right_joint: 30.0}   # N per jaw
  large_diameter: {<<: *jaws, approximated: "palm wrap: two jaws across the diameter"}
  small_diameter: {<<: *jaws, approximated: "palm wrap: two jaws across the diameter"}
  medium_wrap: {<<: *jaws, approximated: "palm wrap: two jaws across the diameter"}
  adducted_thumb: {<<: *jaws, approximated: "hook-like wrap: two jaws across the handle"}
  prismatic_4_finger: {<<: *jaws, approximated: "four-finger pinch: one jaw stands for the fingers"}
  prismatic_3_finger: {<<: *jaws, approximated: "three-finger pinch: one jaw stands for the fingers"}
  power_disk: {<<: *jaws, approximated: "palm on a disk: two jaws across the disk"}
  power_sphere: {<<: *jaws, approximated: "palm on a sphere: two jaws across the diameter"}
  precision_sphere: {<<: *jaws, approximated: "pads around a sphere: two jaws across the diameter"}
  tripod: {<<: *jaws, approximated: "thumb, index and middle pads: two jaws"}
  extension_type: {<<: *jaws, approximated: "flat fingers under a rim: two jaws across the rim"}
  sphere_4_finger: {<<: *jaws, approximated: "four pads around a sphere: two jaws across the diameter"}
