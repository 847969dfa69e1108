# Everyday objects beyond the paper's 21 (lfo/data/affordance.yaml): what people name when
# they teach at home. Same format as affordance.yaml. Every entry is an assumption (assumed:
# true): the Feix types plausible for the object's shape and use, judged from the examples
# in Feix et al. (2016) and the paper's measured table for similar objects (bottles like
# the glass cleaner, fruit like the apple and peach, cutlery), with equal weights, the
# honest default without labelled images. Merged after the paper's entries for lookups
# (AffordanceDB.everyday(), the commands' default); the paper's experiments use the 21 alone.
format: lfo-affordance
version: 1
objects:
  water_bottle:
    label: WaterBottle
    synonyms:
    - bottle
    - round bottle
    - plastic bottle
    - drink bottle
    - bottle of water
    varied:
      large_diameter: 0.3333333333
      medium_wrap: 0.3333333333
      sphere_4_finger: 0.3333333333
    assumed: true
    provenance: 'assumed: the plausible Feix types for its shape and use (Feix et al. 2016''s object examples, the paper''s
      table for similar objects), equal weights; no labelled images'
  wine_bottle:
    label: WineBottle
    synonyms:
    - glass bottle
    - beer bottle
    - bottle of wine
    varied:
      large_diameter: 0.3333333333
      medium_wrap: 0.3333333333
      small_diameter: 0.3333333333
    assumed: true
    provenance: 'assumed: the plausible Feix types for its shape and use (Feix et al. 2016''s object examples, the paper''s
      table for similar objects), equal weights; no labelled images'
  glass_jar:
    label: GlassJar
    synonyms:
    - jar
    - jam jar
    - honey jar
    - pickle jar
    - mason jar
    varied:
      large_diameter: 0.3333333333
      power_disk: 0.3333333333
      sphere_4_finger: 0.3333333333
    assumed: true
    provenance: 'assumed: the plausible Feix types for its shape and use (Feix et al. 2016''s object examples, the paper''s
      table for similar objects), equal weights; no labelled images'
  soda_can:
    label: SodaCan
    synonyms:
    - can
    - cola can
    - drink can
    - tin can
    - beer can
    varied:
      large_diameter: 0.3333333333
      medium_wrap: 0.3333333333
      sphere_4_finger: 0.3333333333
    assumed: true
    provenance: 'assumed: the plausible Feix types for its shape and use (Feix et al. 2016''s object examples, the paper''s
      table for similar objects), equal weights; no labelled images'
  drinking_glass:
    label: DrinkingGlass
    synonyms:
    - glass
    - tumbler
    - glass of water
    - water glass
    varied:
      large_diameter: 0.3333333333
      medium_wrap: 0.3333333333
      precision_sphere: 0.3333333333
    assumed: true
    provenance: 'assumed: the plausible Feix types for its shape and use (Feix et al. 2016''s object examples, the paper''s
      table for similar objects), equal weights; no labelled images'
  paper_cup:
    label: PaperCup
    synonyms:
    - paper cup
    - takeaway cup
    - disposable cup
    varied:
      large_diameter: 0.3333333333
      medium_wrap: 0.3333333333
      precision_sphere: 0.3333333333
    assumed: true
    provenance: 'assumed: the plausible Feix types for its shape and use (Feix et al. 2016''s object examples, the paper''s
      table for similar objects), equal weights; no labelled images'
  thermos:
    label: Thermos
    synonyms:
    - flask
    - vacuum flask
    - travel mug
    - thermos flask
    varied:
      large_diameter: 0.5
      medium_wrap: 0.5
    assumed: true
    provenance: 'assumed: the plausible Feix types for its shape and use (Feix et al. 2016''s object examples, the paper''s
      table for similar objects), equal weights; no labelled images'
  sauce_bottle:
    label: SauceBottle
    synonyms:
    - ketchup
    - ketchup bottle
    - mustard bottle
    - sauce
    varied:
      large_diameter: 0.3333333333
      medium_wrap: 0.3333333333
      small_diameter: 0.3333333333
    assumed: true
    provenance: 'assumed: the plausible Feix types for its shape and use (Feix et al. 2016''s object examples, the paper''s
      table for similar objects), equal weights; no labelled images'
  milk_carton:
    label: MilkCarton
    synonyms:
    - milk
    - carton
    - juice carton
    - juice box
    varied:
      large_diameter: 0.3333333333
      medium_wrap: 0.3333333333
      sphere_4_finger: 0.3333333333
    assumed: true
    provenance: 'assumed: the plausible Feix types for its shape and use (Feix et al. 2016''s object examples, the paper''s
      table for similar objects), equal weights; no labelled images'
  shampoo_bottle:
    label: ShampooBottle
    synonyms:
    - shampoo
    - lotion bottle
    - soap bottle
    - dish soap
    varied:
      large_diameter: 0.5
      medium_wrap: 0.5
    assumed: true
    provenance: 'assumed: the plausible Feix types for its shape and use (Feix et al. 2016''s object examples, the paper''s
      table for similar objects), equal weights; no labelled images'
  pill_bottle:
    label: PillBottle
    synonyms:
    - medicine bottle
    - pill box
    - vitamin bottle
    varied:
      medium_wrap: 0.3333333333
      precision_sphere: 0.3333333333
      tripod: 0.3333333333
    assumed: true
    provenance: 'assumed: the plausible Feix types for its shape and use (Feix et al. 2016''s object examples, the paper''s
      table for similar objects), equal weights; no labelled images'
  salt_shaker:
    label: SaltShaker
    synonyms:
    - salt
    - pepper shaker
    - pepper
    - spice jar
    varied:
      medium_wrap: 0.3333333333
      precision_sphere: 0.3333333333
      tripod: 0.3333333333
    assumed: true
    provenance: 'assumed: the plausible Feix types for its shape and use (Feix et al. 2016''s object examples, the paper''s
      table for similar objects), equal weights; no labelled images'
  yogurt_cup:
    label: YogurtCup
    synonyms:
    - yogurt
    - yoghurt
    - yogurt pot
    - pudding cup
    varied:
      large_diameter: 0.3333333333
      precision_sphere: 0.3333333333
      sphere_4_finger: 0.3333333333
    assumed: true
    provenance: 'assumed: the plausible Feix types for its shape and use (Feix et al. 2016''s object examples, the paper''s
      table for similar objects), equal weights; no labelled images'
  candle:
    label: Candle
    synonyms:
    - pillar candle
    - tea light holder
    varied:
      medium_wrap: 0.3333333333
      large_diameter: 0.3333333333
      precision_sphere: 0.3333333333
    assumed: true
    provenance: 'assumed: the plausible Feix types for its shape and use (Feix et al. 2016''s object examples, the paper''s
      table for similar objects), equal weights; no labelled images'
  flashlight:
    label: Flashlight
    synonyms:
    - torch
    - flash light
    varied:
      medium_wrap: 0.5
      small_diameter: 0.5
    assumed: true
    provenance: 'assumed: the plausible Feix types for its shape and use (Feix et al. 2016''s object examples, the paper''s
      table for similar objects), equal weights; no labelled images'
  orange:
    label: Orange
    synonyms:
    - mandarin
    - tangerine
    - clementine
    varied:
      power_sphere: 0.3333333333
      sphere_4_finger: 0.3333333333
      precision_sphere: 0.3333333333
    assumed: true
    provenance: 'assumed: the plausible Feix types for its shape and use (Feix et al. 2016''s object examples, the paper''s
      table for similar objects), equal weights; no labelled images'
  lemon:
    label: Lemon
    synonyms:
    - lime
    varied:
      power_sphere: 0.3333333333
      precision_sphere: 0.3333333333
      sphere_4_finger: 0.3333333333
    assumed: true
    provenance: 'assumed: the plausible Feix types for its shape and use (Feix et al. 2016''s object examples, the paper''s
      table for similar objects), equal weights; no labelled images'
  tomato:
    label: Tomato
    synonyms:
    - tomatoes
    varied:
      power_sphere: 0.3333333333
      precision_sphere: 0.3333333333
      sphere_4_finger: 0.3333333333
    assumed: true
    provenance: 'assumed: the plausible Feix types for its shape and use (Feix et al. 2016''s object examples, the paper''s
      table for similar objects), equal weights; no labelled images'
  onion:
    label: Onion
    synonyms:
    - red onion
    - shallot
    varied:
      power_sphere: 0.5
      sphere_4_finger: 0.5
    assumed: true
    provenance: 'assumed: the plausible Feix types for its shape and use (Feix et al. 2016''s object examples, the paper''s
      table for similar objects), equal weights; no labelled images'
  potato:
    label: Potato
    synonyms:
    - potatoes
    - sweet potato
    varied:
      power_sphere: 0.3333333333
      sphere_4_finger: 0.3333333333
      large_diameter: 0.3333333333
    assumed: true
    provenance: 'assumed: the plausible Feix types for its shape and use (Feix et al. 2016''s object examples, the paper''s
      table for similar objects), equal weights; no labelled images'
  egg:
    label: Egg
    synonyms:
    - boiled egg
    - chicken egg
    varied:
      precision_sphere: 0.3333333333
      tripod: 0.3333333333
      sphere_4_finger: 0.3333333333
    assumed: true
    provenance: 'assumed: the plausible Feix types for its shape and use (Feix et al. 2016''s object examples, the paper''s
      table for similar objects), equal weights; no labelled images'
  strawberry:
    label: Strawberry
    synonyms:
    - berry
    - cherry
    varied:
      tripod: 0.3333333333
      precision_sphere: 0.3333333333
      prismatic_2_finger: 0.3333333333
    assumed: true
    provenance: 'assumed: the plausible Feix types for its shape and use (Feix et al. 2016''s object examples, the paper''s
      table for similar objects), equal weights; no labelled images'
  tennis_ball:
    label: TennisBall
    synonyms:
    - ball
    - rubber ball
    varied:
      power_sphere: 0.3333333333
      precision_sphere: 0.3333333333
      sphere_4_finger: 0.3333333333
    assumed: true
    provenance: 'assumed: the plausible Feix types for its shape and use (Feix et al. 2016''s object examples, the paper''s
      table for similar objects), equal weights; no labelled images'
  carrot:
    label: Carrot
    synonyms:
    - carrots
    - parsnip
    varied:
      small_diameter: 0.3333333333
      medium_wrap: 0.3333333333
      tripod: 0.3333333333
    assumed: true
    provenance: 'assumed: the plausible Feix types for its shape and use (Feix et al. 2016''s object examples, the paper''s
      table for similar objects), equal weights; no labelled images'
  cucumber:
    label: Cucumber
    synonyms:
    - courgette
    - zucchini
    varied:
      large_diameter: 0.5
      medium_wrap: 0.5
    assumed: true
    provenance: 'assumed: the plausible Feix types for its shape and use (Feix et al. 2016''s object examples, the paper''s
      table for similar objects), equal weights; no labelled images'
  bread_loaf:
    label: BreadLoaf
    synonyms:
    - bread
    - loaf
    - loaf of bread
    varied:
      large_diameter: 0.3333333333
      prismatic_4_finger: 0.3333333333
      sphere_4_finger: 0.3333333333
    assumed: true
    provenance: 'assumed: the plausible Feix types for its shape and use (Feix et al. 2016''s object examples, the paper''s
      table for similar objects), equal weights; no labelled images'
  bread_slice:
    label: BreadSlice
    synonyms:
    - slice of bread
    - toast
    - sandwich
    varied:
      prismatic_2_finger: 0.3333333333
      prismatic_4_finger: 0.3333333333
      extension_type: 0.3333333333
    assumed: true
    provenance: 'assumed: the plausible Feix types for its shape and use (Feix et al. 2016''s object examples, the paper''s
      table for similar objects), equal weights; no labelled images'
  cheese:
    label: Cheese
    synonyms:
    - cheese block
    - piece of cheese
    - wedge of cheese
    varied:
      prismatic_4_finger: 0.3333333333
      large_diameter: 0.3333333333
      prismatic_2_finger: 0.3333333333
    assumed: true
    provenance: 'assumed: the plausible Feix types for its shape and use (Feix et al. 2016''s object examples, the paper''s
      table for similar objects), equal weights; no labelled images'
  butter:
    label: Butter
    synonyms:
    - butter block
    - stick of butter
    - margarine
    varied:
      prismatic_4_finger: 0.3333333333
      prismatic_2_finger: 0.3333333333
      medium_wrap: 0.3333333333
    assumed: true
    provenance: 'assumed: the plausible Feix types for its shape and use (Feix et al. 2016''s object examples, the paper''s
      table for similar objects), equal weights; no labelled images'
  chocolate_bar:
    label: ChocolateBar
    synonyms:
    - chocolate
    - candy bar
    - snack bar
    varied:
      prismatic_4_finger: 0.3333333333
      prismatic_2_finger: 0.3333333333
      extension_type: 0.3333333333
    assumed: true
    provenance: 'assumed: the plausible Feix types for its shape and use (Feix et al. 2016''s object examples, the paper''s
      table for similar objects), equal weights; no labelled images'
  cereal_box:
    label: CerealBox
    synonyms:
    - cereal
    - box of cereal
    - cornflakes
    varied:
      medium_wrap: 0.3333333333
      large_diameter: 0.3333333333
      sphere_4_finger: 0.3333333333
    assumed: true
    provenance: 'assumed: the plausible Feix types for its shape and use (Feix et al. 2016''s object examples, the paper''s
      table for similar objects), equal weights; no labelled images'
  tissue_box:
    label: TissueBox
    synonyms:
    - tissues
    - box of tissues
    - kleenex
    varied:
      prismatic_4_finger: 0.3333333333
      power_disk: 0.3333333333
      sphere_4_finger: 0.3333333333
    assumed: true
    provenance: 'assumed: the plausible Feix types for its shape and use (Feix et al. 2016''s object examples, the paper''s
      table for similar objects), equal weights; no labelled images'
  food_container:
    label: FoodContainer
    synonyms:
    - tupperware
    - lunch box
    - plastic container
    - container
    varied:
      prismatic_4_finger: 0.3333333333
      power_disk: 0.3333333333
      large_diameter: 0.3333333333
    assumed: true
    provenance: 'assumed: the plausible Feix types for its shape and use (Feix et al. 2016''s object examples, the paper''s
      table for similar objects), equal weights; no labelled images'
  cutting_board:
    label: CuttingBoard
    synonyms:
    - chopping board
    - board
    - bread board
    varied:
      extension_type: 0.5
      prismatic_4_finger: 0.5
    assumed: true
    provenance: 'assumed: the plausible Feix types for its shape and use (Feix et al. 2016''s object examples, the paper''s
      table for similar objects), equal weights; no labelled images'
  wooden_spoon:
    label: WoodenSpoon
    synonyms:
    - cooking spoon
    - ladle
    - spatula spoon
    varied:
      small_diameter: 0.3333333333
      tripod: 0.3333333333
      adducted_thumb: 0.3333333333
    assumed: true
    provenance: 'assumed: the plausible Feix types for its shape and use (Feix et al. 2016''s object examples, the paper''s
      table for similar objects), equal weights; no labelled images'
  chopsticks:
    label: Chopsticks
    synonyms:
    - chopstick
    varied:
      tripod: 0.5
      prismatic_2_finger: 0.5
    assumed: true
    provenance: 'assumed: the plausible Feix types for its shape and use (Feix et al. 2016''s object examples, the paper''s
      table for similar objects), equal weights; no labelled images'
  tv_remote:
    label: TvRemote
    synonyms:
    - remote
    - remote control
    - controller
    varied:
      prismatic_4_finger: 0.3333333333
      medium_wrap: 0.3333333333
      extension_type: 0.3333333333
    assumed: true
    provenance: 'assumed: the plausible Feix types for its shape and use (Feix et al. 2016''s object examples, the paper''s
      table for similar objects), equal weights; no labelled images'
  mobile_phone:
    label: MobilePhone
    synonyms:
    - phone
    - smartphone
    - cell phone
    - mobile
    varied:
      prismatic_4_finger: 0.3333333333
      extension_type: 0.3333333333
      prismatic_2_finger: 0.3333333333
    assumed: true
    provenance: 'assumed: the plausible Feix types for its shape and use (Feix et al. 2016''s object examples, the paper''s
      table for similar objects), equal weights; no labelled images'
  book:
    label: Book
    synonyms:
    - notebook
    - paperback
    - magazine
    varied:
      prismatic_4_finger: 0.3333333333
      extension_type: 0.3333333333
      power_disk: 0.3333333333
    assumed: true
    provenance: 'assumed: the plausible Feix types for its shape and use (Feix et al. 2016''s object examples, the paper''s
      table for similar objects), equal weights; no labelled images'
  pen:
    label: Pen
    synonyms:
    - pencil
    - marker
    - ballpoint pen
    - crayon
    varied:
      tripod: 0.5
      prismatic_2_finger: 0.5
    assumed: true
    provenance: 'assumed: the plausible Feix types for its shape and use (Feix et al. 2016''s object examples, the paper''s
      table for similar objects), equal weights; no labelled images'
  scissors:
    label: Scissors
    synonyms:
    - pair of scissors
    - shears
    varied:
      tripod: 0.5
      prismatic_3_finger: 0.5
    assumed: true
    provenance: 'assumed: the plausible Feix types for its shape and use (Feix et al. 2016''s object examples, the paper''s
      table for similar objects), equal weights; no labelled images'
  screwdriver:
    label: Screwdriver
    synonyms:
    - screw driver
    varied:
      medium_wrap: 0.3333333333
      small_diameter: 0.3333333333
      tripod: 0.3333333333
    assumed: true
    provenance: 'assumed: the plausible Feix types for its shape and use (Feix et al. 2016''s object examples, the paper''s
      table for similar objects), equal weights; no labelled images'
  hammer:
    label: Hammer
    synonyms:
    - mallet
    varied:
      small_diameter: 0.5
      medium_wrap: 0.5
    assumed: true
    provenance: 'assumed: the plausible Feix types for its shape and use (Feix et al. 2016''s object examples, the paper''s
      table for similar objects), equal weights; no labelled images'
  toothbrush:
    label: Toothbrush
    synonyms:
    - tooth brush
    - brush
    varied:
      tripod: 0.3333333333
      prismatic_3_finger: 0.3333333333
      small_diameter: 0.3333333333
    assumed: true
    provenance: 'assumed: the plausible Feix types for its shape and use (Feix et al. 2016''s object examples, the paper''s
      table for similar objects), equal weights; no labelled images'
  keys:
    label: Keys
    synonyms:
    - key
    - keyring
    - bunch of keys
    varied:
      prismatic_2_finger: 0.5
      tripod: 0.5
    assumed: true
    provenance: 'assumed: the plausible Feix types for its shape and use (Feix et al. 2016''s object examples, the paper''s
      table for similar objects), equal weights; no labelled images'
  soap_bar:
    label: SoapBar
    synonyms:
    - soap
    - bar of soap
    varied:
      prismatic_4_finger: 0.3333333333
      precision_sphere: 0.3333333333
      power_disk: 0.3333333333
    assumed: true
    provenance: 'assumed: the plausible Feix types for its shape and use (Feix et al. 2016''s object examples, the paper''s
      table for similar objects), equal weights; no labelled images'
