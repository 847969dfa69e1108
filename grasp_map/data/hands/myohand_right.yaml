# Human hand map: the MyoHand right hand (myo-sim) in each of the 13 grasp types.
# Used by the synthetic renderer; the same format as the robot-hand maps.
# Joint values in radians. MyoHand signs: finger flexion +; thumb cmc_flexion - toward the
# palm, cmc_abduction + palmar abduction, mp/ip_flexion - flexion; mcp2_abduction + spreads
# the index away from the middle finger, mcp4/5_abduction - spread the ring/little finger;
# pro_sup_r + pronates (palm down at about +1.5), flexion_r + flexes the wrist toward the palm.
format: lfo-grasp-map
version: 1
hand: myohand_right
joints: [pro_sup_r, deviation_r, flexion_r, cmc_flexion_r, cmc_abduction_r, mp_flexion_r, ip_flexion_r,
         mcp2_flexion_r, mcp2_abduction_r, pm2_flexion_r, md2_flexion_r,
         mcp3_flexion_r, mcp3_abduction_r, pm3_flexion_r, md3_flexion_r,
         mcp4_flexion_r, mcp4_abduction_r, pm4_flexion_r, md4_flexion_r,
         mcp5_flexion_r, mcp5_abduction_r, pm5_flexion_r, md5_flexion_r]
tips: {thumb: THtip_r, index: IFtip_r, middle: MFtip_r, ring: RFtip_r, little: LFtip_r}
# The open hand: thumb abducted, fingers nearly straight. Fingers close from here (or from a
# grasp's own pregrasp) toward the grasp posture until they touch the object.
rest: {cmc_flexion_r: 0.5, cmc_abduction_r: 0.15,
       mcp2_flexion_r: 0.1, mcp3_flexion_r: 0.1, mcp4_flexion_r: 0.1, mcp5_flexion_r: 0.1,
       pm2_flexion_r: 0.1, pm3_flexion_r: 0.1, pm4_flexion_r: 0.1, pm5_flexion_r: 0.1}
variation: 0.035
grasps:
  large_diameter:
    contact: palm
    object_offset: [0.02, 0, 0]
    object_tilt: 30
    fingers: [thumb, index, middle, ring, little]
    aperture: [0.06, 0.11]
    grasp: {cmc_flexion_r: -0.75, cmc_abduction_r: 0.6, mp_flexion_r: -0.4, ip_flexion_r: -0.5,
            mcp2_flexion_r: 0.75, pm2_flexion_r: 0.95, md2_flexion_r: 0.6,
            mcp3_flexion_r: 0.75, pm3_flexion_r: 0.95, md3_flexion_r: 0.6,
            mcp4_flexion_r: 0.75, pm4_flexion_r: 0.95, md4_flexion_r: 0.6,
            mcp5_flexion_r: 0.8, pm5_flexion_r: 0.95, md5_flexion_r: 0.6}
    grasp_wide: {cmc_flexion_r: -0.1, cmc_abduction_r: 0.7, mp_flexion_r: -0.1, ip_flexion_r: -0.1,
                 mcp2_flexion_r: 0.45, pm2_flexion_r: 0.6, md2_flexion_r: 0.35,
                 mcp3_flexion_r: 0.45, pm3_flexion_r: 0.6, md3_flexion_r: 0.35,
                 mcp4_flexion_r: 0.45, pm4_flexion_r: 0.6, md4_flexion_r: 0.35,
                 mcp5_flexion_r: 0.5, pm5_flexion_r: 0.6, md5_flexion_r: 0.35}
    wrist: {pro_sup_r: [-0.3, 0.4], deviation_r: [-0.1, 0.2], flexion_r: [-0.2, 0.2]}
  small_diameter:
    contact: palm
    object_offset: [0.02, 0, 0]
    object_tilt: 30
    fingers: [thumb, index, middle, ring, little]
    aperture: [0.01, 0.035]
    grasp: {cmc_flexion_r: -0.7, cmc_abduction_r: 0.25, mp_flexion_r: -0.6, ip_flexion_r: -0.7,
            mcp2_flexion_r: 1.2, pm2_flexion_r: 1.5, md2_flexion_r: 1.0,
            mcp3_flexion_r: 1.2, pm3_flexion_r: 1.5, md3_flexion_r: 1.0,
            mcp4_flexion_r: 1.25, pm4_flexion_r: 1.5, md4_flexion_r: 1.0,
            mcp5_flexion_r: 1.3, pm5_flexion_r: 1.5, md5_flexion_r: 1.0}
    grasp_wide: {mcp2_flexion_r: 1.0, pm2_flexion_r: 1.3, md2_flexion_r: 0.85,
                 mcp3_flexion_r: 1.0, pm3_flexion_r: 1.3, md3_flexion_r: 0.85,
                 mcp4_flexion_r: 1.05, pm4_flexion_r: 1.3, md4_flexion_r: 0.85,
                 mcp5_flexion_r: 1.1, pm5_flexion_r: 1.3, md5_flexion_r: 0.85}
    wrist: {pro_sup_r: [-0.3, 0.4], deviation_r: [-0.1, 0.2], flexion_r: [-0.2, 0.2]}
  medium_wrap:
    contact: palm
    object_offset: [0.02, 0, 0]
    object_tilt: 30
    fingers: [thumb, index, middle, ring, little]
    aperture: [0.03, 0.07]
    grasp: {cmc_flexion_r: -0.55, cmc_abduction_r: 0.45, mp_flexion_r: -0.45, ip_flexion_r: -0.5,
            mcp2_flexion_r: 1.0, pm2_flexion_r: 1.25, md2_flexion_r: 0.8,
            mcp3_flexion_r: 1.0, pm3_flexion_r: 1.25, md3_flexion_r: 0.8,
            mcp4_flexion_r: 1.0, pm4_flexion_r: 1.25, md4_flexion_r: 0.8,
            mcp5_flexion_r: 1.05, pm5_flexion_r: 1.25, md5_flexion_r: 0.8}
    grasp_wide: {cmc_flexion_r: -0.3, cmc_abduction_r: 0.6, mp_flexion_r: -0.25, ip_flexion_r: -0.3,
                 mcp2_flexion_r: 0.75, pm2_flexion_r: 0.95, md2_flexion_r: 0.65,
                 mcp3_flexion_r: 0.75, pm3_flexion_r: 0.95, md3_flexion_r: 0.65,
                 mcp4_flexion_r: 0.75, pm4_flexion_r: 0.95, md4_flexion_r: 0.65,
                 mcp5_flexion_r: 0.8, pm5_flexion_r: 0.95, md5_flexion_r: 0.65}
    wrist: {pro_sup_r: [-0.3, 0.4], deviation_r: [-0.1, 0.2], flexion_r: [-0.2, 0.2]}
  adducted_thumb:
    contact: palm
    object_offset: [0.02, 0, 0]
    object_tilt: 20
    fingers: [index, middle, ring, little]
    aperture: [0.01, 0.04]
    grasp: {cmc_flexion_r: 0.15, cmc_abduction_r: -0.35, mp_flexion_r: 0.0, ip_flexion_r: -0.1,
            mcp2_flexion_r: 1.1, pm2_flexion_r: 1.4, md2_flexion_r: 0.9,
            mcp3_flexion_r: 1.1, pm3_flexion_r: 1.4, md3_flexion_r: 0.9,
            mcp4_flexion_r: 1.15, pm4_flexion_r: 1.4, md4_flexion_r: 0.9,
            mcp5_flexion_r: 1.2, pm5_flexion_r: 1.4, md5_flexion_r: 0.9}
    grasp_wide: {mcp2_flexion_r: 0.9, pm2_flexion_r: 1.15, md2_flexion_r: 0.75,
                 mcp3_flexion_r: 0.9, pm3_flexion_r: 1.15, md3_flexion_r: 0.75,
                 mcp4_flexion_r: 0.95, pm4_flexion_r: 1.15, md4_flexion_r: 0.75,
                 mcp5_flexion_r: 1.0, pm5_flexion_r: 1.15, md5_flexion_r: 0.75}
    pregrasp: {cmc_flexion_r: 0.25, cmc_abduction_r: -0.3}
    wrist: {pro_sup_r: [0.2, 1.0], deviation_r: [-0.1, 0.2], flexion_r: [-0.2, 0.2]}
  prismatic_4_finger:
    contact: pads
    object_approach: fingers
    fingers: [thumb, index, middle, ring, little]
    aperture: [0.005, 0.05]
    grasp: {cmc_flexion_r: -0.6, cmc_abduction_r: 0.7, mp_flexion_r: -0.2, ip_flexion_r: -0.2,
            mcp2_flexion_r: 0.75, pm2_flexion_r: 0.35, md2_flexion_r: 0.2,
            mcp3_flexion_r: 0.75, pm3_flexion_r: 0.35, md3_flexion_r: 0.2,
            mcp4_flexion_r: 0.75, pm4_flexion_r: 0.35, md4_flexion_r: 0.2,
            mcp5_flexion_r: 0.75, pm5_flexion_r: 0.35, md5_flexion_r: 0.2}
    grasp_wide: {mcp2_flexion_r: 0.55, mcp3_flexion_r: 0.55, mcp4_flexion_r: 0.55, mcp5_flexion_r: 0.55}
    wrist: {pro_sup_r: [1.0, 1.5], deviation_r: [-0.1, 0.2], flexion_r: [0.0, 0.4]}
  prismatic_3_finger:
    contact: pads
    object_approach: fingers
    fingers: [thumb, index, middle, ring]
    aperture: [0.005, 0.05]
    grasp: {cmc_flexion_r: -0.6, cmc_abduction_r: 0.7, mp_flexion_r: -0.2, ip_flexion_r: -0.2,
            mcp2_flexion_r: 0.75, pm2_flexion_r: 0.35, md2_flexion_r: 0.2,
            mcp3_flexion_r: 0.75, pm3_flexion_r: 0.35, md3_flexion_r: 0.2,
            mcp4_flexion_r: 0.75, pm4_flexion_r: 0.35, md4_flexion_r: 0.2,
            mcp5_flexion_r: 1.3, pm5_flexion_r: 1.45, md5_flexion_r: 0.9}
    grasp_wide: {mcp2_flexion_r: 0.55, mcp3_flexion_r: 0.55, mcp4_flexion_r: 0.55}
    wrist: {pro_sup_r: [1.0, 1.5], deviation_r: [-0.1, 0.2], flexion_r: [0.0, 0.4]}
  prismatic_2_finger:
    contact: pads
    object_approach: fingers
    fingers: [thumb, index, middle]
    aperture: [0.005, 0.05]
    grasp: {cmc_flexion_r: -0.6, cmc_abduction_r: 0.7, mp_flexion_r: -0.2, ip_flexion_r: -0.2,
            mcp2_flexion_r: 0.75, pm2_flexion_r: 0.35, md2_flexion_r: 0.2,
            mcp3_flexion_r: 0.75, pm3_flexion_r: 0.35, md3_flexion_r: 0.2,
            mcp4_flexion_r: 1.3, pm4_flexion_r: 1.45, md4_flexion_r: 0.9,
            mcp5_flexion_r: 1.3, pm5_flexion_r: 1.45, md5_flexion_r: 0.9}
    grasp_wide: {mcp2_flexion_r: 0.55, mcp3_flexion_r: 0.55}
    wrist: {pro_sup_r: [1.0, 1.5], deviation_r: [-0.1, 0.2], flexion_r: [0.0, 0.4]}
  power_disk:
    contact: palm
    object_offset: [0.01, 0, 0]
    object_tilt: 0
    fingers: [thumb, index, middle, ring, little]
    aperture: [0.05, 0.12]
    grasp: {cmc_flexion_r: -0.2, cmc_abduction_r: 0.6, mp_flexion_r: -0.2, ip_flexion_r: -0.3,
            mcp2_flexion_r: 0.55, mcp2_abduction_r: 0.25, pm2_flexion_r: 0.8, md2_flexion_r: 0.5,
            mcp3_flexion_r: 0.55, pm3_flexion_r: 0.8, md3_flexion_r: 0.5,
            mcp4_flexion_r: 0.55, mcp4_abduction_r: -0.15, pm4_flexion_r: 0.8, md4_flexion_r: 0.5,
            mcp5_flexion_r: 0.6, mcp5_abduction_r: -0.26, pm5_flexion_r: 0.8, md5_flexion_r: 0.5}
    grasp_wide: {mcp2_flexion_r: 0.3, pm2_flexion_r: 0.55, mcp3_flexion_r: 0.3, pm3_flexion_r: 0.55,
                 mcp4_flexion_r: 0.3, pm4_flexion_r: 0.55, mcp5_flexion_r: 0.35, pm5_flexion_r: 0.55,
                 cmc_flexion_r: 0.1}
    wrist: {pro_sup_r: [1.2, 1.57], deviation_r: [-0.1, 0.2], flexion_r: [0.1, 0.5]}
  power_sphere:
    contact: palm
    object_offset: [0.012, 0, 0]
    object_tilt: 0
    fingers: [thumb, index, middle, ring, little]
    aperture: [0.05, 0.10]
    grasp: {cmc_flexion_r: -0.55, cmc_abduction_r: 0.75, mp_flexion_r: -0.3, ip_flexion_r: -0.35,
            mcp2_flexion_r: 0.7, mcp2_abduction_r: 0.15, pm2_flexion_r: 0.9, md2_flexion_r: 0.6,
            mcp3_flexion_r: 0.7, pm3_flexion_r: 0.9, md3_flexion_r: 0.6,
            mcp4_flexion_r: 0.7, mcp4_abduction_r: -0.1, pm4_flexion_r: 0.9, md4_flexion_r: 0.6,
            mcp5_flexion_r: 0.75, mcp5_abduction_r: -0.2, pm5_flexion_r: 0.9, md5_flexion_r: 0.6}
    grasp_wide: {cmc_flexion_r: -0.3, mcp2_flexion_r: 0.45, pm2_flexion_r: 0.6, mcp3_flexion_r: 0.45,
                 pm3_flexion_r: 0.6, mcp4_flexion_r: 0.45, pm4_flexion_r: 0.6, mcp5_flexion_r: 0.5,
                 pm5_flexion_r: 0.6}
    wrist: {pro_sup_r: [1.1, 1.57], deviation_r: [-0.1, 0.2], flexion_r: [0.1, 0.5]}
  precision_sphere:
    contact: pads
    fingers: [thumb, index, middle, ring, little]
    aperture: [0.04, 0.10]
    grasp: {cmc_flexion_r: -0.5, cmc_abduction_r: 0.75, mp_flexion_r: -0.25, ip_flexion_r: -0.3,
            mcp2_flexion_r: 0.6, mcp2_abduction_r: 0.2, pm2_flexion_r: 0.7, md2_flexion_r: 0.5,
            mcp3_flexion_r: 0.6, pm3_flexion_r: 0.7, md3_flexion_r: 0.5,
            mcp4_flexion_r: 0.6, mcp4_abduction_r: -0.12, pm4_flexion_r: 0.7, md4_flexion_r: 0.5,
            mcp5_flexion_r: 0.65, mcp5_abduction_r: -0.25, pm5_flexion_r: 0.7, md5_flexion_r: 0.5}
    grasp_wide: {cmc_flexion_r: -0.25, mcp2_flexion_r: 0.4, pm2_flexion_r: 0.45, mcp3_flexion_r: 0.4,
                 pm3_flexion_r: 0.45, mcp4_flexion_r: 0.4, pm4_flexion_r: 0.45, mcp5_flexion_r: 0.45,
                 pm5_flexion_r: 0.45}
    wrist: {pro_sup_r: [1.1, 1.57], deviation_r: [-0.1, 0.2], flexion_r: [0.1, 0.5]}
  tripod:
    contact: pads
    object_approach: fingers
    fingers: [thumb, index, middle]
    aperture: [0.005, 0.03]
    grasp: {cmc_flexion_r: -0.6, cmc_abduction_r: 0.6, mp_flexion_r: -0.3, ip_flexion_r: -0.3,
            mcp2_flexion_r: 0.8, pm2_flexion_r: 0.75, md2_flexion_r: 0.35,
            mcp3_flexion_r: 0.85, pm3_flexion_r: 0.8, md3_flexion_r: 0.35,
            mcp4_flexion_r: 1.2, pm4_flexion_r: 1.4, md4_flexion_r: 0.9,
            mcp5_flexion_r: 1.3, pm5_flexion_r: 1.45, md5_flexion_r: 0.9}
    wrist: {pro_sup_r: [0.9, 1.5], deviation_r: [-0.1, 0.2], flexion_r: [0.0, 0.4]}
  extension_type:
    contact: pads
    object_approach: fingers
    fingers: [thumb, index, middle, ring, little]
    aperture: [0.005, 0.05]
    grasp: {cmc_flexion_r: -0.5, cmc_abduction_r: 0.55, mp_flexion_r: -0.1, ip_flexion_r: -0.1,
            mcp2_flexion_r: 0.3, pm2_flexion_r: 0.1, md2_flexion_r: 0.05,
            mcp3_flexion_r: 0.3, pm3_flexion_r: 0.1, md3_flexion_r: 0.05,
            mcp4_flexion_r: 0.3, pm4_flexion_r: 0.1, md4_flexion_r: 0.05,
            mcp5_flexion_r: 0.3, pm5_flexion_r: 0.1, md5_flexion_r: 0.05}
    wrist: {pro_sup_r: [-0.2, 0.4], deviation_r: [-0.1, 0.2], flexion_r: [-0.2, 0.2]}
  sphere_4_finger:
    contact: pads
    fingers: [thumb, index, middle, ring]
    aperture: [0.04, 0.10]
    grasp: {cmc_flexion_r: -0.55, cmc_abduction_r: 0.75, mp_flexion_r: -0.3, ip_flexion_r: -0.35,
            mcp2_flexion_r: 0.65, mcp2_abduction_r: 0.18, pm2_flexion_r: 0.85, md2_flexion_r: 0.55,
            mcp3_flexion_r: 0.65, pm3_flexion_r: 0.85, md3_flexion_r: 0.55,
            mcp4_flexion_r: 0.65, mcp4_abduction_r: -0.15, pm4_flexion_r: 0.85, md4_flexion_r: 0.55,
            mcp5_flexion_r: 1.3, pm5_flexion_r: 1.45, md5_flexion_r: 0.9}
    grasp_wide: {cmc_flexion_r: -0.3, mcp2_flexion_r: 0.45, pm2_flexion_r: 0.55, mcp3_flexion_r: 0.45,
                 pm3_flexion_r: 0.55, mcp4_flexion_r: 0.45, pm4_flexion_r: 0.55}
    wrist: {pro_sup_r: [1.1, 1.57], deviation_r: [-0.1, 0.2], flexion_r: [0.1, 0.5]}
