# A terrestrial-only robot (modes [roll]) rolls through a small forest.
format: tensegrone-scenario/1
name: ground-only
world:
  bounds: {min: [0, 0, 0], max: [25, 25, 4]}
  obstacles:
    - {type: cylinder, center: [6, 5], radius: 0.8, z: [0, 4]}
    - {type: cylinder, center: [10, 11], radius: 1.0, z: [0, 4]}
    - {type: cylinder, center: [5, 16], radius: 0.6, z: [0, 4]}
    - {type: cylinder, center: [15, 6], radius: 0.9, z: [0, 4]}
    - {type: cylinder, center: [14, 17], radius: 1.2, z: [0, 4]}
    - {type: cylinder, center: [19, 12], radius: 0.7, z: [0, 4]}
    - {type: cylinder, center: [20, 20], radius: 0.5, z: [0, 4]}
    - {type: box, center: [11, 21, 0.5], size: [5, 2, 1], yaw_deg: 20}
    - {type: prism, polygon: [[17, 1], [22, 1], [22, 4], [20, 3], [17, 4]], z: [0, 2]}
robot:
  tensegrity: {takeoff_faces: []}
  modes: [roll]
start: {position: [2, 2], on: ground, face: [0, 4, 8], yaw_deg: 0}
goal: {position: [22.5, 22.5], on: ground, tolerance: 0.5}
planner: {seed: 1, time_limit_s: 1.0}
