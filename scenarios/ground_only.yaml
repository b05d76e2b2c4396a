# A rolling-only robot among posts and boxes.
format: tensegrone-scenario/1
name: ground-only
world:
  bounds: {min: [0, 0, 0], max: [20, 20, 4]}
  obstacles:
    - {type: cylinder, center: [6, 6], radius: 0.8, z: [0, 2]}
    - {type: cylinder, center: [10, 12], radius: 1.0, z: [0, 2]}
    - {type: box, center: [14, 7, 0.75], size: [2, 4, 1.5], yaw_deg: 30}
    - {type: box, center: [6, 14, 0.5], size: [3, 2, 1]}
robot:
  modes: [roll]
start: {position: [2, 2], on: ground, face: [0, 4, 8], yaw_deg: 0}
goal: {position: [17, 17], on: ground, tolerance: 0.5}
planner: {seed: 1, time_limit_s: 2.0}
