# The built-in example of `lfo demo`: a demonstration as the text-driven half sees it.
# The p(g|i) below is an example CNN output (a hand image in which a power sphere
# grasp of an apple looks much like a precision sphere); `lfo demo` fuses it with the
# affordance of the object named in the instruction.
instruction: "Could you please pick up the red apple with your right hand?"
cnn_output:
  precision_sphere: 0.34
  power_sphere: 0.22
  tripod: 0.14
  sphere_4_finger: 0.12
  prismatic_4_finger: 0.08
  medium_wrap: 0.06
  power_disk: 0.04
truth: power_sphere
seed: 0
