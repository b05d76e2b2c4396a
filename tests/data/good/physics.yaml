# Every robot.physics key (docs/scenario.md), block style, with a comment and a blank line inside.
format: tensegrone-scenario/1
name: physics
world:
  bounds: {min: [-5, -5, 0], max: [5, 5, 3]}
robot:
  tensegrity: {rod_length: 0.8}
  physics:
    rod_mass_kg: 0.12
    rod_radius_m: 0.01   # carbon tube
    end_mass_kg: 0.015

    drone_mass_kg: 1.4
    drone_inertia_kgm2: [0.02, 0.02, 0.035]
    cable_stiffness_n_per_m: 600
    cable_damping_ns_per_m: 2.5
    pretension_n: 12
    motor_speed_m_per_s: 0.05
    friction: 0.9
    time_step_s: 0.001
    settle_speed_m_per_s: 0.01
    settle_time_s: 0.5
    max_thrust_n: 40
  modes: [roll, fly]
start: {position: [0, 0]}
goal: {position: [3, 3]}
