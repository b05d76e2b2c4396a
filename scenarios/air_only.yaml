# A flying-only robot: from a takeoff face on the ground to a hover point behind a tall block.
format: tensegrone-scenario/1
name: air-only
world:
  bounds: {min: [0, 0, 0], max: [20, 20, 8]}
  obstacles:
    - {type: box, center: [10, 10, 3], size: [4, 8, 6]}
    - {type: sphere, center: [5, 15, 4], radius: 1.2}
robot:
  modes: [fly]
start: {position: [3, 10], on: ground, face: [7, 9, 11], yaw_deg: 0}
goal: {position: [16, 10, 4], on: air, tolerance: 0.5}
planner: {seed: 1, time_limit_s: 2.0}
