# A wall from floor to ceiling with one gap 1.4 m wide, 1.6 times the body (0.88 m across), and a
# rolling-only robot: it must find the heading sequence that threads the gap.
format: tensegrone-scenario/1
name: narrow-gap
world:
  bounds: {min: [0, 0, 0], max: [20, 10, 3]}
  obstacles:
    - {type: box, center: [10, 2.15, 1.5], size: [0.8, 4.3, 3]}
    - {type: box, center: [10, 7.85, 1.5], size: [0.8, 4.3, 3]}
start: {position: [3, 5], on: ground, face: [0, 9, 10], yaw_deg: 0}
goal: {position: [17, 5], on: ground, tolerance: 0.5}
robot: {modes: [roll]}
planner: {seed: 1, time_limit_s: 2.0}
