# The shipped affordance database: p(g|o) for the 21 household (YCB) objects of the paper.
#
# Format (see README, "Affordance database"): one entry per object key with
#   label       the sample code's CSV column name (kept for CSV export/import)
#   synonyms    other names that resolve to this entry
#   varied      p(g|o) over grasp type ids; must sum to 1 (within 1e-6); zeros omitted
#   notes, provenance   free text: what the numbers are and where they come from
#   assumed     true where the values are an assumption rather than labelled data
# The uniform affordance is derived: 1/n on the n types of the varied support.
format: lfo-affordance
version: 1
objects:
  chip_can:
    label: ChipsCan
    synonyms:
    - pringles
    - pringles can
    - chips tube
    - crisps can
    varied:
      large_diameter: 0.42
      sphere_4_finger: 0.58
    provenance: 'public sample code (microsoft/arr-grasp-type-recognition, CDLA-Permissive-2.0), varied_affordance.csv:
      normalised histogram of 100 labelled images'
  cracker_box:
    label: CrackerBox
    synonyms:
    - crackers
    - cheez-it box
    varied:
      medium_wrap: 0.58
      sphere_4_finger: 0.42
    provenance: 'public sample code (microsoft/arr-grasp-type-recognition, CDLA-Permissive-2.0), varied_affordance.csv:
      normalised histogram of 100 labelled images'
  gelatin_box:
    label: GelatinBox
    synonyms:
    - jello box
    - jell-o box
    - jelly box
    - gelatin
    varied:
      prismatic_4_finger: 0.31
      power_disk: 0.42
      precision_sphere: 0.27
    provenance: 'public sample code (microsoft/arr-grasp-type-recognition, CDLA-Permissive-2.0), varied_affordance.csv:
      normalised histogram of 100 labelled images'
  potted_meat_can:
    label: PottedMeatCan
    synonyms:
    - spam
    - spam can
    - meat can
    - tin of meat
    varied:
      medium_wrap: 0.4
      sphere_4_finger: 0.6
    provenance: 'public sample code (microsoft/arr-grasp-type-recognition, CDLA-Permissive-2.0), varied_affordance.csv:
      normalised histogram of 100 labelled images'
  banana:
    label: Banana
    varied:
      medium_wrap: 0.28
      prismatic_4_finger: 0.34
      tripod: 0.38
    provenance: 'public sample code (microsoft/arr-grasp-type-recognition, CDLA-Permissive-2.0), varied_affordance.csv:
      normalised histogram of 100 labelled images'
  apple:
    label: Apple
    varied:
      power_sphere: 0.54
      sphere_4_finger: 0.46
    provenance: 'public sample code (microsoft/arr-grasp-type-recognition, CDLA-Permissive-2.0), varied_affordance.csv:
      normalised histogram of 100 labelled images'
  peach:
    label: Peach
    varied:
      power_sphere: 0.69
      sphere_4_finger: 0.31
    provenance: 'public sample code (microsoft/arr-grasp-type-recognition, CDLA-Permissive-2.0), varied_affordance.csv:
      normalised histogram of 100 labelled images'
  pear:
    label: Pear
    varied:
      power_sphere: 0.39
      sphere_4_finger: 0.61
    provenance: 'public sample code (microsoft/arr-grasp-type-recognition, CDLA-Permissive-2.0), varied_affordance.csv:
      normalised histogram of 100 labelled images'
  pitcher:
    label: Pitcher
    synonyms:
    - jug
    - water jug
    - water pitcher
    varied:
      small_diameter: 0.5
      adducted_thumb: 0.5
    notes: The sample data (12 types) has adducted thumb only; the paper states that pitcher and cooking
      skillet also carry small diameter in the 13-type set.
    provenance: 'assumption: equal weights over adducted thumb and small diameter (no public labels with
      small diameter)'
    assumed: true
  bleach_cleanser:
    label: BleachCleanser
    synonyms:
    - bleach
    - bleach bottle
    - cleanser
    - soft scrub
    varied:
      medium_wrap: 0.57
      sphere_4_finger: 0.43
    provenance: 'public sample code (microsoft/arr-grasp-type-recognition, CDLA-Permissive-2.0), varied_affordance.csv:
      normalised histogram of 100 labelled images'
  glass_cleaner:
    label: GlassCleaner
    synonyms:
    - windex
    - window cleaner
    - windex bottle
    - spray bottle
    varied:
      small_diameter: 0.3333333333333333
      medium_wrap: 0.3333333333333333
      adducted_thumb: 0.3333333333333333
    notes: Grasp types from the YCB-Affordance annotations of the Windex bottle (its index finger extension
      grasp is outside the 13 types).
    provenance: 'assumption: equal weights over the YCB-Affordance grasp types (no public labelled images)'
    assumed: true
  wine_glass:
    label: WineGlass
    synonyms:
    - wineglass
    - goblet
    - stemmed glass
    varied:
      small_diameter: 0.3333333333333333
      prismatic_3_finger: 0.3333333333333333
      precision_sphere: 0.3333333333333333
    notes: Stem (small diameter), stem pinch (prismatic 3 finger) and bowl from above (precision sphere).
    provenance: 'assumption: equal weights over three plausible grasp types (no public labels)'
    assumed: true
  metal_bowl:
    label: MetalBowl
    synonyms:
    - bowl
    - mixing bowl
    - steel bowl
    varied:
      prismatic_4_finger: 0.53
      extension_type: 0.47
    provenance: 'public sample code (microsoft/arr-grasp-type-recognition, CDLA-Permissive-2.0), varied_affordance.csv:
      normalised histogram of 100 labelled images'
  mug:
    label: Mug
    synonyms:
    - coffee mug
    - cup
    - coffee cup
    - tea cup
    varied:
      large_diameter: 0.37
      prismatic_2_finger: 0.07
      precision_sphere: 0.26
      sphere_4_finger: 0.3
    provenance: 'public sample code (microsoft/arr-grasp-type-recognition, CDLA-Permissive-2.0), varied_affordance.csv:
      normalised histogram of 100 labelled images'
  abrasive_sponge:
    label: AbrasiveSponge
    synonyms:
    - sponge
    - scrub sponge
    - scouring pad
    varied:
      prismatic_4_finger: 1.0
    provenance: 'public sample code (microsoft/arr-grasp-type-recognition, CDLA-Permissive-2.0), varied_affordance.csv:
      normalised histogram of 100 labelled images'
  cooking_skillet:
    label: Skillet
    synonyms:
    - frying pan
    - pan
    - fry pan
    varied:
      small_diameter: 0.5
      adducted_thumb: 0.5
    notes: The sample data (12 types) has adducted thumb only; the paper states that pitcher and cooking
      skillet also carry small diameter in the 13-type set.
    provenance: 'assumption: equal weights over adducted thumb and small diameter (no public labels with
      small diameter)'
    assumed: true
  plate:
    label: Plate
    synonyms:
    - dish
    - dinner plate
    varied:
      prismatic_4_finger: 0.69
      extension_type: 0.31
    provenance: 'public sample code (microsoft/arr-grasp-type-recognition, CDLA-Permissive-2.0), varied_affordance.csv:
      normalised histogram of 100 labelled images'
  fork:
    label: Fork
    varied:
      prismatic_4_finger: 0.24
      prismatic_3_finger: 0.23
      prismatic_2_finger: 0.16
      tripod: 0.37
    provenance: 'public sample code (microsoft/arr-grasp-type-recognition, CDLA-Permissive-2.0), varied_affordance.csv:
      normalised histogram of 100 labelled images'
  spoon:
    label: Spoon
    synonyms:
    - tablespoon
    - teaspoon
    varied:
      prismatic_4_finger: 0.08
      prismatic_3_finger: 0.21
      prismatic_2_finger: 0.27
      tripod: 0.44
    provenance: 'public sample code (microsoft/arr-grasp-type-recognition, CDLA-Permissive-2.0), varied_affordance.csv:
      normalised histogram of 100 labelled images'
  knife:
    label: Knife
    synonyms:
    - table knife
    - butter knife
    varied:
      prismatic_4_finger: 0.26
      prismatic_3_finger: 0.09
      prismatic_2_finger: 0.36
      tripod: 0.29
    provenance: 'public sample code (microsoft/arr-grasp-type-recognition, CDLA-Permissive-2.0), varied_affordance.csv:
      normalised histogram of 100 labelled images'
  spatula:
    label: Spatula
    synonyms:
    - turner
    - fish slice
    varied:
      adducted_thumb: 0.32
      prismatic_4_finger: 0.68
    provenance: 'public sample code (microsoft/arr-grasp-type-recognition, CDLA-Permissive-2.0), varied_affordance.csv:
      normalised histogram of 100 labelled images'
