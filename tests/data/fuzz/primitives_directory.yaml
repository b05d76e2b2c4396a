format: tensegrone-scenario/1
name: dir
world: {bounds: {min: [0, 0, 0], max: [20, 20, 6]}}
start: {position: [2, 2], on: ground, face: [0, 4, 8]}
goal: {position: [18, 18], on: ground}
robot: {tensegrity: {primitives: .}}
