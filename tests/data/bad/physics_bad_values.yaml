format: tensegrone-scenario/1
name: bad
world:
  bounds: {min: [-5, -5, 0], max: [5, 5, 3]}
robot:
  physics:
    rod_mass_kg: 0
    rod_radius_m: "0.01"
    end_mass_kg: -1
    drone_inertia_kgm2: [0.1, 0.1]
    cable_stiffness_n_per_m: [500]
    time_step_s: 0.5
    friction: .nan
    max_thrust_n: 1e7
start: {position: [0, 0]}
goal: {position: [3, 3]}
