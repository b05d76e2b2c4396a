format: tensegrone-scenario/1
name: bad
world:
  bounds: {min: [0, 0, 0], max: [20, 20, 6]}
  obstacles:
    - {type: box, center: [10, 10, 1], size: [4, 4, 2], top: rollable}
    - {type: cylinder, center: [4, 15], radius: 1, z: [0, 3]}
start: {position: [2, 2], on: ground, face: [0, 4, 8]}
goal: {position: [18, 18], on: ground}
robot: {modes: [fly]}
