format: tensegrone-scenario/1
name: bad
world:
  bounds: {min: [0, 0, 0], max: [20, 20, 6]}
robot:
  energy: {roll_per_m: 1.0, max_roll_s: 0}
start: {position: [2, 2], on: ground, face: [0, 4, 8]}
goal: {position: [18, 18], on: ground}
