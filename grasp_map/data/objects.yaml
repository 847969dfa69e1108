# Object catalog: the geometry lfo knows for each object, used for primitive stand-ins
# (renders) and for computing approaches.
#
# Each entry, keyed by the same object key as the affordance database:
#   ycb_id        Yale-CMU-Berkeley object set id (null when the object is not in YCB)
#   shape         primitive stand-in: box | cylinder | sphere | ellipsoid | capsule | disk | bowl | thin_box
#   size          [x, y, z] outer dimensions in metres, in the object frame (z = upright axis
#                 as the object rests on a table; x = the long axis for objects lying flat)
#   upright_axis  unit vector in the object frame pointing up when the object rests (default z)
#   features      optional named parts: handle | stem | neck | blade
# Sizes are approximate outer dimensions from the YCB object list: good enough for
# stand-ins and approach directions, not for precise contact.
format: lfo-objects
version: 1
source: approximate outer dimensions from the YCB object list (millimetres converted to metres)
objects:
  chip_can:        {ycb_id: 001_chips_can,       shape: cylinder,  size: [0.075, 0.075, 0.250]}
  cracker_box:     {ycb_id: 003_cracker_box,     shape: box,       size: [0.060, 0.158, 0.210]}
  gelatin_box:     {ycb_id: 009_gelatin_box,     shape: box,       size: [0.028, 0.085, 0.073]}
  potted_meat_can: {ycb_id: 010_potted_meat_can, shape: box,       size: [0.050, 0.097, 0.082]}
  banana:          {ycb_id: 011_banana,          shape: capsule,   size: [0.190, 0.036, 0.036]}
  apple:           {ycb_id: 013_apple,           shape: sphere,    size: [0.075, 0.075, 0.075]}
  peach:           {ycb_id: 015_peach,           shape: sphere,    size: [0.059, 0.059, 0.059]}
  pear:            {ycb_id: 016_pear,            shape: ellipsoid, size: [0.066, 0.066, 0.100]}
  pitcher:         {ycb_id: 019_pitcher_base,    shape: cylinder,  size: [0.108, 0.108, 0.235], features: [handle]}
  bleach_cleanser: {ycb_id: 021_bleach_cleanser, shape: box,       size: [0.065, 0.098, 0.250]}
  glass_cleaner:   {ycb_id: 022_windex_bottle,   shape: box,       size: [0.080, 0.105, 0.270], features: [neck]}
  wine_glass:      {ycb_id: null,                shape: bowl,      size: [0.089, 0.089, 0.137], features: [stem]}
  metal_bowl:      {ycb_id: 024_bowl,            shape: bowl,      size: [0.159, 0.159, 0.053]}
  mug:             {ycb_id: 025_mug,             shape: cylinder,  size: [0.080, 0.080, 0.082], features: [handle]}
  abrasive_sponge: {ycb_id: 026_sponge,          shape: box,       size: [0.114, 0.072, 0.014]}
  cooking_skillet: {ycb_id: 027_skillet,         shape: disk,      size: [0.270, 0.270, 0.025], features: [handle]}
  plate:           {ycb_id: 029_plate,           shape: disk,      size: [0.258, 0.258, 0.024]}
  fork:            {ycb_id: 030_fork,            shape: thin_box,  size: [0.198, 0.020, 0.014]}
  spoon:           {ycb_id: 031_spoon,           shape: thin_box,  size: [0.195, 0.020, 0.014]}
  knife:           {ycb_id: 032_knife,           shape: thin_box,  size: [0.215, 0.020, 0.014], features: [blade]}
  spatula:         {ycb_id: 033_spatula,         shape: thin_box,  size: [0.350, 0.083, 0.035], features: [blade]}
