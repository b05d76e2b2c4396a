# The goal lies on a 4 m tall rollable top: reachable only by flight.
format: tensegrone-scenario/1
name: plateau
world:
  bounds: {min: [0, 0, 0], max: [20, 20, 8]}
  obstacles:
    - {type: box, center: [12, 12, 2], size: [6, 6, 4], top: rollable}
    - {type: cylinder, center: [5, 12], radius: 0.6, z: [0, 3]}
start: {position: [3, 3], on: ground, face: [0, 9, 10], yaw_deg: 0}
goal: {position: [12.5, 12.5], on: 0, tolerance: 0.5}
planner: {seed: 1, time_limit_s: 2.0}
