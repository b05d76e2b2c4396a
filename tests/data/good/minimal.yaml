format: tensegrone-scenario/1
name: minimal
world:
  bounds: {min: [-5, -5, 0], max: [5, 5, 3]}
start: {position: [0, 0]}
goal: {position: [3, 3]}
