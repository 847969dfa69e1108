# The built-in demonstration of `lfo demo`: a rendered first-person image of a right hand
# holding an apple (a look the default model was not trained on), and what the person said.
instruction: "Could you please pick up the red apple with your right hand?"
image: {set: ycb-mimic, object: apple, grasp: power_sphere, index: 0, seed: 7, size: 128}
robots: [panda, ur5_allegro]
