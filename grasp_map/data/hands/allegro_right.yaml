# Robot-hand map: the Wonik Allegro right hand (16 DoF: index 0-3, middle 4-7, ring 8-11,
# thumb 12-15; joints 0/4/8 spread the fingers, 1-3/5-7/9-11 flex them, 12 turns the thumb
# into opposition, 13 swings it, 14-15 flex it). Radians. The hand has three fingers and a
# thumb: types that use the little finger are approximated by the ring finger.
format: lfo-grasp-map
version: 1
hand: allegro_right
joints: [joint_0.0, joint_1.0, joint_2.0, joint_3.0, joint_4.0, joint_5.0, joint_6.0, joint_7.0,
         joint_8.0, joint_9.0, joint_10.0, joint_11.0, joint_12.0, joint_13.0, joint_14.0, joint_15.0]
tips: {index: link_3.0_tip, middle: link_7.0_tip, ring: link_11.0_tip, thumb: link_15.0_tip}
# The hand frame: palm_link. The palm surface centre is at (0.011, 0, -0.0475) in palm_link;
# x points out of the palm, z toward the fingertips, y toward the thumb side.
# The pads point (where a pinch holds the object) is where the opposed thumb's tip (joint_12.0
# 1.23, 13.0 0.1, 14.0 0.53, 15.0 1.2, the sphere grasps' thumb) meets the fingers' closing arc.
frame: {link: palm_link, palm: [0.011, 0.0, -0.0475], normal: [1, 0, 0], fingers: [0, 0, 1], across: [0, 1, 0],
        pads: [0.085, 0.035, 0.04], max_aperture: 0.12}
# The links that may touch the object once it is grasped (everything else must keep clear).
contact_links: [palm_link, link_0.0, link_1.0, link_2.0, link_3.0, link_4.0, link_5.0, link_6.0, link_7.0, link_8.0, link_9.0, link_10.0, link_11.0, link_12.0, link_13.0, link_14.0, link_15.0, link_3.0_tip, link_7.0_tip, link_11.0_tip, link_15.0_tip]
rest: {joint_12.0: 0.6}
# Efforts: every flexing joint at 0.7 N m, the joint torque Wonik publishes for the hand (the
# URDF's effort 15 is no real limit); the physics check clamps its finger servos to these.
variation: 0.0
# Palm grasps hold the object 5 cm from the palm centre toward the fingers, across the finger
# bases as a human power grasp does: against the palm centre the fingers curl shut beyond the
# object and the thumb meets its side on the way in (check-map: 4 cm and more lift the can, the
# cracker box and the bleach bottle in physics; 4.5-6 cm also the glass cleaner and the pitcher).
grasps:
  large_diameter:
    contact: palm
    object_offset: [0.05, 0, 0]
    fingers: [thumb, index, middle, ring]
    aperture: [0.06, 0.11]
    grasp: {joint_1.0: 0.9, joint_2.0: 0.9, joint_3.0: 0.7, joint_5.0: 0.9, joint_6.0: 0.9, joint_7.0: 0.7,
            joint_9.0: 0.9, joint_10.0: 0.9, joint_11.0: 0.7, joint_12.0: 1.3, joint_13.0: 0.4, joint_14.0: 0.7, joint_15.0: 0.7}
    grasp_wide: {joint_1.0: 0.5, joint_2.0: 0.6, joint_3.0: 0.5, joint_5.0: 0.5, joint_6.0: 0.6, joint_7.0: 0.5,
                 joint_9.0: 0.5, joint_10.0: 0.6, joint_11.0: 0.5, joint_12.0: 1.2, joint_13.0: 0.2, joint_14.0: 0.4, joint_15.0: 0.4}
    pregrasp: {joint_12.0: 1.0}
    efforts: {joint_1.0: 0.7, joint_2.0: 0.7, joint_3.0: 0.7, joint_5.0: 0.7, joint_6.0: 0.7, joint_7.0: 0.7, joint_9.0: 0.7, joint_10.0: 0.7, joint_11.0: 0.7, joint_13.0: 0.7, joint_14.0: 0.7, joint_15.0: 0.7}
    approximated: "three fingers wrap where a human uses four"
  small_diameter:
    contact: palm
    object_offset: [0.05, 0, 0]
    fingers: [thumb, index, middle, ring]
    aperture: [0.015, 0.04]
    grasp: {joint_1.0: 1.4, joint_2.0: 1.5, joint_3.0: 1.2, joint_5.0: 1.4, joint_6.0: 1.5, joint_7.0: 1.2,
            joint_9.0: 1.4, joint_10.0: 1.5, joint_11.0: 1.2, joint_12.0: 1.35, joint_13.0: 0.8, joint_14.0: 1.0, joint_15.0: 1.0}
    grasp_wide: {joint_1.0: 1.1, joint_2.0: 1.2, joint_3.0: 1.0, joint_5.0: 1.1, joint_6.0: 1.2, joint_7.0: 1.0,
                 joint_9.0: 1.1, joint_10.0: 1.2, joint_11.0: 1.0, joint_13.0: 0.6}
    pregrasp: {joint_12.0: 1.0}
    efforts: {joint_1.0: 0.7, joint_2.0: 0.7, joint_3.0: 0.7, joint_5.0: 0.7, joint_6.0: 0.7, joint_7.0: 0.7, joint_9.0: 0.7, joint_10.0: 0.7, joint_11.0: 0.7, joint_13.0: 0.7, joint_14.0: 0.7, joint_15.0: 0.7}
    approximated: "three fingers wrap where a human uses four"
  medium_wrap:
    contact: palm
    object_offset: [0.05, 0, 0]
    fingers: [thumb, index, middle, ring]
    aperture: [0.03, 0.07]
    grasp: {joint_1.0: 1.2, joint_2.0: 1.2, joint_3.0: 0.9, joint_5.0: 1.2, joint_6.0: 1.2, joint_7.0: 0.9,
            joint_9.0: 1.2, joint_10.0: 1.2, joint_11.0: 0.9, joint_12.0: 1.3, joint_13.0: 0.6, joint_14.0: 0.8, joint_15.0: 0.8}
    grasp_wide: {joint_1.0: 0.9, joint_2.0: 0.9, joint_3.0: 0.7, joint_5.0: 0.9, joint_6.0: 0.9, joint_7.0: 0.7,
                 joint_9.0: 0.9, joint_10.0: 0.9, joint_11.0: 0.7, joint_13.0: 0.4}
    pregrasp: {joint_12.0: 1.0}
    efforts: {joint_1.0: 0.7, joint_2.0: 0.7, joint_3.0: 0.7, joint_5.0: 0.7, joint_6.0: 0.7, joint_7.0: 0.7, joint_9.0: 0.7, joint_10.0: 0.7, joint_11.0: 0.7, joint_13.0: 0.7, joint_14.0: 0.7, joint_15.0: 0.7}
    approximated: "three fingers wrap where a human uses four"
  adducted_thumb:
    contact: palm
    object_offset: [0.05, 0, 0]
    fingers: [index, middle, ring]
    aperture: [0.015, 0.04]
    grasp: {joint_1.0: 1.3, joint_2.0: 1.4, joint_3.0: 1.1, joint_5.0: 1.3, joint_6.0: 1.4, joint_7.0: 1.1,
            joint_9.0: 1.3, joint_10.0: 1.4, joint_11.0: 1.1, joint_12.0: 0.3, joint_13.0: 0.0, joint_14.0: 0.2, joint_15.0: 0.2}
    grasp_wide: {joint_1.0: 1.0, joint_2.0: 1.1, joint_3.0: 0.9, joint_5.0: 1.0, joint_6.0: 1.1, joint_7.0: 0.9,
                 joint_9.0: 1.0, joint_10.0: 1.1, joint_11.0: 0.9}
    efforts: {joint_1.0: 0.7, joint_2.0: 0.7, joint_3.0: 0.7, joint_5.0: 0.7, joint_6.0: 0.7, joint_7.0: 0.7, joint_9.0: 0.7, joint_10.0: 0.7, joint_11.0: 0.7, joint_13.0: 0.7, joint_14.0: 0.7, joint_15.0: 0.7}
    approximated: "three fingers hook where a human uses four; the thumb rests unopposed beside the index"
  # Pinches are fingertip pinches with the palm facing the object (from above for a thing on
  # the table): the fingers straight out of the palm (joint 1 at 1.45-1.6 rad), the thumb
  # reaching to their height 3-4 mm nearer the palm, so that the 12 mm fingertip spheres are
  # the hand's lowest points; the object sits between the tips (object_offset: 12 cm out of the
  # palm, 5.5 cm back toward the wrist), the fingers closing toward the thumb along the palm,
  # every tip rising as it closes (searched by forward kinematics on the URDF). Handles under
  # about 8 mm high (fork, spoon) are touched but slip out: the tips' spheres meet them only
  # at their top edges. The pinches that reached for an edge along straight open fingers put
  # those fingers 25-50 mm into the table.
  prismatic_4_finger:
    contact: pads
    object_offset: [-0.055, 0.0105, 0.035]
    fingers: [thumb, index, middle, ring]
    aperture: [0.004, 0.04]
    grasp: {joint_0.0: 0.0, joint_1.0: 1.6, joint_2.0: 0.2, joint_3.0: 0.0, joint_4.0: 0.0, joint_5.0: 1.6, joint_6.0: 0.2, joint_7.0: 0.0,
            joint_8.0: 0.0, joint_9.0: 1.6, joint_10.0: 0.2, joint_11.0: 0.0, joint_12.0: 1.3, joint_13.0: 0.2, joint_14.0: 0.4, joint_15.0: 0.4}
    grasp_wide: {joint_0.0: 0.0, joint_1.0: 1.5, joint_2.0: 0.1, joint_3.0: 0.0, joint_4.0: 0.0, joint_5.0: 1.5, joint_6.0: 0.1, joint_7.0: 0.0,
            joint_8.0: 0.0, joint_9.0: 1.5, joint_10.0: 0.1, joint_11.0: 0.0, joint_12.0: 1.3, joint_13.0: 0.2, joint_14.0: 0.0, joint_15.0: 0.9}
    pregrasp: {joint_0.0: 0.0, joint_1.0: 1.45, joint_2.0: 0.1, joint_3.0: 0.0, joint_4.0: 0.0, joint_5.0: 1.45, joint_6.0: 0.1, joint_7.0: 0.0,
            joint_8.0: 0.0, joint_9.0: 1.45, joint_10.0: 0.1, joint_11.0: 0.0, joint_12.0: 1.3, joint_13.0: 0.2, joint_14.0: -0.1, joint_15.0: 1.0}
    efforts: {joint_1.0: 0.7, joint_2.0: 0.7, joint_3.0: 0.7, joint_5.0: 0.7, joint_6.0: 0.7, joint_7.0: 0.7, joint_9.0: 0.7, joint_10.0: 0.7, joint_11.0: 0.7, joint_13.0: 0.7, joint_14.0: 0.7, joint_15.0: 0.7}
    approximated: "three fingertips oppose the thumb where a human uses four finger pads"
  prismatic_3_finger:
    contact: pads
    object_offset: [-0.055, 0.0105, 0.035]
    fingers: [thumb, index, middle, ring]
    aperture: [0.004, 0.04]
    grasp: {joint_0.0: 0.0, joint_1.0: 1.6, joint_2.0: 0.2, joint_3.0: 0.0, joint_4.0: 0.0, joint_5.0: 1.6, joint_6.0: 0.2, joint_7.0: 0.0,
            joint_8.0: 0.0, joint_9.0: 1.6, joint_10.0: 0.2, joint_11.0: 0.0, joint_12.0: 1.3, joint_13.0: 0.2, joint_14.0: 0.4, joint_15.0: 0.4}
    grasp_wide: {joint_0.0: 0.0, joint_1.0: 1.5, joint_2.0: 0.1, joint_3.0: 0.0, joint_4.0: 0.0, joint_5.0: 1.5, joint_6.0: 0.1, joint_7.0: 0.0,
            joint_8.0: 0.0, joint_9.0: 1.5, joint_10.0: 0.1, joint_11.0: 0.0, joint_12.0: 1.3, joint_13.0: 0.2, joint_14.0: 0.0, joint_15.0: 0.9}
    pregrasp: {joint_0.0: 0.0, joint_1.0: 1.45, joint_2.0: 0.1, joint_3.0: 0.0, joint_4.0: 0.0, joint_5.0: 1.45, joint_6.0: 0.1, joint_7.0: 0.0,
            joint_8.0: 0.0, joint_9.0: 1.45, joint_10.0: 0.1, joint_11.0: 0.0, joint_12.0: 1.3, joint_13.0: 0.2, joint_14.0: -0.1, joint_15.0: 1.0}
    efforts: {joint_1.0: 0.7, joint_2.0: 0.7, joint_3.0: 0.7, joint_5.0: 0.7, joint_6.0: 0.7, joint_7.0: 0.7, joint_9.0: 0.7, joint_10.0: 0.7, joint_11.0: 0.7, joint_13.0: 0.7, joint_14.0: 0.7, joint_15.0: 0.7}
    approximated: "fingertips oppose the thumb where a human uses the finger pads"
  prismatic_2_finger:
    contact: pads
    object_offset: [-0.055, 0.0105, 0.035]
    fingers: [thumb, index, middle]
    aperture: [0.004, 0.04]
    grasp: {joint_0.0: 0.0, joint_1.0: 1.6, joint_2.0: 0.2, joint_3.0: 0.0, joint_4.0: 0.0, joint_5.0: 1.6, joint_6.0: 0.2, joint_7.0: 0.0,
            joint_8.0: 0.0, joint_9.0: 1.5, joint_10.0: 1.6, joint_11.0: 1.2, joint_12.0: 1.3, joint_13.0: 0.2, joint_14.0: 0.4, joint_15.0: 0.4}
    grasp_wide: {joint_0.0: 0.0, joint_1.0: 1.5, joint_2.0: 0.1, joint_3.0: 0.0, joint_4.0: 0.0, joint_5.0: 1.5, joint_6.0: 0.1, joint_7.0: 0.0,
            joint_8.0: 0.0, joint_9.0: 1.5, joint_10.0: 1.6, joint_11.0: 1.2, joint_12.0: 1.3, joint_13.0: 0.2, joint_14.0: 0.0, joint_15.0: 0.9}
    pregrasp: {joint_0.0: 0.0, joint_1.0: 1.45, joint_2.0: 0.1, joint_3.0: 0.0, joint_4.0: 0.0, joint_5.0: 1.45, joint_6.0: 0.1, joint_7.0: 0.0,
            joint_8.0: 0.0, joint_9.0: 1.5, joint_10.0: 1.6, joint_11.0: 1.2, joint_12.0: 1.3, joint_13.0: 0.2, joint_14.0: -0.1, joint_15.0: 1.0}
    efforts: {joint_1.0: 0.7, joint_2.0: 0.7, joint_3.0: 0.7, joint_5.0: 0.7, joint_6.0: 0.7, joint_7.0: 0.7, joint_9.0: 0.7, joint_10.0: 0.7, joint_11.0: 0.7, joint_13.0: 0.7, joint_14.0: 0.7, joint_15.0: 0.7}
    approximated: "fingertips oppose the thumb where a human uses the finger pads; the ring finger curled away"
  power_disk:
    # Like the power sphere: the fingertips and thumb close on the object's rim short of the
    # palm. Against the palm from above the fingers curl past a 28 mm box to the table
    # (check-map: the gelatin box closed without touching); this way it lifts.
    contact: pads
    fingers: [thumb, index, middle, ring]
    aperture: [0.05, 0.12]
    grasp: {joint_0.0: 0.3, joint_1.0: 0.8, joint_2.0: 0.9, joint_3.0: 0.6, joint_5.0: 0.8, joint_6.0: 0.9, joint_7.0: 0.6,
            joint_8.0: -0.3, joint_9.0: 0.8, joint_10.0: 0.9, joint_11.0: 0.6, joint_12.0: 1.1, joint_13.0: 0.2, joint_14.0: 0.6, joint_15.0: 0.6}
    grasp_wide: {joint_1.0: 0.4, joint_2.0: 0.6, joint_5.0: 0.4, joint_6.0: 0.6, joint_9.0: 0.4, joint_10.0: 0.6, joint_13.0: 0.0}
    efforts: {joint_1.0: 0.7, joint_2.0: 0.7, joint_3.0: 0.7, joint_5.0: 0.7, joint_6.0: 0.7, joint_7.0: 0.7, joint_9.0: 0.7, joint_10.0: 0.7, joint_11.0: 0.7, joint_13.0: 0.7, joint_14.0: 0.7, joint_15.0: 0.7}
    approximated: "three spread fingertips and the thumb close on the rim short of the palm, where a human spreads four fingers with the palm on the disk"
  power_sphere:
    # Fingertips and thumb enclose the object short of the palm: against the palm (the human
    # power sphere) the fingers, 15 cm long, reach the table beyond a fruit before they wrap it
    # (check-map with palm contact from above: the apple closed without touching, the peach met
    # the open thumb's tip on the table, the pear the palm on the way down; none lifted).
    # Curled further than sphere_4_finger (and its thumb swung in further), so it squeezes harder.
    contact: pads
    fingers: [thumb, index, middle, ring]
    aperture: [0.04, 0.10]
    grasp: {joint_0.0: 0.2, joint_1.0: 0.9, joint_2.0: 1.0, joint_3.0: 0.8, joint_5.0: 0.9, joint_6.0: 1.0, joint_7.0: 0.8,
            joint_8.0: -0.2, joint_9.0: 0.9, joint_10.0: 1.0, joint_11.0: 0.8, joint_12.0: 1.3, joint_13.0: 0.3, joint_14.0: 0.6, joint_15.0: 1.2}
    grasp_wide: {joint_1.0: 0.45, joint_2.0: 0.6, joint_5.0: 0.45, joint_6.0: 0.6, joint_9.0: 0.45, joint_10.0: 0.6, joint_13.0: 0.3}
    efforts: {joint_1.0: 0.7, joint_2.0: 0.7, joint_3.0: 0.7, joint_5.0: 0.7, joint_6.0: 0.7, joint_7.0: 0.7, joint_9.0: 0.7, joint_10.0: 0.7, joint_11.0: 0.7, joint_13.0: 0.7, joint_14.0: 0.7, joint_15.0: 0.7}
    approximated: "three fingertips and the thumb enclose the sphere short of the palm, where a human wraps four fingers and the palm around it"
  precision_sphere:
    # Closed as far as sphere_4_finger: the fingers are commanded past contact, and less curled
    # they stopped short of the 28 mm gelatin box (check-map: closed without touching).
    contact: pads
    fingers: [thumb, index, middle, ring]
    aperture: [0.04, 0.10]
    grasp: {joint_0.0: 0.25, joint_1.0: 0.75, joint_2.0: 0.9, joint_3.0: 0.7, joint_5.0: 0.75, joint_6.0: 0.9, joint_7.0: 0.7,
            joint_8.0: -0.25, joint_9.0: 0.75, joint_10.0: 0.9, joint_11.0: 0.7, joint_12.0: 1.23, joint_13.0: 0.1, joint_14.0: 0.53, joint_15.0: 1.2}
    grasp_wide: {joint_1.0: 0.3, joint_2.0: 0.5, joint_5.0: 0.3, joint_6.0: 0.5, joint_9.0: 0.3, joint_10.0: 0.5, joint_13.0: 0.2}
    efforts: {joint_1.0: 0.7, joint_2.0: 0.7, joint_3.0: 0.7, joint_5.0: 0.7, joint_6.0: 0.7, joint_7.0: 0.7, joint_9.0: 0.7, joint_10.0: 0.7, joint_11.0: 0.7, joint_13.0: 0.7, joint_14.0: 0.7, joint_15.0: 0.7}
    approximated: "four pads where a human uses five"
  tripod:
    contact: pads
    object_offset: [-0.055, 0.0105, 0.035]
    fingers: [thumb, index, middle]
    aperture: [0.004, 0.03]
    grasp: {joint_0.0: 0.0, joint_1.0: 1.6, joint_2.0: 0.2, joint_3.0: 0.0, joint_4.0: 0.0, joint_5.0: 1.6, joint_6.0: 0.2, joint_7.0: 0.0,
            joint_8.0: 0.0, joint_9.0: 1.5, joint_10.0: 1.6, joint_11.0: 1.2, joint_12.0: 1.3, joint_13.0: 0.2, joint_14.0: 0.4, joint_15.0: 0.4}
    grasp_wide: {joint_0.0: 0.0, joint_1.0: 1.5, joint_2.0: 0.1, joint_3.0: 0.0, joint_4.0: 0.0, joint_5.0: 1.5, joint_6.0: 0.1, joint_7.0: 0.0,
            joint_8.0: 0.0, joint_9.0: 1.5, joint_10.0: 1.6, joint_11.0: 1.2, joint_12.0: 1.3, joint_13.0: 0.2, joint_14.0: 0.0, joint_15.0: 0.9}
    pregrasp: {joint_0.0: 0.0, joint_1.0: 1.45, joint_2.0: 0.1, joint_3.0: 0.0, joint_4.0: 0.0, joint_5.0: 1.45, joint_6.0: 0.1, joint_7.0: 0.0,
            joint_8.0: 0.0, joint_9.0: 1.5, joint_10.0: 1.6, joint_11.0: 1.2, joint_12.0: 1.3, joint_13.0: 0.2, joint_14.0: -0.1, joint_15.0: 1.0}
    efforts: {joint_1.0: 0.7, joint_2.0: 0.7, joint_3.0: 0.7, joint_5.0: 0.7, joint_6.0: 0.7, joint_7.0: 0.7, joint_9.0: 0.7, joint_10.0: 0.7, joint_11.0: 0.7, joint_13.0: 0.7, joint_14.0: 0.7, joint_15.0: 0.7}
    approximated: "the index and middle tips side by side oppose the thumb; the ring finger curled away"
  extension_type:
    contact: pads
    object_approach: fingers
    fingers: [thumb, index, middle, ring]
    aperture: [0.005, 0.05]
    grasp: {joint_1.0: 0.25, joint_2.0: 0.05, joint_3.0: 0.05, joint_5.0: 0.25, joint_6.0: 0.05, joint_7.0: 0.05,
            joint_9.0: 0.25, joint_10.0: 0.05, joint_11.0: 0.05, joint_12.0: 1.25, joint_13.0: 0.3, joint_14.0: 0.2, joint_15.0: 0.2}
    efforts: {joint_1.0: 0.7, joint_2.0: 0.7, joint_3.0: 0.7, joint_5.0: 0.7, joint_6.0: 0.7, joint_7.0: 0.7, joint_9.0: 0.7, joint_10.0: 0.7, joint_11.0: 0.7, joint_13.0: 0.7, joint_14.0: 0.7, joint_15.0: 0.7}
    approximated: "three flat fingers under the rim where a human uses four"
  sphere_4_finger:
    contact: pads
    fingers: [thumb, index, middle, ring]
    aperture: [0.04, 0.10]
    grasp: {joint_0.0: 0.2, joint_1.0: 0.75, joint_2.0: 0.9, joint_3.0: 0.7, joint_5.0: 0.75, joint_6.0: 0.9, joint_7.0: 0.7,
            joint_8.0: -0.2, joint_9.0: 0.75, joint_10.0: 0.9, joint_11.0: 0.7, joint_12.0: 1.23, joint_13.0: 0.1, joint_14.0: 0.53, joint_15.0: 1.2}
    grasp_wide: {joint_1.0: 0.45, joint_2.0: 0.6, joint_5.0: 0.45, joint_6.0: 0.6, joint_9.0: 0.45, joint_10.0: 0.6, joint_13.0: 0.3}
    efforts: {joint_1.0: 0.7, joint_2.0: 0.7, joint_3.0: 0.7, joint_5.0: 0.7, joint_6.0: 0.7, joint_7.0: 0.7, joint_9.0: 0.7, joint_10.0: 0.7, joint_11.0: 0.7, joint_13.0: 0.7, joint_14.0: 0.7, joint_15.0: 0.7}
