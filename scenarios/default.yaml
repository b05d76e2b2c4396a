# The bundled default: a small city cut in two by a wall with no gap. The cheapest plan rolls to the
# wall, hops over it on a takeoff face, and rolls on to the goal.
format: tensegrone-scenario/1
name: default
world:
  bounds: {min: [0, 0, 0], max: [30, 30, 8]}
  obstacles:
    - {type: box, center: [15, 14, 2], size: [30, 0.6, 4]}
    - {type: box, center: [7, 22, 1], size: [4, 4, 2], top: rollable}
    - {type: box, center: [22, 6, 1.5], size: [3, 5, 3], yaw_deg: 20}
    - {type: cylinder, center: [8, 8], radius: 1.0, z: [0, 3]}
    - {type: cylinder, center: [21, 23], radius: 0.8, z: [0, 2.5], top: rollable}
    - {type: prism, polygon: [[24, 17], [28, 17], [28, 21], [26, 23], [24, 21]], z: [0, 2], top: rollable}
    - {type: sphere, center: [15, 24, 4], radius: 1.0}
start: {position: [4, 4], on: ground, face: [0, 9, 10], yaw_deg: 0}
goal: {position: [10, 26], on: ground, tolerance: 0.5}
planner: {seed: 1, time_limit_s: 2.0}
