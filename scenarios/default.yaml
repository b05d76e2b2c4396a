# A small city split by a long wall (x = 20, 4 m tall) with a gap only at its north end:
# by ground the robot detours ~26 m through the gap; a short hop over the wall is cheaper.
format: tensegrone-scenario/1
name: default
world:
  bounds: {min: [0, 0, 0], max: [40, 30, 8]}
  ground: rollable
  obstacles:
    - {type: box, center: [20, 13, 2], size: [0.6, 26, 4]}                       # 0: the wall
    - {type: box, center: [8, 6, 1.5], size: [5, 4, 3], yaw_deg: 15, top: rollable}
    - {type: box, center: [9, 23, 1], size: [6, 5, 2], top: rollable}
    - {type: cylinder, center: [13, 14], radius: 1.2, z: [0, 3], top: rollable}
    - {type: prism, polygon: [[26, 3], [31, 3], [31, 7], [28.5, 9], [26, 7]], z: [0, 2.5], top: rollable}
    - {type: box, center: [30, 22, 2.5], size: [6, 6, 5], yaw_deg: 30, top: rollable}
    - {type: box, center: [35, 10, 0.75], size: [3, 8, 1.5], top: rollable}
    - {type: sphere, center: [25, 15, 5.5], radius: 1.0}
robot:
  modes: [roll, fly]
start: {position: [3, 15], on: ground, face: [0, 9, 10], yaw_deg: 0}
goal: {position: [37, 17], on: ground, tolerance: 0.5}
planner: {seed: 1, time_limit_s: 1.0}
