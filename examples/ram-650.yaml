# The foundry's rammer test on ceramic sand #650: the bed of the paper's squeeze (942 elements,
# phi 50 mm flask) filled by free fall, then rammed three times by the standard rammer, a 6.35 kg
# (14 lb) weight dropped 50.8 mm (2 in), as in the AFS specimen and compactability tests.
# run.json's ram row gives the bed's height after each drop and the compactability
# (1 - rammed height / loose height); history.csv follows the rammer (plate_z_m, plate_speed_m_per_s).
name: ram-650
seed: 1
sand:
  preset: "650"        # Table 1(b)
  elements: 942        # Table 2
material:
  density_kg_per_m3: 2185
  restitution: 0.5
  friction: 0.5
  cohesion_strength_N_per_m: 320  # as examples/squeeze-650.yaml: docs/calibration.md
  cohesion_rupture_ratio: 0.5
walls:
  restitution: 0.5
  friction: 0.3
effects: [hcss, damping, friction, cohesion, gravity]
flask: {radius_m: 0.025, height_m: 0.170}
time_step: {integrator: symplectic_euler, adaptive: true, fraction_of_contact_time: 0.1}
phases:
  - {type: fill, min_time_s: 0.25, max_time_s: 0.6, kinetic_energy_per_element_J: 1.0e-8}
  - {type: ram, rammer_mass_kg: 6.35, drop_height_m: 0.0508, drops: 3, max_time_s: 3.0}
output:
  every_s: 0.005
  history_every_s: 0.0002
