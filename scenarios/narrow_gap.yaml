# A wall as tall as the world with one gap 1.3 m wide: just wider than the rolling body
# (bounding sphere 0.88 m across at rod 0.8 m, plus 0.05 m clearance each side).
format: tensegrone-scenario/1
name: narrow-gap
world:
  bounds: {min: [0, 0, 0], max: [20, 12, 4]}
  obstacles:
    - {type: box, center: [10, 2.675, 2], size: [1, 5.35, 4]}
    - {type: box, center: [10, 9.325, 2], size: [1, 5.35, 4]}
start: {position: [2, 6], on: ground, face: [0, 4, 8], yaw_deg: 0}
goal: {position: [18, 6], on: ground, tolerance: 0.5}
planner: {seed: 1, time_limit_s: 1.0}
