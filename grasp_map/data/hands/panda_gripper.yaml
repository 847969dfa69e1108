# Robot-hand map: the Franka Panda parallel gripper (two prismatic fingers, 0 .. 0.04 m each).
# A parallel gripper has one degree of freedom: every grasp type becomes a two-jaw grasp
# across the object's span (the jaw opening follows the object size), so all types but the
# two-finger pinch are approximated; `approximated` says how.
format: lfo-grasp-map
version: 1
hand: panda_gripper
joints: [panda_finger_joint1, panda_finger_joint2]
tips: {thumb: panda_leftfinger, index: panda_rightfinger}
# The hand frame: panda_hand_tcp, between the finger pads. The jaws close along its y axis;
# z points out of the hand (the approach); both "normal" and "fingers" are the approach.
frame: {link: panda_hand_tcp, palm: [0, 0, 0], normal: [0, 0, 1], fingers: [0, 0, 1], across: [1, 0, 0],
        pads: [0, 0, 0], max_aperture: 0.08}
# The links that may touch the object once it is grasped (everything else must keep clear).
contact_links: [panda_hand, panda_leftfinger, panda_rightfinger]
rest: {panda_finger_joint1: 0.04, panda_finger_joint2: 0.04}
variation: 0.0
# The squeeze the planner tries (times each grasp's 20 N per jaw) where the simulated grasp does
# not hold: 70 N, the Franka Hand's continuous grasping force (its data sheet), for a heavy box
# turning in the jaws; 10, 5 and 2 N for a thin, light handle that a firm squeeze pushes down
# (check-map: the bleach bottle's sphere grasp and the household hammer hold at 70 N, the
# spoon's pinches at 5 N, the fork's at 2 N; carried, the spoon at 10 N).
effort_scales: [1.0, 3.5, 0.5, 0.25, 0.1]
grasps:
  large_diameter: &jaws
    contact: pads
    fingers: [thumb, index]
    aperture: [0.0, 0.08]          # jaw opening = object span (each finger moves span / 2)
    grasp: {panda_finger_joint1: 0.0, panda_finger_joint2: 0.0}
    grasp_wide: {panda_finger_joint1: 0.04, panda_finger_joint2: 0.04}
    pregrasp: {panda_finger_joint1: 0.04, panda_finger_joint2: 0.04}
    efforts: {panda_finger_joint1: 20.0, panda_finger_joint2: 20.0}   # N, squeezing force per jaw
    approximated: "palm wrap: two jaws across the diameter, no palm contact, no finger wrap"
  small_diameter:
    <<: *jaws
    approximated: "palm wrap: two jaws across the diameter, no palm contact, no finger wrap"
  medium_wrap:
    <<: *jaws
    approximated: "palm wrap: two jaws across the diameter, no palm contact, no finger wrap"
  adducted_thumb:
    <<: *jaws
    approximated: "hook-like wrap: two jaws across the handle; the adducted thumb has no counterpart"
  prismatic_4_finger:
    <<: *jaws
    approximated: "four-finger pad pinch: one jaw stands for the four fingers"
  prismatic_3_finger:
    <<: *jaws
    approximated: "three-finger pad pinch: one jaw stands for the three fingers"
  prismatic_2_finger:
    <<: *jaws
    approximated: null             # a two-finger pad pinch is what a parallel gripper does
  power_disk:
    <<: *jaws
    approximated: "palm on a disk: two jaws across the disk, no palm contact"
  power_sphere:
    <<: *jaws
    approximated: "palm on a sphere: two jaws across the diameter, no palm contact"
  precision_sphere:
    <<: *jaws
    approximated: "five pads around a sphere: two jaws across the diameter"
  tripod:
    <<: *jaws
    approximated: "thumb, index and middle pads: two jaws"
  extension_type:
    <<: *jaws
    approximated: "flat fingers under a rim, thumb on top: two jaws across the rim"
  sphere_4_finger:
    <<: *jaws
    approximated: "four pads around a sphere: two jaws across the diameter"
