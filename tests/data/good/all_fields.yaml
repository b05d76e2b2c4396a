# Every field of docs/scenario.md, planner settings included.
format: tensegrone-scenario/1
name: all-fields_1.0
world:
  bounds: {min: [0, 0, 0], max: [40, 40, 8]}
  ground: rollable
  obstacles:
    - {type: box, center: [10, 5, 1.5], size: [4, 3, 3], yaw_deg: 30, top: rollable}
    - {type: cylinder, center: [20, 20], radius: 1.0, z: [0, 2.5], top: rollable}
    - {type: prism, polygon: [[30, 2], [36, 2], [36, 9], [33, 12], [30, 9]], z: [0, 4], top: rollable}
    - {type: sphere, center: [5, 30, 4], radius: 1.0}
    - type: prism   # a non-convex L shape, block style
      polygon:
        - [2, 20]
        - [8, 20]
        - [8, 22]
        - [4, 22]
        - [4, 26]
        - [2, 26]
      z: [0, 1.25]
robot:
  tensegrity:
    rod_length: 0.8
    open_face_apex_deg: 45
    takeoff_faces: [[0, 9, 10], [11, 9, 7]]
    primitives: geometric
    roll_s: 1.0
    clearance: 0.05
  aerial: {max_vel: 2.0, max_acc: 2.0, clearance: 0.2, max_flight_s: 180}
  energy: {roll_per_m: 1.0, fly_per_m: 3.0, climb_per_m: 2.0, takeoff: 10.0, landing: 5.0, max_roll_s: 1800}
  modes: [roll, fly]
start: {position: [2, 2], on: ground, face: [0, 4, 8], yaw_deg: 0}
goal: {position: [33, 6], on: 2, tolerance: 0.5, face: takeoff}
planner:
  seed: 18446744073709551615
  time_limit_s: 2.5
  roadmap: {max_samples: 800, visibility_radius: 10.5}
  rolling: {planner: reference, delta_s: 0.3}
  aerial: {collision: guided, resolution: 0.15}
  improve_attempts: 5
