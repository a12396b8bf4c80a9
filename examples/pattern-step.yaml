# Squeeze molding over a pattern: a rectangular molding box, 100 x 60 mm, with a two-step pattern
# (examples/patterns/step.stl: 70 x 40 mm, steps 12 and 24 mm high) standing on its bottom plate.
# #650 sand (the paper's, as 2700 elements of the 942-element sizes: 2.0e-4 m^3 of solid) falls
# in, the plate squeezes to 0.98 MPa and holds. docs/molds.md: the mold's hardness on the pattern.
name: pattern-step
seed: 1
sand:
  preset: "650"
  elements: 2700
  solid_volume_m3: 2.0e-4
material:
  density_kg_per_m3: 2185
  restitution: 0.5
  friction: 0.5
  cohesion_strength_N_per_m: 320  # as examples/squeeze-650.yaml (docs/calibration.md)
  cohesion_rupture_ratio: 0.5
walls:
  restitution: 0.5
  friction: 0.3
effects: [hcss, damping, friction, cohesion, gravity]
flask: {shape: box, width_m: 0.100, depth_m: 0.060, height_m: 0.250}
patterns:
  - {file: patterns/step.stl, scale: 0.001}   # the file is in mm
time_step: {integrator: symplectic_euler, adaptive: true, fraction_of_contact_time: 0.1}
phases:
  - {type: fill, min_time_s: 0.3, max_time_s: 0.8, kinetic_energy_per_element_J: 1.0e-8}
  - {type: squeeze, speed_m_per_s: 0.05, target_pressure_Pa: 0.98e6, max_time_s: 2.0}
  - {type: hold, target_pressure_Pa: 0.98e6, max_time_s: 0.05}
output:
  every_s: 0.01
  history_every_s: 0.001
