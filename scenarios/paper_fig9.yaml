# In the spirit of the paper's Fig. 9: between the same start and goal a robot can roll around the
# block (rolling only), hop over it (roll-fly-roll), or land on its rollable top, roll across it and
# fly down again (a path that rolls on an obstacle's top).
format: tensegrone-scenario/1
name: paper-fig9
world:
  bounds: {min: [0, 0, 0], max: [30, 20, 6]}
  obstacles:
    - {type: box, center: [15, 10, 1.25], size: [8, 12, 2.5], top: rollable}
    - {type: cylinder, center: [6, 4], radius: 0.7, z: [0, 3]}
    - {type: cylinder, center: [24, 16], radius: 0.7, z: [0, 3]}
start: {position: [3, 10], on: ground, face: [0, 9, 10], yaw_deg: 0}
goal: {position: [27, 10], on: ground, tolerance: 0.5}
planner: {seed: 1, time_limit_s: 2.0}
