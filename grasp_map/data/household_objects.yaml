# Catalog stand-ins of the everyday objects in lfo/data/household.yaml, in the format of
# objects.yaml (object frame at the bottom centre, z up; lying objects along x; metres, kg).
# Sizes and masses are typical values of such items, judged, not measured; grips follow
# the shapes: side (body) and top grips for standing objects, a top grip for round ones,
# the handle half of lying tools, the edge and top of flat things.
format: lfo-objects
version: 1
source: approximate outer dimensions and masses of common household items (judgement; not measured)
objects:
  water_bottle:
    ycb_id: null
    shape: cylinder
    size: [0.065, 0.065, 0.22]
    mass_kg: 0.35
    parts:
    - role: body
      cylinder: 0.0325
      fromto: [0, 0, 0, 0, 0, 0.22]
    grips:
      body:
        center: [0, 0, 0.09]
        axis: [0, 0, 1]
        approach: [1, 0, 0]
        span: 0.065
      top:
        center: [0, 0, 0.206]
        axis: [0, 1, 0]
        approach: [0, 0, -1]
        span: 0.065
        depth: 0.028
  wine_bottle:
    ycb_id: null
    shape: cylinder
    size: [0.075, 0.075, 0.3]
    mass_kg: 1.2
    parts:
    - role: body
      cylinder: 0.0375
      fromto: [0, 0, 0, 0, 0, 0.3]
    grips:
      body:
        center: [0, 0, 0.09]
        axis: [0, 0, 1]
        approach: [1, 0, 0]
        span: 0.075
      top:
        center: [0, 0, 0.286]
        axis: [0, 1, 0]
        approach: [0, 0, -1]
        span: 0.075
        depth: 0.028
  glass_jar:
    ycb_id: null
    shape: cylinder
    size: [0.08, 0.08, 0.11]
    mass_kg: 0.35
    parts:
    - role: body
      cylinder: 0.04
      fromto: [0, 0, 0, 0, 0, 0.11]
    grips:
      body:
        center: [0, 0, 0.055]
        axis: [0, 0, 1]
        approach: [1, 0, 0]
        span: 0.08
      top:
        center: [0, 0, 0.096]
        axis: [0, 1, 0]
        approach: [0, 0, -1]
        span: 0.08
        depth: 0.028
  soda_can:
    ycb_id: null
    shape: cylinder
    size: [0.066, 0.066, 0.122]
    mass_kg: 0.37
    parts:
    - role: body
      cylinder: 0.033
      fromto: [0, 0, 0, 0, 0, 0.122]
    grips:
      body:
        center: [0, 0, 0.061]
        axis: [0, 0, 1]
        approach: [1, 0, 0]
        span: 0.066
      top:
        center: [0, 0, 0.108]
        axis: [0, 1, 0]
        approach: [0, 0, -1]
        span: 0.066
        depth: 0.028
  drinking_glass:
    ycb_id: null
    shape: cylinder
    size: [0.075, 0.075, 0.12]
    mass_kg: 0.25
    parts:
    - role: body
      cylinder: 0.0375
      fromto: [0, 0, 0, 0, 0, 0.12]
    grips:
      body:
        center: [0, 0, 0.06]
        axis: [0, 0, 1]
        approach: [1, 0, 0]
        span: 0.075
      top:
        center: [0, 0, 0.106]
        axis: [0, 1, 0]
        approach: [0, 0, -1]
        span: 0.075
        depth: 0.028
  paper_cup:
    ycb_id: null
    shape: cylinder
    size: [0.08, 0.08, 0.1]
    mass_kg: 0.05
    parts:
    - role: body
      cylinder: 0.04
      fromto: [0, 0, 0, 0, 0, 0.1]
    grips:
      body:
        center: [0, 0, 0.05]
        axis: [0, 0, 1]
        approach: [1, 0, 0]
        span: 0.08
      top:
        center: [0, 0, 0.086]
        axis: [0, 1, 0]
        approach: [0, 0, -1]
        span: 0.08
        depth: 0.028
  thermos:
    ycb_id: null
    shape: cylinder
    size: [0.07, 0.07, 0.25]
    mass_kg: 0.45
    parts:
    - role: body
      cylinder: 0.035
      fromto: [0, 0, 0, 0, 0, 0.25]
    grips:
      body:
        center: [0, 0, 0.09]
        axis: [0, 0, 1]
        approach: [1, 0, 0]
        span: 0.07
      top:
        center: [0, 0, 0.236]
        axis: [0, 1, 0]
        approach: [0, 0, -1]
        span: 0.07
        depth: 0.028
  sauce_bottle:
    ycb_id: null
    shape: cylinder
    size: [0.06, 0.06, 0.19]
    mass_kg: 0.4
    parts:
    - role: body
      cylinder: 0.03
      fromto: [0, 0, 0, 0, 0, 0.19]
    grips:
      body:
        center: [0, 0, 0.09]
        axis: [0, 0, 1]
        approach: [1, 0, 0]
        span: 0.06
      top:
        center: [0, 0, 0.176]
        axis: [0, 1, 0]
        approach: [0, 0, -1]
        span: 0.06
        depth: 0.028
  milk_carton:
    ycb_id: null
    shape: box
    size: [0.07, 0.07, 0.2]
    mass_kg: 1.0
    parts:
    - role: body
      box: [0.035, 0.035, 0.1]
      pos: [0, 0, 0.1]
    grips:
      body:
        center: [0, 0, 0.09]
        axis: [0, 0, 1]
        approach: [0, -1, 0]
        span: 0.07
        depth: 0.07
      top:
        center: [0, 0, 0.186]
        axis: [0, 1, 0]
        approach: [0, 0, -1]
        span: 0.07
        depth: 0.028
  shampoo_bottle:
    ycb_id: null
    shape: box
    size: [0.05, 0.07, 0.2]
    mass_kg: 0.4
    parts:
    - role: body
      box: [0.025, 0.035, 0.1]
      pos: [0, 0, 0.1]
    grips:
      body:
        center: [0, 0, 0.09]
        axis: [0, 0, 1]
        approach: [0, -1, 0]
        span: 0.05
        depth: 0.07
      top:
        center: [0, 0, 0.186]
        axis: [0, 1, 0]
        approach: [0, 0, -1]
        span: 0.05
        depth: 0.028
  pill_bottle:
    ycb_id: null
    shape: cylinder
    size: [0.04, 0.04, 0.075]
    mass_kg: 0.05
    parts:
    - role: body
      cylinder: 0.02
      fromto: [0, 0, 0, 0, 0, 0.075]
    grips:
      body:
        center: [0, 0, 0.0375]
        axis: [0, 0, 1]
        approach: [1, 0, 0]
        span: 0.04
      top:
        center: [0, 0, 0.061]
        axis: [0, 1, 0]
        approach: [0, 0, -1]
        span: 0.04
        depth: 0.028
  salt_shaker:
    ycb_id: null
    shape: cylinder
    size: [0.04, 0.04, 0.09]
    mass_kg: 0.1
    parts:
    - role: body
      cylinder: 0.02
      fromto: [0, 0, 0, 0, 0, 0.09]
    grips:
      body:
        center: [0, 0, 0.045]
        axis: [0, 0, 1]
        approach: [1, 0, 0]
        span: 0.04
      top:
        center: [0, 0, 0.076]
        axis: [0, 1, 0]
        approach: [0, 0, -1]
        span: 0.04
        depth: 0.028
  yogurt_cup:
    ycb_id: null
    shape: cylinder
    size: [0.07, 0.07, 0.08]
    mass_kg: 0.15
    parts:
    - role: body
      cylinder: 0.035
      fromto: [0, 0, 0, 0, 0, 0.08]
    grips:
      body:
        center: [0, 0, 0.04]
        axis: [0, 0, 1]
        approach: [1, 0, 0]
        span: 0.07
      top:
        center: [0, 0, 0.066]
        axis: [0, 1, 0]
        approach: [0, 0, -1]
        span: 0.07
        depth: 0.028
  candle:
    ycb_id: null
    shape: cylinder
    size: [0.05, 0.05, 0.1]
    mass_kg: 0.15
    parts:
    - role: body
      cylinder: 0.025
      fromto: [0, 0, 0, 0, 0, 0.1]
    grips:
      body:
        center: [0, 0, 0.05]
        axis: [0, 0, 1]
        approach: [1, 0, 0]
        span: 0.05
      top:
        center: [0, 0, 0.086]
        axis: [0, 1, 0]
        approach: [0, 0, -1]
        span: 0.05
        depth: 0.028
  flashlight:
    ycb_id: null
    shape: capsule
    size: [0.18, 0.035, 0.035]
    mass_kg: 0.15
    parts:
    - role: body
      capsule: 0.0175
      fromto: [-0.0725, 0, 0.0175, 0.0725, 0, 0.0175]
    grips:
      body:
        center: [0, 0, 0.0175]
        axis: [1, 0, 0]
        approach: [0, 0, -1]
        span: 0.035
  orange:
    ycb_id: null
    shape: sphere
    size: [0.075, 0.075, 0.075]
    mass_kg: 0.15
    parts:
    - role: body
      sphere: 0.0375
      pos: [0, 0, 0.0375]
    grips:
      body:
        center: [0, 0, 0.0375]
        axis: [0, 1, 0]
        approach: [0, 0, -1]
        span: 0.075
  lemon:
    ycb_id: null
    shape: sphere
    size: [0.06, 0.06, 0.06]
    mass_kg: 0.1
    parts:
    - role: body
      sphere: 0.03
      pos: [0, 0, 0.03]
    grips:
      body:
        center: [0, 0, 0.03]
        axis: [0, 1, 0]
        approach: [0, 0, -1]
        span: 0.06
  tomato:
    ycb_id: null
    shape: sphere
    size: [0.065, 0.065, 0.065]
    mass_kg: 0.12
    parts:
    - role: body
      sphere: 0.0325
      pos: [0, 0, 0.0325]
    grips:
      body:
        center: [0, 0, 0.0325]
        axis: [0, 1, 0]
        approach: [0, 0, -1]
        span: 0.065
  onion:
    ycb_id: null
    shape: sphere
    size: [0.07, 0.07, 0.07]
    mass_kg: 0.15
    parts:
    - role: body
      sphere: 0.035
      pos: [0, 0, 0.035]
    grips:
      body:
        center: [0, 0, 0.035]
        axis: [0, 1, 0]
        approach: [0, 0, -1]
        span: 0.07
  potato:
    ycb_id: null
    shape: ellipsoid
    size: [0.09, 0.06, 0.05]
    mass_kg: 0.2
    parts:
    - role: body
      ellipsoid: [0.045, 0.03, 0.025]
      pos: [0, 0, 0.025]
    grips:
      body:
        center: [0, 0, 0.025]
        axis: [1, 0, 0]
        approach: [0, 0, -1]
        span: 0.06
  egg:
    ycb_id: null
    shape: ellipsoid
    size: [0.045, 0.045, 0.057]
    mass_kg: 0.06
    parts:
    - role: body
      ellipsoid: [0.0225, 0.0225, 0.0285]
      pos: [0, 0, 0.0285]
    grips:
      body:
        center: [0, 0, 0.0285]
        axis: [0, 1, 0]
        approach: [0, 0, -1]
        span: 0.045
  strawberry:
    ycb_id: null
    shape: sphere
    size: [0.03, 0.03, 0.03]
    mass_kg: 0.02
    parts:
    - role: body
      sphere: 0.015
      pos: [0, 0, 0.015]
    grips:
      body:
        center: [0, 0, 0.015]
        axis: [0, 1, 0]
        approach: [0, 0, -1]
        span: 0.03
  tennis_ball:
    ycb_id: null
    shape: sphere
    size: [0.067, 0.067, 0.067]
    mass_kg: 0.058
    parts:
    - role: body
      sphere: 0.0335
      pos: [0, 0, 0.0335]
    grips:
      body:
        center: [0, 0, 0.0335]
        axis: [0, 1, 0]
        approach: [0, 0, -1]
        span: 0.067
  carrot:
    ycb_id: null
    shape: capsule
    size: [0.18, 0.03, 0.03]
    mass_kg: 0.07
    parts:
    - role: body
      capsule: 0.015
      fromto: [-0.075, 0, 0.015, 0.075, 0, 0.015]
    grips:
      body:
        center: [0, 0, 0.015]
        axis: [1, 0, 0]
        approach: [0, 0, -1]
        span: 0.03
  cucumber:
    ycb_id: null
    shape: capsule
    size: [0.2, 0.045, 0.045]
    mass_kg: 0.3
    parts:
    - role: body
      capsule: 0.0225
      fromto: [-0.0775, 0, 0.0225, 0.0775, 0, 0.0225]
    grips:
      body:
        center: [0, 0, 0.0225]
        axis: [1, 0, 0]
        approach: [0, 0, -1]
        span: 0.045
  bread_loaf:
    ycb_id: null
    shape: box
    size: [0.12, 0.25, 0.1]
    mass_kg: 0.5
    parts:
    - role: body
      box: [0.06, 0.125, 0.05]
      pos: [0, 0, 0.05]
    grips:
      body:
        center: [0, 0, 0.05]
        axis: [0, 1, 0]
        approach: [0, 0, -1]
        span: 0.12
        depth: 0.1
      edge:
        center: [0.04, 0, 0.05]
        axis: [0, 1, 0]
        approach: [0, 0, -1]
        span: 0.1
      top:
        center: [0, 0, 0.1]
        axis: [0, 1, 0]
        approach: [0, 0, -1]
        span: 0.12
        depth: 0.1
  bread_slice:
    ycb_id: null
    shape: box
    size: [0.11, 0.12, 0.015]
    mass_kg: 0.03
    parts:
    - role: body
      box: [0.055, 0.06, 0.0075]
      pos: [0, 0, 0.0075]
    grips:
      body:
        center: [0, 0, 0.0075]
        axis: [0, 1, 0]
        approach: [0, 0, -1]
        span: 0.11
        depth: 0.015
      edge:
        center: [0.035, 0, 0.0075]
        axis: [0, 1, 0]
        approach: [0, 0, -1]
        span: 0.015
      top:
        center: [0, 0, 0.015]
        axis: [0, 1, 0]
        approach: [0, 0, -1]
        span: 0.11
        depth: 0.015
  cheese:
    ycb_id: null
    shape: box
    size: [0.06, 0.1, 0.05]
    mass_kg: 0.25
    parts:
    - role: body
      box: [0.03, 0.05, 0.025]
      pos: [0, 0, 0.025]
    grips:
      body:
        center: [0, 0, 0.025]
        axis: [0, 1, 0]
        approach: [0, 0, -1]
        span: 0.06
        depth: 0.05
      edge:
        center: [0.01, 0, 0.025]
        axis: [0, 1, 0]
        approach: [0, 0, -1]
        span: 0.05
      top:
        center: [0, 0, 0.05]
        axis: [0, 1, 0]
        approach: [0, 0, -1]
        span: 0.06
        depth: 0.05
  butter:
    ycb_id: null
    shape: box
    size: [0.065, 0.12, 0.035]
    mass_kg: 0.25
    parts:
    - role: body
      box: [0.0325, 0.06, 0.0175]
      pos: [0, 0, 0.0175]
    grips:
      body:
        center: [0, 0, 0.0175]
        axis: [0, 1, 0]
        approach: [0, 0, -1]
        span: 0.065
        depth: 0.035
      edge:
        center: [0.0125, 0, 0.0175]
        axis: [0, 1, 0]
        approach: [0, 0, -1]
        span: 0.035
      top:
        center: [0, 0, 0.035]
        axis: [0, 1, 0]
        approach: [0, 0, -1]
        span: 0.065
        depth: 0.035
  chocolate_bar:
    ycb_id: null
    shape: box
    size: [0.15, 0.07, 0.01]
    mass_kg: 0.1
    parts:
    - role: body
      box: [0.075, 0.035, 0.005]
      pos: [0, 0, 0.005]
    grips:
      body:
        center: [0, 0, 0.005]
        axis: [1, 0, 0]
        approach: [0, 0, -1]
        span: 0.07
        depth: 0.01
      edge:
        center: [0.055, 0, 0.005]
        axis: [0, 1, 0]
        approach: [0, 0, -1]
        span: 0.01
      top:
        center: [0, 0, 0.01]
        axis: [0, 1, 0]
        approach: [0, 0, -1]
        span: 0.07
        depth: 0.01
  cereal_box:
    ycb_id: null
    shape: box
    size: [0.07, 0.19, 0.28]
    mass_kg: 0.4
    parts:
    - role: body
      box: [0.035, 0.095, 0.14]
      pos: [0, 0, 0.14]
    grips:
      body:
        center: [0, 0, 0.09]
        axis: [0, 0, 1]
        approach: [0, -1, 0]
        span: 0.07
        depth: 0.19
      top:
        center: [0, 0, 0.266]
        axis: [0, 1, 0]
        approach: [0, 0, -1]
        span: 0.07
        depth: 0.028
  tissue_box:
    ycb_id: null
    shape: box
    size: [0.12, 0.24, 0.09]
    mass_kg: 0.2
    parts:
    - role: body
      box: [0.06, 0.12, 0.045]
      pos: [0, 0, 0.045]
    grips:
      body:
        center: [0, 0, 0.045]
        axis: [0, 1, 0]
        approach: [0, 0, -1]
        span: 0.12
        depth: 0.09
      edge:
        center: [0.04, 0, 0.045]
        axis: [0, 1, 0]
        approach: [0, 0, -1]
        span: 0.09
      top:
        center: [0, 0, 0.09]
        axis: [0, 1, 0]
        approach: [0, 0, -1]
        span: 0.12
        depth: 0.09
  food_container:
    ycb_id: null
    shape: box
    size: [0.15, 0.15, 0.07]
    mass_kg: 0.15
    parts:
    - role: body
      box: [0.075, 0.075, 0.035]
      pos: [0, 0, 0.035]
    grips:
      body:
        center: [0, 0, 0.035]
        axis: [1, 0, 0]
        approach: [0, 0, -1]
        span: 0.15
        depth: 0.07
      edge:
        center: [0.055, 0, 0.035]
        axis: [0, 1, 0]
        approach: [0, 0, -1]
        span: 0.07
      top:
        center: [0, 0, 0.07]
        axis: [0, 1, 0]
        approach: [0, 0, -1]
        span: 0.15
        depth: 0.07
  cutting_board:
    ycb_id: null
    shape: box
    size: [0.3, 0.2, 0.015]
    mass_kg: 0.6
    parts:
    - role: body
      box: [0.15, 0.1, 0.0075]
      pos: [0, 0, 0.0075]
    grips:
      body:
        center: [0, 0, 0.0075]
        axis: [1, 0, 0]
        approach: [0, 0, -1]
        span: 0.2
        depth: 0.015
      edge:
        center: [0.13, 0, 0.0075]
        axis: [0, 1, 0]
        approach: [0, 0, -1]
        span: 0.015
      top:
        center: [0, 0, 0.015]
        axis: [0, 1, 0]
        approach: [0, 0, -1]
        span: 0.2
        depth: 0.015
  wooden_spoon:
    ycb_id: null
    shape: thin_box
    size: [0.3, 0.04, 0.015]
    mass_kg: 0.05
    parts:
    - role: body
      box: [0.15, 0.02, 0.0075]
      pos: [0, 0, 0.0075]
    grips:
      handle:
        center: [-0.075, 0, 0.0075]
        axis: [1, 0, 0]
        approach: [0, 0, -1]
        span: 0.04
        depth: 0.015
  chopsticks:
    ycb_id: null
    shape: thin_box
    size: [0.24, 0.012, 0.01]
    mass_kg: 0.02
    parts:
    - role: body
      box: [0.12, 0.006, 0.005]
      pos: [0, 0, 0.005]
    grips:
      handle:
        center: [-0.06, 0, 0.005]
        axis: [1, 0, 0]
        approach: [0, 0, -1]
        span: 0.012
        depth: 0.01
  tv_remote:
    ycb_id: null
    shape: box
    size: [0.18, 0.05, 0.02]
    mass_kg: 0.12
    parts:
    - role: body
      box: [0.09, 0.025, 0.01]
      pos: [0, 0, 0.01]
    grips:
      body:
        center: [0, 0, 0.01]
        axis: [1, 0, 0]
        approach: [0, 0, -1]
        span: 0.05
        depth: 0.02
      edge:
        center: [0.07, 0, 0.01]
        axis: [0, 1, 0]
        approach: [0, 0, -1]
        span: 0.02
      top:
        center: [0, 0, 0.02]
        axis: [0, 1, 0]
        approach: [0, 0, -1]
        span: 0.05
        depth: 0.02
  mobile_phone:
    ycb_id: null
    shape: box
    size: [0.15, 0.075, 0.009]
    mass_kg: 0.18
    parts:
    - role: body
      box: [0.075, 0.0375, 0.0045]
      pos: [0, 0, 0.0045]
    grips:
      body:
        center: [0, 0, 0.0045]
        axis: [1, 0, 0]
        approach: [0, 0, -1]
        span: 0.075
        depth: 0.009
      edge:
        center: [0.055, 0, 0.0045]
        axis: [0, 1, 0]
        approach: [0, 0, -1]
        span: 0.009
      top:
        center: [0, 0, 0.009]
        axis: [0, 1, 0]
        approach: [0, 0, -1]
        span: 0.075
        depth: 0.009
  book:
    ycb_id: null
    shape: box
    size: [0.22, 0.15, 0.03]
    mass_kg: 0.5
    parts:
    - role: body
      box: [0.11, 0.075, 0.015]
      pos: [0, 0, 0.015]
    grips:
      body:
        center: [0, 0, 0.015]
        axis: [1, 0, 0]
        approach: [0, 0, -1]
        span: 0.15
        depth: 0.03
      edge:
        center: [0.09, 0, 0.015]
        axis: [0, 1, 0]
        approach: [0, 0, -1]
        span: 0.03
      top:
        center: [0, 0, 0.03]
        axis: [0, 1, 0]
        approach: [0, 0, -1]
        span: 0.15
        depth: 0.03
  pen:
    ycb_id: null
    shape: capsule
    size: [0.14, 0.01, 0.01]
    mass_kg: 0.01
    parts:
    - role: body
      capsule: 0.005
      fromto: [-0.065, 0, 0.005, 0.065, 0, 0.005]
    grips:
      body:
        center: [0, 0, 0.005]
        axis: [1, 0, 0]
        approach: [0, 0, -1]
        span: 0.01
  scissors:
    ycb_id: null
    shape: thin_box
    size: [0.2, 0.08, 0.015]
    mass_kg: 0.08
    parts:
    - role: body
      box: [0.1, 0.04, 0.0075]
      pos: [0, 0, 0.0075]
    grips:
      handle:
        center: [-0.05, 0, 0.0075]
        axis: [1, 0, 0]
        approach: [0, 0, -1]
        span: 0.08
        depth: 0.015
  screwdriver:
    ycb_id: null
    shape: capsule
    size: [0.2, 0.03, 0.03]
    mass_kg: 0.1
    parts:
    - role: body
      capsule: 0.015
      fromto: [-0.085, 0, 0.015, 0.085, 0, 0.015]
    grips:
      body:
        center: [0, 0, 0.015]
        axis: [1, 0, 0]
        approach: [0, 0, -1]
        span: 0.03
  hammer:
    ycb_id: null
    shape: thin_box
    size: [0.3, 0.03, 0.025]
    mass_kg: 0.5
    parts:
    - role: body
      box: [0.15, 0.015, 0.0125]
      pos: [0, 0, 0.0125]
    grips:
      handle:
        center: [-0.075, 0, 0.0125]
        axis: [1, 0, 0]
        approach: [0, 0, -1]
        span: 0.03
        depth: 0.025
  toothbrush:
    ycb_id: null
    shape: thin_box
    size: [0.19, 0.02, 0.02]
    mass_kg: 0.02
    parts:
    - role: body
      box: [0.095, 0.01, 0.01]
      pos: [0, 0, 0.01]
    grips:
      handle:
        center: [-0.0475, 0, 0.01]
        axis: [1, 0, 0]
        approach: [0, 0, -1]
        span: 0.02
        depth: 0.02
  keys:
    ycb_id: null
    shape: thin_box
    size: [0.06, 0.025, 0.004]
    mass_kg: 0.03
    parts:
    - role: body
      box: [0.03, 0.0125, 0.002]
      pos: [0, 0, 0.002]
    grips:
      handle:
        center: [-0.015, 0, 0.002]
        axis: [1, 0, 0]
        approach: [0, 0, -1]
        span: 0.025
        depth: 0.004
  soap_bar:
    ycb_id: null
    shape: box
    size: [0.09, 0.06, 0.03]
    mass_kg: 0.1
    parts:
    - role: body
      box: [0.045, 0.03, 0.015]
      pos: [0, 0, 0.015]
    grips:
      body:
        center: [0, 0, 0.015]
        axis: [1, 0, 0]
        approach: [0, 0, -1]
        span: 0.06
        depth: 0.03
      edge:
        center: [0.025, 0, 0.015]
        axis: [0, 1, 0]
        approach: [0, 0, -1]
        span: 0.03
      top:
        center: [0, 0, 0.03]
        axis: [0, 1, 0]
        approach: [0, 0, -1]
        span: 0.06
        depth: 0.03
