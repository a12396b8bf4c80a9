# Squeeze molding of ceramic sand 650 with 3181 elements, Table 4; otherwise as
# examples/squeeze-650.yaml (phi 50 x 170 mm flask, free-fall fill, 0.05 m/s to 0.98 MPa, hold).
name: squeeze-650-3181
seed: 1
sand: {preset: "650", elements: 3181}
material:
  restitution: 0.5
  friction: 0.5
  cohesion_strength_N_per_m: 320  # fill void 0.60: docs/calibration.md (gsdem calibrate)
  cohesion_rupture_ratio: 0.5
walls: {restitution: 0.5, friction: 0.3}
effects: [hcss, damping, friction, cohesion, gravity]
phases:
  - {type: fill, min_time_s: 0.25, max_time_s: 0.6, kinetic_energy_per_element_J: 1.0e-8}
  - {type: squeeze, speed_m_per_s: 0.05, target_pressure_Pa: 0.98e6, max_time_s: 1.5}
  - {type: hold, target_pressure_Pa: 0.98e6, max_time_s: 0.05}
output: {every_s: 0.01, history_every_s: 0.001}
