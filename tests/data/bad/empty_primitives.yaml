format: tensegrone-scenario/1
name: m
world:
  bounds: {min: [0, 0, 0], max: [10, 10, 4]}
robot: {tensegrity: {primitives: ""}}
start: {position: [1, 1]}
goal: {position: [8, 8]}
