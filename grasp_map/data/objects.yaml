# Object catalog: the geometry lfo knows for each object, used for primitive stand-ins
# (renders) and for computing grasp frames and approaches.
#
# Object frame: origin at the bottom centre of the object as it rests on a table, z up;
# objects that lie flat (banana, cutlery, spatula) have their long axis along x.
# Units: metres. Each entry, keyed by the same object key as the affordance database:
#   ycb_id        Yale-CMU-Berkeley object set id (null when the object is not in YCB)
#   shape         summary primitive: box | cylinder | sphere | ellipsoid | capsule | disk | bowl | thin_box
#   size          [x, y, z] outer dimensions of the main body (handles excluded)
#   mass_kg       the object's mass (YCB object set, Calli et al. 2015; physics spreads it over the parts)
#   upright_axis  unit vector pointing up when the object rests (default [0, 0, 1])
#   features      optional named parts: handle | stem | neck | blade | rim
#   parts         the stand-in as MuJoCo primitives, each with a role (colours are per role):
#                   {role, sphere: r, pos}            {role, box: [hx, hy, hz], pos, euler}
#                   {role, ellipsoid: [hx, hy, hz], pos, euler}
#                   {role, cylinder: r, fromto: [x1, y1, z1, x2, y2, z2]}   {role, capsule: r, fromto}
#                 (half sizes; euler in degrees, x-y-z order; alpha < 1 for glass;
#                 collide: false for details too small or soft to matter in contact, such as fruit stems)
#   grips         named places to grasp, each:
#                   center    the object point held at the hand's grasp point
#                   axis      the grip's line (the axis the fingers wrap, the edge they pinch);
#                             it lies across the palm at grasp
#                   approach  the direction the hand moves to reach the grip; the palm (or the
#                             finger pads) faces along it at grasp
#                   span      object size between the opposing hand parts (sets the aperture)
#                   depth     object size along `approach` through `center` (default: span); a palm
#                             grasp touches the object at center - approach * depth / 2
#                 Grip kinds: body, top, handle, stem, neck, rim, edge.
# Sizes are approximate outer dimensions from the YCB object list: good enough for
# stand-ins and approach directions, not for precise contact.
format: lfo-objects
version: 1
source: approximate outer dimensions from the YCB object list (millimetres converted to metres)
objects:
  chip_can:
    ycb_id: 001_chips_can
    shape: cylinder
    size: [0.075, 0.075, 0.250]
    mass_kg: 0.205
    parts:
      - {role: body, cylinder: 0.0375, fromto: [0, 0, 0, 0, 0, 0.243]}
      - {role: lid, cylinder: 0.0380, fromto: [0, 0, 0.243, 0, 0, 0.250]}
    grips:
      body: {center: [0, 0, 0.125], axis: [0, 0, 1], approach: [1, 0, 0], span: 0.075}
      top: {center: [0, 0, 0.236], axis: [0, 1, 0], approach: [0, 0, -1], span: 0.075, depth: 0.028}
  cracker_box:
    ycb_id: 003_cracker_box
    shape: box
    size: [0.060, 0.158, 0.210]
    mass_kg: 0.411
    parts:
      - {role: body, box: [0.030, 0.079, 0.105], pos: [0, 0, 0.105]}
    grips:
      body: {center: [0, 0, 0.105], axis: [0, 0, 1], approach: [0, -1, 0], span: 0.060, depth: 0.158}
      top: {center: [0, 0, 0.196], axis: [0, 1, 0], approach: [0, 0, -1], span: 0.060, depth: 0.028}
  gelatin_box:
    ycb_id: 009_gelatin_box
    shape: box
    size: [0.028, 0.085, 0.073]
    mass_kg: 0.097
    parts:
      - {role: body, box: [0.014, 0.0425, 0.0365], pos: [0, 0, 0.0365]}
    grips:
      top: {center: [0, 0, 0.058], axis: [0, 1, 0], approach: [0, 0, -1], span: 0.085, depth: 0.030}
      edge: {center: [0, 0, 0.060], axis: [0, 1, 0], approach: [0, 0, -1], span: 0.028, depth: 0.03}
  potted_meat_can:
    ycb_id: 010_potted_meat_can
    shape: box
    size: [0.050, 0.097, 0.082]
    mass_kg: 0.37
    parts:
      - {role: body, box: [0.025, 0.0485, 0.036], pos: [0, 0, 0.036]}
      - {role: lid, box: [0.026, 0.0490, 0.005], pos: [0, 0, 0.077]}
    grips:
      body: {center: [0, 0, 0.041], axis: [0, 1, 0], approach: [-1, 0, 0], span: 0.082, depth: 0.050}
      top: {center: [0, 0, 0.068], axis: [0, 1, 0], approach: [0, 0, -1], span: 0.097, depth: 0.028}
  banana:
    ycb_id: 011_banana
    shape: capsule
    size: [0.190, 0.036, 0.036]
    mass_kg: 0.066
    parts:
      - {role: body, capsule: 0.018, fromto: [-0.080, 0.025, 0.022, -0.030, 0.004, 0.018]}
      - {role: body, capsule: 0.018, fromto: [-0.030, 0.004, 0.018, 0.030, 0.004, 0.018]}
      - {role: body, capsule: 0.018, fromto: [0.030, 0.004, 0.018, 0.080, 0.025, 0.022]}
      - {role: tip, capsule: 0.006, fromto: [0.080, 0.025, 0.022, 0.094, 0.034, 0.026]}
    grips:
      body: {center: [0, 0.004, 0.018], axis: [1, 0, 0], approach: [0, 0, -1], span: 0.036}
  apple:
    ycb_id: 013_apple
    shape: sphere
    size: [0.075, 0.075, 0.075]
    mass_kg: 0.068
    parts:
      - {role: body, sphere: 0.0375, pos: [0, 0, 0.0375]}
      - {role: stem, capsule: 0.0025, fromto: [0, 0, 0.072, 0.003, 0, 0.084], collide: false}
    grips:
      body: {center: [0, 0, 0.0375], axis: [0, 1, 0], approach: [0, 0, -1], span: 0.075}
  peach:
    ycb_id: 015_peach
    shape: sphere
    size: [0.059, 0.059, 0.059]
    mass_kg: 0.033
    parts:
      - {role: body, sphere: 0.0295, pos: [0, 0, 0.0295]}
    grips:
      body: {center: [0, 0, 0.0295], axis: [0, 1, 0], approach: [0, 0, -1], span: 0.059}
  pear:
    ycb_id: 016_pear
    shape: ellipsoid
    size: [0.066, 0.066, 0.100]
    mass_kg: 0.049
    parts:
      - {role: body, sphere: 0.033, pos: [0, 0, 0.033]}
      - {role: body, ellipsoid: [0.022, 0.022, 0.028], pos: [0, 0, 0.068]}
      - {role: stem, capsule: 0.0025, fromto: [0, 0, 0.094, 0.002, 0, 0.106], collide: false}
    grips:
      body: {center: [0, 0, 0.040], axis: [0, 1, 0], approach: [0, 0, -1], span: 0.066}
  pitcher:
    ycb_id: 019_pitcher_base
    shape: cylinder
    size: [0.108, 0.108, 0.235]
    mass_kg: 0.178
    features: [handle, rim]
    parts:
      - {role: body, cylinder: 0.054, fromto: [0, 0, 0, 0, 0, 0.235]}
      - {role: inside, cylinder: 0.049, fromto: [0, 0, 0.2345, 0, 0, 0.2355]}
      - {role: handle, capsule: 0.011, fromto: [0.085, 0, 0.055, 0.085, 0, 0.200]}
      - {role: handle, capsule: 0.010, fromto: [0.050, 0, 0.205, 0.085, 0, 0.200]}
      - {role: handle, capsule: 0.010, fromto: [0.050, 0, 0.050, 0.085, 0, 0.055]}
      - {role: spout, box: [0.012, 0.018, 0.010], pos: [-0.058, 0, 0.228]}
    grips:
      handle: {center: [0.085, 0, 0.128], axis: [0, 0, 1], approach: [-1, 0, 0], span: 0.022}
      body: {center: [0, 0, 0.118], axis: [0, 0, 1], approach: [1, 0, 0], span: 0.108}
  bleach_cleanser:
    ycb_id: 021_bleach_cleanser
    shape: box
    size: [0.065, 0.098, 0.250]
    mass_kg: 1.131
    features: [neck]
    parts:
      - {role: body, box: [0.0325, 0.049, 0.095], pos: [0, 0, 0.095]}
      - {role: shoulder, ellipsoid: [0.0325, 0.049, 0.025], pos: [0, 0, 0.190]}
      - {role: cap, cylinder: 0.016, fromto: [0, 0.015, 0.205, 0, 0.015, 0.250]}
    grips:
      body: {center: [0, 0, 0.100], axis: [0, 0, 1], approach: [0, -1, 0], span: 0.065, depth: 0.098}
      top: {center: [0, 0.015, 0.238], axis: [0, 1, 0], approach: [0, 0, -1], span: 0.032, depth: 0.024}
  glass_cleaner:
    ycb_id: 022_windex_bottle
    shape: box
    size: [0.080, 0.105, 0.270]
    mass_kg: 1.022
    features: [neck]
    parts:
      - {role: body, box: [0.040, 0.0525, 0.090], pos: [0, 0, 0.090]}
      - {role: shoulder, ellipsoid: [0.040, 0.0525, 0.025], pos: [0, 0, 0.180]}
      - {role: neck, cylinder: 0.015, fromto: [0, 0, 0.195, 0, 0, 0.230]}
      - {role: head, box: [0.018, 0.030, 0.020], pos: [0, -0.008, 0.250]}
      - {role: trigger, box: [0.006, 0.008, 0.018], pos: [0, -0.032, 0.222]}
    grips:
      neck: {center: [0, 0, 0.215], axis: [0, 0, 1], approach: [0, -1, 0], span: 0.030}
      body: {center: [0, 0, 0.100], axis: [0, 0, 1], approach: [0, -1, 0], span: 0.080, depth: 0.105}
  wine_glass:
    ycb_id: null
    shape: bowl
    size: [0.089, 0.089, 0.137]
    mass_kg: 0.15  # an assumption: not in YCB
    features: [stem, rim]
    parts:
      - {role: foot, cylinder: 0.033, fromto: [0, 0, 0, 0, 0, 0.004]}
      - {role: stem, cylinder: 0.0045, fromto: [0, 0, 0.004, 0, 0, 0.070]}
      - {role: bowl, ellipsoid: [0.0445, 0.0445, 0.040], pos: [0, 0, 0.100], alpha: 0.45, collide: false}
      - {role: inside, cylinder: 0.037, fromto: [0, 0, 0.1245, 0, 0, 0.1255], alpha: 0.6, collide: false}
      # the bowl collides as a 3 mm glass wall (two cones through the ellipsoid at its bottom,
      # its widest and its rim) and its bottom: hollow, so a hand may hold the rim
      - {role: wall, shell: [0.0294, 0.0445], wall: 0.003, fromto: [0, 0, 0.070, 0, 0, 0.100], drawn: false}
      - {role: wall, shell: [0.0445, 0.036], wall: 0.003, fromto: [0, 0, 0.100, 0, 0, 0.125], drawn: false}
      - {role: bottom, cylinder: 0.0294, fromto: [0, 0, 0.066, 0, 0, 0.072], drawn: false}
    grips:
      stem: {center: [0, 0, 0.040], axis: [0, 0, 1], approach: [1, 0, 0], span: 0.009}
      top: {center: [0, 0, 0.122], axis: [0, 1, 0], approach: [0, 0, -1], span: 0.089, depth: 0.03}
      body: {center: [0, 0, 0.100], axis: [0, 0, 1], approach: [1, 0, 0], span: 0.089}
      # from above, across the wall 7 mm below the rim (3 mm thick, 3.2 mm across where it leans in 19 degrees)
      rim: {center: [-0.0369, 0, 0.118], axis: [0, 1, 0], approach: [0, 0, -1], span: 0.0032, depth: 0.015}
  metal_bowl:
    ycb_id: 024_bowl
    shape: bowl
    size: [0.159, 0.159, 0.053]
    mass_kg: 0.147
    features: [rim]
    parts:
      - {role: body, cylinder: 0.050, fromto: [0, 0, 0, 0, 0, 0.012]}
      - {role: body, ellipsoid: [0.0795, 0.0795, 0.042], pos: [0, 0, 0.053], collide: false}
      - {role: inside, cylinder: 0.074, fromto: [0, 0, 0.0525, 0, 0, 0.0535], collide: false}
      # the bowl collides as its foot and a 4 mm wall flaring from it to the rim: hollow, so a hand may hold the rim
      - {role: wall, shell: [0.050, 0.0795], wall: 0.004, fromto: [0, 0, 0.012, 0, 0, 0.053], drawn: false}
    grips:
      # from above, across the wall 5 mm below the rim (4 mm thick, 4.9 mm across where it leans out 36 degrees)
      rim: {center: [0.0706, 0, 0.044], axis: [0, 1, 0], approach: [0, 0, -1], span: 0.005, depth: 0.015}
  mug:
    ycb_id: 025_mug
    shape: cylinder
    size: [0.080, 0.080, 0.082]
    mass_kg: 0.118
    features: [handle, rim]
    parts:
      - {role: body, cylinder: 0.040, fromto: [0, 0, 0, 0, 0, 0.082], collide: false}
      - {role: inside, cylinder: 0.035, fromto: [0, 0, 0.0815, 0, 0, 0.0825], collide: false}
      # the mug collides as a 5 mm bottom and a 5 mm wall: hollow, so a hand may hold the rim
      - {role: wall, shell: [0.040, 0.040], wall: 0.005, fromto: [0, 0, 0.005, 0, 0, 0.082], drawn: false}
      - {role: bottom, cylinder: 0.040, fromto: [0, 0, 0, 0, 0, 0.005], drawn: false}
      - {role: handle, capsule: 0.006, fromto: [0.058, 0, 0.018, 0.058, 0, 0.064]}
      - {role: handle, capsule: 0.006, fromto: [0.038, 0, 0.066, 0.058, 0, 0.064]}
      - {role: handle, capsule: 0.006, fromto: [0.038, 0, 0.016, 0.058, 0, 0.018]}
    grips:
      body: {center: [0, 0, 0.041], axis: [0, 0, 1], approach: [0, 1, 0], span: 0.080}
      top: {center: [0, 0, 0.068], axis: [0, 1, 0], approach: [0, 0, -1], span: 0.080, depth: 0.028}
      handle: {center: [0.058, 0, 0.041], axis: [0, 0, 1], approach: [0, 1, 0], span: 0.012}
      rim: {center: [-0.0375, 0, 0.077], axis: [0, 1, 0], approach: [0, 0, -1], span: 0.005, depth: 0.03}
  abrasive_sponge:
    ycb_id: 026_sponge
    shape: box
    size: [0.114, 0.072, 0.014]
    mass_kg: 0.0062
    parts:
      - {role: body, box: [0.057, 0.036, 0.0055], pos: [0, 0, 0.0055]}
      - {role: scrub, box: [0.057, 0.036, 0.0015], pos: [0, 0, 0.0125]}
    grips:
      edge: {center: [0.045, 0, 0.007], axis: [0, 1, 0], approach: [0, 0, -1], span: 0.014}
      top: {center: [0, 0, 0.014], axis: [0, 1, 0], approach: [0, 0, -1], span: 0.072, depth: 0.014}
  cooking_skillet:
    ycb_id: 027_skillet
    shape: disk
    size: [0.270, 0.270, 0.025]
    mass_kg: 0.95
    features: [handle, rim]
    parts:
      - {role: body, cylinder: 0.135, fromto: [0, 0, 0, 0, 0, 0.025]}
      - {role: inside, cylinder: 0.125, fromto: [0, 0, 0.0245, 0, 0, 0.0255]}
      - {role: handle, capsule: 0.012, fromto: [0.130, 0, 0.018, 0.330, 0, 0.040]}
    grips:
      handle: {center: [0.250, 0, 0.031], axis: [1, 0, 0.11], approach: [0, 0, -1], span: 0.024}
  plate:
    ycb_id: 029_plate
    shape: disk
    size: [0.258, 0.258, 0.024]
    mass_kg: 0.279
    features: [rim]
    parts:
      - {role: body, cylinder: 0.129, fromto: [0, 0, 0, 0, 0, 0.024]}
      - {role: inside, cylinder: 0.090, fromto: [0, 0, 0.0235, 0, 0, 0.0245]}
    grips:
      rim: {center: [0.124, 0, 0.014], axis: [0, 1, 0], approach: [-1, 0, 0], span: 0.024, depth: 0.05}
  fork:
    ycb_id: 030_fork
    shape: thin_box
    size: [0.198, 0.020, 0.014]
    mass_kg: 0.034
    parts:
      - {role: handle, box: [0.060, 0.0065, 0.0025], pos: [-0.039, 0, 0.004]}
      - {role: head, box: [0.020, 0.0100, 0.0015], pos: [0.040, 0, 0.006]}
      - {role: head, box: [0.020, 0.0015, 0.0015], pos: [0.079, -0.0085, 0.008]}
      - {role: head, box: [0.020, 0.0015, 0.0015], pos: [0.079, -0.0028, 0.008]}
      - {role: head, box: [0.020, 0.0015, 0.0015], pos: [0.079, 0.0028, 0.008]}
      - {role: head, box: [0.020, 0.0015, 0.0015], pos: [0.079, 0.0085, 0.008]}
    grips:
      handle: {center: [-0.040, 0, 0.004], axis: [1, 0, 0], approach: [0, 0, -1], span: 0.013, depth: 0.005}
  spoon:
    ycb_id: 031_spoon
    shape: thin_box
    size: [0.195, 0.020, 0.014]
    mass_kg: 0.03
    parts:
      - {role: handle, box: [0.065, 0.006, 0.0025], pos: [-0.032, 0, 0.005]}
      - {role: head, ellipsoid: [0.032, 0.019, 0.006], pos: [0.065, 0, 0.006]}
    grips:
      handle: {center: [-0.040, 0, 0.005], axis: [1, 0, 0], approach: [0, 0, -1], span: 0.012, depth: 0.005}
  knife:
    ycb_id: 032_knife
    shape: thin_box
    size: [0.215, 0.020, 0.014]
    mass_kg: 0.031
    features: [blade]
    parts:
      - {role: handle, box: [0.048, 0.008, 0.006], pos: [-0.059, 0, 0.006]}
      - {role: head, box: [0.060, 0.009, 0.0012], pos: [0.048, 0.001, 0.006]}
    grips:
      handle: {center: [-0.060, 0, 0.006], axis: [1, 0, 0], approach: [0, 0, -1], span: 0.016, depth: 0.012}
  spatula:
    ycb_id: 033_spatula
    shape: thin_box
    size: [0.350, 0.083, 0.035]
    mass_kg: 0.0515
    features: [blade]
    parts:
      - {role: handle, capsule: 0.012, fromto: [-0.175, 0, 0.030, -0.020, 0, 0.022]}
      - {role: head, box: [0.005, 0.010, 0.004], pos: [-0.012, 0, 0.018]}
      - {role: head, box: [0.080, 0.0415, 0.0025], pos: [0.090, 0, 0.0136], euler: [0, 8, 0]}
    grips:
      handle: {center: [-0.050, 0, 0.0236], axis: [1, 0, -0.05], approach: [0, 0, -1], span: 0.024}
