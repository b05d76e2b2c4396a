# An aerial-only robot (modes [fly]) starts on a takeoff face and hovers at a goal in the air.
format: tensegrone-scenario/1
name: air-only
world:
  bounds: {min: [0, 0, 0], max: [30, 30, 8]}
  obstacles:
    - {type: box, center: [12, 12, 3], size: [4, 10, 6], yaw_deg: 45}
    - {type: cylinder, center: [20, 8], radius: 1.5, z: [0, 7]}
    - {type: sphere, center: [18, 20, 4], radius: 2.0}
    - {type: prism, polygon: [[4, 20], [9, 20], [9, 26], [4, 26]], z: [0, 5]}
robot:
  modes: [fly]
start: {position: [3, 3], on: ground, face: [0, 9, 10], yaw_deg: 0}
goal: {position: [26, 26, 4], on: air, tolerance: 0.5}
planner: {seed: 1, time_limit_s: 1.0}
