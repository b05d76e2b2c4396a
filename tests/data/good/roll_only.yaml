format: tensegrone-scenario/1
name: roll-only
world:
  bounds: {min: [0, 0, 0], max: [12, 12, 4]}
  obstacles:
    - {type: cylinder, center: [6, 6], radius: 1.5, z: [0, 3]}
robot:
  tensegrity: {takeoff_faces: []}
  modes: [roll]
start: {position: [1.5, 1.5], face: [7, 9, 11], yaw_deg: 90}
goal: {position: [10, 10], tolerance: 0.6, face: [5, 7, 11]}
