format: tensegrone-scenario/1
name: hover-thrust-axis
world:
  bounds: {min: [0, 0, -1], max: [20, 10, 6]}
  ground: none
  obstacles:
    - {type: box, center: [3, 5, 0], size: [6, 6, 2], top: rollable}
    - {type: sphere, center: [12, 5, 3], radius: 1.5}
robot:
  tensegrity: {rod_length: 0.6, open_face_apex_deg: 31.89, thrust_axis: [-1, 1, 1], max_takeoff_tilt_deg: 20}
  aerial: {max_vel: 1.5, max_acc: 1.0}
  modes: [fly]
start: {position: [3, 5], on: 0, face: [0, 9, 10], yaw_deg: -45.5}
goal: {position: [18, 5, 4.5], on: air, tolerance: 0.25}
planner: {seed: 7, time_limit_s: 0.5}
