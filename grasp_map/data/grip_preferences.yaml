# Which grip of an object each grasp type uses, in order of preference (first grip the
# object has wins). Grip kinds are defined per object in objects.yaml.
# Palm-opposition wraps hold the body or a handle (a medium wrap also a bottle's neck, where the
# body is too wide for the hand); pad-opposition pinches hold handles,
# edges and rims; sphere and disk grasps come from the top, or hold the rim of a cup or a
# bowl too wide for the hand (the fingertips of a human's sphere grasp ring the rim).
format: lfo-grip-preferences
version: 1
grasp_types:
  large_diameter: [body]
  small_diameter: [handle, stem, neck, body]
  medium_wrap: [body, handle, neck]
  adducted_thumb: [handle, neck, body]
  prismatic_4_finger: [edge, rim, handle, body]
  prismatic_3_finger: [stem, handle, edge, rim, body]
  prismatic_2_finger: [handle, edge, rim, body]
  power_disk: [top, body]
  power_sphere: [body, top]
  precision_sphere: [top, body, rim]
  tripod: [handle, edge, body]
  extension_type: [rim, edge, top]
  sphere_4_finger: [top, body, rim]
