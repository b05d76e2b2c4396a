# The viewer's test world (tests/viz): a wall across the map forces a flight from the ground onto a
# plateau; a cylinder with a rollable top, a prism and a sphere fill in the other shapes.
format: tensegrone-scenario/1
name: viz-wall-plateau
world:
  bounds: {min: [0, 0, 0], max: [24, 14, 6]}
  ground: rollable
  obstacles:
    - {type: box, center: [10.5, 7, 1.5], size: [1, 14, 3], yaw_deg: 0}
    - {type: box, center: [17, 7, 1], size: [5, 5, 2], yaw_deg: 0, top: rollable}
    - {type: cylinder, center: [5, 11], radius: 1.0, z: [0, 2.5], top: rollable}
    - {type: prism, polygon: [[3, 1.5], [6, 1.5], [6, 3.5], [4.5, 4.5], [3, 3.5]], z: [0, 1.5]}
    - {type: sphere, center: [20, 12, 4], radius: 0.8}
    - {type: box, center: [21, 3, 0.75], size: [2, 2, 1.5], yaw_deg: 30, top: rollable}
start: {position: [6.5, 7], on: ground, face: [0, 4, 8], yaw_deg: 0}
goal: {position: [17.5, 7], on: 1, tolerance: 0.5, face: any}
planner: {seed: 1, time_limit_s: 1.0}
