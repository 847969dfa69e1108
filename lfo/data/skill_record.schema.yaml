# JSON Schema of lfo's skill record (format lfo-skill-record, version 1).
# Units are SI (m, rad, s); poses are of the robot's tool frame (skills) or of the object
# frame, in the robot base frame; quaternions are (w, x, y, z).
$schema: https://json-schema.org/draft/2020-12/schema
title: lfo skill record
type: object
required: [format, version, units, quaternion_order, frame, demonstration, recognition, robot, object, feasible, skills]
additionalProperties: false
$defs:
  vec3: {type: array, items: {type: number}, minItems: 3, maxItems: 3}
  quat: {type: array, items: {type: number}, minItems: 4, maxItems: 4}
  pose:
    type: object
    required: [position, quaternion_wxyz]
    additionalProperties: false
    properties:
      position: {$ref: "#/$defs/vec3"}
      quaternion_wxyz: {$ref: "#/$defs/quat"}
  distribution:
    type: object
    additionalProperties: {type: number, minimum: 0, maximum: 1}
  ik:
    type: object
    required: [converged, position_error_m, rotation_error_rad, backend]
    properties:
      converged: {type: boolean}
      position_error_m: {type: number, minimum: 0}
      rotation_error_rad: {type: number, minimum: 0}
      iterations: {type: integer, minimum: 0}
      seconds: {type: number, minimum: 0}
      backend: {enum: [pinocchio, mink]}
      reason: {type: [string, "null"]}
  waypoint:
    type: object
    required: [name, pose, hand, q, ik]
    additionalProperties: false
    properties:
      name: {type: string}
      pose: {$ref: "#/$defs/pose"}
      hand: {enum: [open, closed]}
      q: {type: array, items: {type: number}}
      ik: {$ref: "#/$defs/ik"}
  grasp_skill: {type: object, properties: {skill: {const: GRASP}}, required: [skill]}
  posture:
    type: object
    required: [joint_names, positions]
    properties:
      joint_names: {type: array, items: {type: string}}
      positions: {type: array, items: {type: number}}
      efforts: {type: array, items: {type: number}}
if: {properties: {feasible: {const: true}}, required: [feasible]}
then: {properties: {skills: {minItems: 1, contains: {$ref: "#/$defs/grasp_skill"}}}}
properties:
  format: {const: lfo-skill-record}
  version: {const: 1}
  units: {type: object, properties: {length: {const: m}, angle: {const: rad}, time: {const: s}}, required: [length, angle, time]}
  quaternion_order: {const: wxyz}
  frame: {type: string, description: the robot base frame every pose is expressed in}
  created_by: {type: string}
  demonstration:
    type: object
    required: [instruction, parse, image, object_pose_source]
    properties:
      instruction: {type: string}
      parse:
        type: object
        required: [verb, task, object]
        properties:
          task: {enum: [grasp, pick, bring, place, release, open, rotate, pour, wipe, unknown]}
          attributes: {type: array, items: {type: string}}
      image:
        type: [object, "null"]
        properties:
          path: {type: string}
          sha256: {type: string, pattern: "^[0-9a-f]{64}$"}
      object_pose_source: {type: string}
  recognition:
    type: object
    required: [method, p_image, posterior, grasp_type, flags]
    properties:
      model: {type: [string, "null"]}
      method: {enum: [cnn, cnn+varied, cnn+uniform, given]}
      kind: {enum: [varied, uniform]}
      p_image: {$ref: "#/$defs/distribution"}
      match: {type: [object, "null"]}
      affordance: {anyOf: [{$ref: "#/$defs/distribution"}, {type: "null"}]}
      posterior: {$ref: "#/$defs/distribution"}
      grasp_type: {type: string}
      flags: {type: array, items: {type: string}}
  robot:
    type: object
    required: [name, hand, tool_frame, joint_names]
    properties:
      name: {type: string}
      hand: {type: string}
      tool_frame: {type: string}
      joint_names: {type: array, items: {type: string}}
      laterality: {enum: [right, left]}
  object:
    type: object
    required: [key, shape, size_m, pose, table_height_m]
    properties:
      key: {type: string}
      shape: {type: string}
      size_m: {$ref: "#/$defs/vec3"}
      pose: {$ref: "#/$defs/pose"}
      table_height_m: {type: number}
  feasible: {type: boolean}
  flags: {type: array, items: {type: string}}
  rejected_candidates:
    type: array
    items: {type: object, required: [rank, candidate, reason], properties: {rank: {type: integer}, candidate: {type: string}, reason: {type: string}}}
  skills:
    type: array
    contains: {$ref: "#/$defs/grasp_skill"}
    minContains: 0
    maxContains: 1
    items:
      type: object
      required: [skill, waypoints]
      properties:
        skill: {enum: [GRASP, PICK, BRING, PLACE, ROTATE, WIPE, OPEN, RELEASE]}
        waypoints: {type: array, items: {$ref: "#/$defs/waypoint"}, minItems: 1}
      allOf:
        - if: {properties: {skill: {const: GRASP}}}
          then:
            required: [grasp_type, feix, coarse_class, grasp_class, approach_direction, standoff_m, pregrasp_pose,
                       grasp_pose, pregrasp_hand, grasp_hand, grip, span_m]
            properties:
              grasp_type: {type: string, minLength: 1}
              feix: {type: [integer, string]}
              grasp_class: {type: string}
              grip: {type: string}
              span_m: {type: number, minimum: 0}
              approach_direction: {$ref: "#/$defs/vec3"}
              standoff_m: {type: number, minimum: 0}
              pregrasp_pose: {$ref: "#/$defs/pose"}
              grasp_pose: {$ref: "#/$defs/pose"}
              pregrasp_hand: {$ref: "#/$defs/posture"}
              grasp_hand: {$ref: "#/$defs/posture"}
              coarse_class: {enum: [Hook, Power, Precision]}
              approximated: {type: [string, "null"]}
        - if: {properties: {skill: {const: RELEASE}}}
          then:
            required: [depart_direction]
            properties: {depart_direction: {$ref: "#/$defs/vec3"}}
        - if: {properties: {skill: {enum: [PICK, OPEN]}}}
          then:
            required: [detach_direction]
            properties: {detach_direction: {$ref: "#/$defs/vec3"}}
        - if: {properties: {skill: {const: PLACE}}}
          then:
            required: [attach_direction]
            properties: {attach_direction: {$ref: "#/$defs/vec3"}}
        - if: {properties: {skill: {const: ROTATE}}}
          then:
            required: [rotation_center_m, rotation_axis]
            properties:
              rotation_center_m: {$ref: "#/$defs/vec3"}
              rotation_axis: {$ref: "#/$defs/vec3"}
