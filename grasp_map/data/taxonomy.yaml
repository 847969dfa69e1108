# Grasp types known to lfo: the 13 types of the Feix GRASP taxonomy used by the paper.
#
# Each entry:
#   id               canonical snake_case id, used in every file lfo writes
#   name             Feix name
#   feix             Feix number (1..33)
#   label            the public sample code's label (its dataset folder / CSV row name)
#   class            power | precision | intermediate
#   opposition       palm | pad | side
#   thumb            abducted | adducted
#   virtual_fingers  vf1: palm | thumb; vf2: list of fingers (2 index .. 5 little); vf3: thumb | null
#   lfo_class        Microsoft LfO coarse, robot-facing class: Hook | Power | Precision
#   aliases          optional further names accepted on input
#
# Users declare further Feix types in a file of the same format (`grasp_types:` list),
# passed with `lfo --taxonomy FILE ...`, the LFO_TAXONOMY environment variable, or inline
# in an affordance database under `grasp_types:`.
format: lfo-taxonomy
version: 1
grasp_types:
  - id: large_diameter
    name: Large Diameter
    feix: 1
    label: LargeDiameter
    class: power
    opposition: palm
    thumb: abducted
    virtual_fingers: {vf1: palm, vf2: [2, 3, 4, 5], vf3: null}
    lfo_class: Power
  - id: small_diameter
    name: Small Diameter
    feix: 2
    label: SmallDiameter
    class: power
    opposition: palm
    thumb: abducted
    virtual_fingers: {vf1: palm, vf2: [2, 3, 4, 5], vf3: null}
    lfo_class: Power
  - id: medium_wrap
    name: Medium Wrap
    feix: 3
    label: MediumWrap
    class: power
    opposition: palm
    thumb: abducted
    virtual_fingers: {vf1: palm, vf2: [2, 3, 4, 5], vf3: null}
    lfo_class: Power
  - id: adducted_thumb
    name: Adducted Thumb
    feix: 4
    label: AdductedThumb
    class: power
    opposition: palm
    thumb: adducted
    virtual_fingers: {vf1: palm, vf2: [2, 3, 4, 5], vf3: thumb}
    lfo_class: Hook
  - id: prismatic_4_finger
    name: Prismatic 4 Finger
    feix: 6
    label: Prismatic_4-finger
    class: precision
    opposition: pad
    thumb: abducted
    virtual_fingers: {vf1: thumb, vf2: [2, 3, 4, 5], vf3: null}
    lfo_class: Precision
  - id: prismatic_3_finger
    name: Prismatic 3 Finger
    feix: 7
    label: Prismatic_3-finger
    class: precision
    opposition: pad
    thumb: abducted
    virtual_fingers: {vf1: thumb, vf2: [2, 3, 4], vf3: null}
    lfo_class: Precision
  - id: prismatic_2_finger
    name: Prismatic 2 Finger
    feix: 8
    label: Prismatic_2-finger
    class: precision
    opposition: pad
    thumb: abducted
    virtual_fingers: {vf1: thumb, vf2: [2, 3], vf3: null}
    lfo_class: Precision
  - id: power_disk
    name: Power Disk
    feix: 10
    label: PowerDisk
    class: power
    opposition: palm
    thumb: abducted
    virtual_fingers: {vf1: palm, vf2: [2, 3, 4, 5], vf3: null}
    lfo_class: Power
  - id: power_sphere
    name: Power Sphere
    feix: 11
    label: PowerSphere
    class: power
    opposition: palm
    thumb: abducted
    virtual_fingers: {vf1: palm, vf2: [2, 3, 4, 5], vf3: null}
    lfo_class: Power
  - id: precision_sphere
    name: Precision Sphere
    feix: 13
    label: PrecisionSphere
    class: precision
    opposition: pad
    thumb: abducted
    virtual_fingers: {vf1: thumb, vf2: [2, 3, 4, 5], vf3: null}
    lfo_class: Precision
  - id: tripod
    name: Tripod
    feix: 14
    label: Tripod
    class: precision
    opposition: pad
    thumb: abducted
    virtual_fingers: {vf1: thumb, vf2: [2, 3], vf3: null}
    lfo_class: Precision
  - id: extension_type
    name: Extension Type
    feix: 18
    label: ExtensionType
    class: power
    opposition: pad
    thumb: abducted
    virtual_fingers: {vf1: thumb, vf2: [2, 3, 4, 5], vf3: null}
    lfo_class: Power
  - id: sphere_4_finger
    name: Sphere 4 Finger
    feix: 26
    label: Sphere_4-finger
    class: power
    opposition: pad
    thumb: abducted
    virtual_fingers: {vf1: thumb, vf2: [2, 3, 4], vf3: null}
    # Microsoft's LfO tools map this type to Precision, unlike Feix (power).
    lfo_class: Precision
