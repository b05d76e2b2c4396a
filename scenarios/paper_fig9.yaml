# In the spirit of the paper's Fig. 9: between the same start and goal a rolling-only path
# (around the long block), a roll-fly-roll path (over it), and paths that land on its rollable
# top, roll along it and fly off all exist.
format: tensegrone-scenario/1
name: paper-fig9
world:
  bounds: {min: [0, 0, 0], max: [36, 24, 8]}
  obstacles:
    - {type: box, center: [18, 12, 1.5], size: [12, 8, 3], top: rollable}     # 0: the long block
    - {type: box, center: [18, 2, 1], size: [4, 2, 2], top: rollable}
    - {type: box, center: [18, 22, 1], size: [4, 2, 2], top: rollable}
    - {type: cylinder, center: [8, 6], radius: 1.0, z: [0, 3]}
    - {type: cylinder, center: [28, 18], radius: 1.0, z: [0, 3]}
    - {type: prism, polygon: [[6, 15], [10, 15], [10, 19], [8, 20], [6, 19]], z: [0, 2], top: rollable}
start: {position: [3, 12], on: ground, face: [0, 9, 10], yaw_deg: 0}
goal: {position: [33, 12], on: ground, tolerance: 0.5}
planner: {seed: 1, time_limit_s: 1.0}
