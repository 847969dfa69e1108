# The synthetic image sets (lfo synth --set NAME).
#   object        render the object stand-in (false: mimed, the hand alone)
#   look          ycb (canonical looks) or mimic (other brands, see looks.yaml)
#   lighting      a lighting profile below
#   splits        default split fractions
#   exclude_objects / exclude_grasps   left out as in the paper's mimed sets; objects left
#                 with fewer than min_grasp_types plausible types are then left out too
#   randomise     true: also draw everything of `randomisation` below for every image
#                 (a domain-randomised set, for training that transfers to other looks)
#   hand          false: the same scenes without the hand (default true); lfo calibrate
#                 --no-hand learns from them to tell an image with no hand in it
format: lfo-synth-sets
version: 1
sets:
  ycb:
    object: true
    look: ycb
    lighting: studio
    splits: {train: 0.8, valid: 0.2}
  ycb-varied:
    object: true
    look: ycb
    lighting: studio
    splits: {train: 0.8, valid: 0.2}
    randomise: true
  no-hand:
    object: true
    hand: false
    look: ycb
    lighting: studio
    splits: {train: 1.0}
    randomise: true
  no-hand-empty:
    object: false
    hand: false
    look: ycb
    lighting: studio
    splits: {train: 1.0}
    randomise: true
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
# The domain randomisation of sets with `randomise: true`: what the recognizer must ignore.
# Probabilities are per image; ranges are uniform [low, high]. Angles deg, lengths m,
# colour temperatures K (a fit of the black-body colours), blur lengths in pixels of a
# 128 px image (scaled with the size), noise and exposure levels in 8-bit levels.
randomisation:
  camera: {fov_deg: [35, 75], roll_deg: [-30, 30], distance_scale: [0.8, 1.35], head_jitter: 0.025}
  lights: {count: [1, 3], azimuth: [0, 360], elevation: [10, 85], diffuse: [0.25, 0.9], kelvin: [2500, 8000],
           ambient: [0.1, 0.5], shadows: 0.6}
  backdrop: {repeat: [1, 8]}
  table: {p: 0.6, drop: [0.0, 0.12]}
  clutter: {count: [0, 4], beyond: [0.15, 0.5], right: [-0.3, 0.3], up: [-0.25, 0.25], size: [0.02, 0.09]}
  skin: {tone_jitter: 0.06, textured: 0.5}
  sleeve: {p: 0.5}
  object: {recolour: 0.6, retexture: 0.5, scales: [0.85, 0.92, 1.0, 1.08, 1.15]}
  blur: {p: 0.3, length_px: [2, 7]}
  exposure: {level: [150, 250], gain: [0.6, 3.0]}
  noise: {p: 0.6, std: [2, 12]}
  jpeg: {p: 0.5, quality: [25, 90]}
  occluder: {p: 0.25, size: [0.1, 0.35]}
  left_hand: 0.5
  # the other hand in view: how often, how far beside (to the left of) and above the
  # grasping hand its look-at point is moved (fractions of the half width in view there),
  # and how closed it is (0 open, 1 closed)
  other_hand: {p: 0.25, beside: [0.5, 1.0], up: [-0.5, 0.3], closure: [0.0, 0.9]}
