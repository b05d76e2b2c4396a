format: tensegrone-scenario/1
name: bad
world:
  bounds: {min: [-5, -5, 0], max: [5, 5, 3]}
robot:
  physics:
    rod_mass_kg: 0.2
    rod_mass: 0.3
    friction: 0.8
start: {position: [0, 0]}
goal: {position: [3, 3]}
