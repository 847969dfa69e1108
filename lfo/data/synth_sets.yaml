# The synthetic image sets (lfo synth --set NAME).
#   object        render the object stand-in (false: mimed, the hand alone)
#   look          ycb (canonical looks) or mimic (other brands, see looks.yaml)
#   lighting      a lighting profile below
#   splits        default split fractions
#   exclude_objects / exclude_grasps   left out as in the paper's mimed sets; objects left
#                 with fewer than min_grasp_types plausible types are then left out too
format: lfo-synth-sets
version: 1
sets:
  ycb:
    object: true
    look: ycb
    lighting: studio
    splits: {train: 0.8, valid: 0.2}
  ycb-mimic:
    object: true
    look: mimic
    lighting: studio
    splits: {test: 1.0}
  mimed-train:
    object: false
    look: ycb
    lighting: warm_left
    splits: {train: 0.8, valid: 0.2}
    exclude_objects: [glass_cleaner, wine_glass, abrasive_sponge]
    exclude_grasps: [small_diameter]
    min_grasp_types: 2
  mimed-test:
    object: false
    look: ycb
    lighting: cool_right
    splits: {test: 1.0}
    exclude_objects: [glass_cleaner, wine_glass, abrasive_sponge]
    exclude_grasps: [small_diameter]
    min_grasp_types: 2
# Light direction: azimuth (deg, about the world z axis) and elevation (deg above the
# horizon) of where the light comes from; diffuse/ambient intensities; rgb tint ranges.
lighting:
  studio:   {azimuth: [0, 360],   elevation: [35, 85], diffuse: [0.45, 0.85], ambient: [0.30, 0.50], tint: [[0.92, 1.0], [0.92, 1.0], [0.92, 1.0]]}
  warm_left: {azimuth: [60, 150], elevation: [25, 60], diffuse: [0.55, 0.90], ambient: [0.30, 0.45], tint: [[0.95, 1.0], [0.80, 0.90], [0.60, 0.75]]}
  cool_right: {azimuth: [-150, -60], elevation: [40, 80], diffuse: [0.35, 0.65], ambient: [0.40, 0.55], tint: [[0.65, 0.80], [0.80, 0.92], [0.95, 1.0]]}
