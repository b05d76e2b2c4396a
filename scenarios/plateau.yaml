# The goal is on a 4 m tall box: its top is reachable only by flight, then a short roll on it.
format: tensegrone-scenario/1
name: plateau
world:
  bounds: {min: [0, 0, 0], max: [30, 30, 8]}
  obstacles:
    - {type: box, center: [20, 20, 2], size: [8, 8, 4], top: rollable}          # 0: the plateau
    - {type: box, center: [9, 21, 1], size: [4, 4, 2], top: rollable}
    - {type: cylinder, center: [21, 8], radius: 1.5, z: [0, 3]}
start: {position: [4, 4], on: ground, face: [0, 9, 10], yaw_deg: 0}
goal: {position: [21.5, 21.5], on: 0, tolerance: 0.5}
planner: {seed: 1, time_limit_s: 1.0}
