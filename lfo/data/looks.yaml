# Looks of the object stand-ins in the synthetic image sets.
#
# Per object, `ycb` is the canonical look (the training set) and `mimic` lists other
# brands of the same kind of object (the test set): other colours, textures and
# proportions, never a training look. Colours are rgb in [0, 1] per part role (see the
# object catalog); textures (plain, checker, stripes, label, dots, noise, grain) per
# role, default plain; `scale` stretches the object along its x, y, z axes.
format: lfo-looks
version: 1
objects:
  chip_can:
    ycb: {colours: {body: [0.78, 0.10, 0.10], lid: [0.90, 0.78, 0.20]}, textures: {body: label}}
    mimic:
      - {colours: {body: [0.10, 0.55, 0.20], lid: [0.92, 0.92, 0.92]}, textures: {body: stripes}, scale: [1.05, 1.05, 0.8]}
      - {colours: {body: [0.15, 0.25, 0.70], lid: [0.70, 0.70, 0.72]}, textures: {body: dots}, scale: [0.9, 0.9, 1.0]}
  cracker_box:
    ycb: {colours: {body: [0.88, 0.28, 0.08]}, textures: {body: label}}
    mimic:
      - {colours: {body: [0.20, 0.45, 0.80]}, textures: {body: stripes}, scale: [1.0, 0.9, 1.1]}
      - {colours: {body: [0.92, 0.85, 0.30]}, textures: {body: checker}, scale: [0.85, 1.1, 0.9]}
  gelatin_box:
    ycb: {colours: {body: [0.80, 0.10, 0.18]}, textures: {body: stripes}}
    mimic:
      - {colours: {body: [0.95, 0.60, 0.10]}, textures: {body: dots}, scale: [1.1, 0.9, 1.1]}
      - {colours: {body: [0.40, 0.20, 0.60]}, textures: {body: label}, scale: [0.9, 1.1, 0.95]}
  potted_meat_can:
    ycb: {colours: {body: [0.15, 0.25, 0.62], lid: [0.85, 0.75, 0.20]}, textures: {body: label}}
    mimic:
      - {colours: {body: [0.75, 0.20, 0.15], lid: [0.75, 0.75, 0.78]}, textures: {body: checker}, scale: [1.1, 0.9, 1.0]}
      - {colours: {body: [0.20, 0.55, 0.30], lid: [0.90, 0.90, 0.85]}, textures: {body: stripes}, scale: [0.9, 1.05, 1.1]}
  banana:
    ycb: {colours: {body: [0.95, 0.85, 0.25], tip: [0.35, 0.25, 0.10]}, textures: {body: noise}}
    mimic:
      - {colours: {body: [0.65, 0.80, 0.25], tip: [0.25, 0.30, 0.10]}, textures: {body: noise}, scale: [0.85, 1.1, 1.1]}
      - {colours: {body: [0.90, 0.70, 0.20], tip: [0.20, 0.15, 0.08]}, textures: {body: dots}, scale: [1.1, 0.95, 0.95]}
  apple:
    ycb: {colours: {body: [0.78, 0.10, 0.10], stem: [0.35, 0.22, 0.10]}, textures: {body: noise}}
    mimic:
      - {colours: {body: [0.55, 0.80, 0.20], stem: [0.30, 0.20, 0.10]}, textures: {body: noise}, scale: [1.05, 1.05, 0.95]}
      - {colours: {body: [0.85, 0.65, 0.15], stem: [0.30, 0.20, 0.10]}, textures: {body: dots}, scale: [0.9, 0.9, 0.9]}
  peach:
    ycb: {colours: {body: [0.96, 0.58, 0.32]}, textures: {body: noise}}
    mimic:
      - {colours: {body: [0.85, 0.35, 0.35]}, textures: {body: dots}, scale: [1.1, 1.1, 1.05]}
      - {colours: {body: [0.95, 0.78, 0.40]}, textures: {body: noise}, scale: [0.9, 0.9, 0.95]}
  pear:
    ycb: {colours: {body: [0.72, 0.80, 0.30], stem: [0.35, 0.22, 0.10]}, textures: {body: noise}}
    mimic:
      - {colours: {body: [0.70, 0.50, 0.25], stem: [0.30, 0.20, 0.10]}, textures: {body: dots}, scale: [1.05, 1.05, 1.1]}
      - {colours: {body: [0.85, 0.25, 0.15], stem: [0.30, 0.20, 0.10]}, textures: {body: noise}, scale: [0.9, 0.9, 0.9]}
  pitcher:
    ycb: {colours: {body: [0.20, 0.42, 0.82], inside: [0.10, 0.20, 0.40], handle: [0.20, 0.42, 0.82], spout: [0.20, 0.42, 0.82]}}
    mimic:
      - {colours: {body: [0.90, 0.90, 0.88], inside: [0.50, 0.50, 0.50], handle: [0.90, 0.90, 0.88], spout: [0.90, 0.90, 0.88]}, textures: {body: stripes}, scale: [1.1, 1.1, 0.85]}
      - {colours: {body: [0.20, 0.60, 0.35], inside: [0.10, 0.30, 0.18], handle: [0.85, 0.85, 0.85], spout: [0.20, 0.60, 0.35]}, textures: {body: checker}, scale: [0.9, 0.9, 1.05]}
  bleach_cleanser:
    ycb: {colours: {body: [0.93, 0.93, 0.90], shoulder: [0.93, 0.93, 0.90], cap: [0.20, 0.30, 0.80]}, textures: {body: label}}
    mimic:
      - {colours: {body: [0.95, 0.80, 0.20], shoulder: [0.95, 0.80, 0.20], cap: [0.85, 0.15, 0.15]}, textures: {body: stripes}, scale: [1.1, 0.9, 0.9]}
      - {colours: {body: [0.30, 0.70, 0.85], shoulder: [0.30, 0.70, 0.85], cap: [0.95, 0.95, 0.95]}, textures: {body: dots}, scale: [0.9, 1.1, 1.05]}
  glass_cleaner:
    ycb: {colours: {body: [0.40, 0.72, 0.92], shoulder: [0.40, 0.72, 0.92], neck: [0.92, 0.92, 0.92], head: [0.10, 0.22, 0.70], trigger: [0.92, 0.92, 0.92]}, textures: {body: label}}
    mimic:
      - {colours: {body: [0.60, 0.85, 0.45], shoulder: [0.60, 0.85, 0.45], neck: [0.15, 0.15, 0.15], head: [0.95, 0.95, 0.95], trigger: [0.15, 0.15, 0.15]}, textures: {body: stripes}, scale: [0.9, 0.9, 1.05]}
      - {colours: {body: [0.95, 0.55, 0.70], shoulder: [0.95, 0.55, 0.70], neck: [0.90, 0.90, 0.90], head: [0.80, 0.10, 0.30], trigger: [0.90, 0.90, 0.90]}, textures: {body: dots}, scale: [1.1, 1.0, 0.9]}
  wine_glass:
    ycb: {colours: {foot: [0.85, 0.92, 0.96], stem: [0.85, 0.92, 0.96], bowl: [0.85, 0.92, 0.96], inside: [0.60, 0.70, 0.75]}}
    mimic:
      - {colours: {foot: [0.95, 0.85, 0.60], stem: [0.95, 0.85, 0.60], bowl: [0.95, 0.85, 0.60], inside: [0.70, 0.20, 0.25]}, scale: [1.1, 1.1, 0.85]}
      - {colours: {foot: [0.60, 0.80, 0.65], stem: [0.60, 0.80, 0.65], bowl: [0.70, 0.90, 0.75], inside: [0.50, 0.65, 0.55]}, scale: [0.9, 0.9, 1.1]}
  metal_bowl:
    ycb: {colours: {body: [0.76, 0.76, 0.79], inside: [0.62, 0.62, 0.66]}}
    mimic:
      - {colours: {body: [0.90, 0.90, 0.85], inside: [0.30, 0.45, 0.70]}, textures: {body: stripes}, scale: [0.85, 0.85, 1.2]}
      - {colours: {body: [0.70, 0.20, 0.20], inside: [0.90, 0.85, 0.80]}, textures: {body: dots}, scale: [1.1, 1.1, 0.9]}
  mug:
    ycb: {colours: {body: [0.80, 0.15, 0.15], inside: [0.35, 0.06, 0.06], handle: [0.80, 0.15, 0.15]}}
    mimic:
      - {colours: {body: [0.92, 0.92, 0.90], inside: [0.40, 0.28, 0.18], handle: [0.92, 0.92, 0.90]}, textures: {body: label}, scale: [0.9, 0.9, 1.2]}
      - {colours: {body: [0.15, 0.35, 0.65], inside: [0.08, 0.15, 0.30], handle: [0.15, 0.35, 0.65]}, textures: {body: dots}, scale: [1.1, 1.1, 0.9]}
  abrasive_sponge:
    ycb: {colours: {body: [0.96, 0.85, 0.30], scrub: [0.20, 0.55, 0.25]}, textures: {body: noise, scrub: noise}}
    mimic:
      - {colours: {body: [0.30, 0.55, 0.85], scrub: [0.90, 0.90, 0.90]}, textures: {body: noise, scrub: dots}, scale: [0.9, 1.1, 1.2]}
      - {colours: {body: [0.90, 0.45, 0.60], scrub: [0.30, 0.30, 0.30]}, textures: {body: dots, scrub: noise}, scale: [1.1, 0.9, 0.9]}
  cooking_skillet:
    ycb: {colours: {body: [0.16, 0.16, 0.17], inside: [0.26, 0.26, 0.27], handle: [0.16, 0.16, 0.17]}}
    mimic:
      - {colours: {body: [0.75, 0.45, 0.25], inside: [0.65, 0.65, 0.68], handle: [0.15, 0.10, 0.08]}, textures: {handle: grain}, scale: [0.85, 0.85, 1.3]}
      - {colours: {body: [0.70, 0.15, 0.12], inside: [0.20, 0.20, 0.22], handle: [0.20, 0.20, 0.22]}, textures: {body: dots}, scale: [1.1, 1.0, 1.0]}
  plate:
    ycb: {colours: {body: [0.80, 0.20, 0.16], inside: [0.86, 0.30, 0.25]}}
    mimic:
      - {colours: {body: [0.95, 0.95, 0.93], inside: [0.90, 0.92, 0.95]}, textures: {body: stripes}, scale: [0.85, 0.85, 1.1]}
      - {colours: {body: [0.25, 0.50, 0.75], inside: [0.35, 0.60, 0.85]}, textures: {body: checker}, scale: [1.1, 1.1, 0.9]}
  fork:
    ycb: {colours: {handle: [0.82, 0.14, 0.12], head: [0.82, 0.14, 0.12]}}
    mimic:
      - {colours: {handle: [0.15, 0.15, 0.16], head: [0.78, 0.78, 0.82]}, textures: {handle: grain}, scale: [0.95, 1.1, 1.1]}
      - {colours: {handle: [0.95, 0.95, 0.92], head: [0.95, 0.95, 0.92]}, scale: [1.05, 0.9, 0.9]}
  spoon:
    ycb: {colours: {handle: [0.82, 0.14, 0.12], head: [0.82, 0.14, 0.12]}}
    mimic:
      - {colours: {handle: [0.50, 0.32, 0.15], head: [0.78, 0.78, 0.82]}, textures: {handle: grain}, scale: [0.95, 1.1, 1.1]}
      - {colours: {handle: [0.20, 0.50, 0.85], head: [0.20, 0.50, 0.85]}, scale: [1.05, 0.9, 0.9]}
  knife:
    ycb: {colours: {handle: [0.82, 0.14, 0.12], head: [0.82, 0.14, 0.12]}}
    mimic:
      - {colours: {handle: [0.40, 0.25, 0.12], head: [0.80, 0.80, 0.84]}, textures: {handle: grain}, scale: [1.0, 1.1, 1.2]}
      - {colours: {handle: [0.12, 0.12, 0.13], head: [0.75, 0.75, 0.78]}, scale: [1.05, 0.95, 0.9]}
  spatula:
    ycb: {colours: {handle: [0.15, 0.15, 0.16], head: [0.15, 0.15, 0.16]}}
    mimic:
      - {colours: {handle: [0.50, 0.32, 0.15], head: [0.55, 0.36, 0.18]}, textures: {handle: grain, head: grain}, scale: [0.9, 1.1, 1.1]}
      - {colours: {handle: [0.20, 0.60, 0.40], head: [0.90, 0.50, 0.20]}, scale: [1.05, 0.9, 0.9]}
