# What accuracy costs in time, on the paper's own squeeze (#650, 942 elements, 0.05 m/s, to
# 0.98 MPa and the hold): each knob moved one at a time from the default, five seeds each, against
# a reference at the finest fixed time step. accuracy.csv gives each setting's error (the RMS of its
# void-against-pressure curve from the reference's, and its fill void, final void, compactability
# and P_bottom/P_sq differences) beside the reference's seed-to-seed spread, and its CPU time;
# pipelines/figures/accuracy_pareto.py draws the Pareto plot (docs/accuracy.md).
#   gsdem study examples/studies/accuracy.yaml --jobs 2     # about 20 minutes from nothing; resumable
name: accuracy
scene: ../squeeze-650.yaml
set: {output.every_s: 0.05}
sweep: {seed: [1, 2, 3, 4, 5]}
reference: reference
cases:
  - {name: reference, set: {time_step.adaptive: false, time_step.fraction_of_contact_time: 0.02}}
  - {name: default}                                           # adaptive, t_c / 10, symplectic Euler
  - {name: adaptive-0.05, set: {time_step.fraction_of_contact_time: 0.05}}
  - {name: adaptive-0.2, set: {time_step.fraction_of_contact_time: 0.2}}
  - {name: fixed-0.05, set: {time_step.adaptive: false, time_step.fraction_of_contact_time: 0.05}}
  - {name: fixed-0.1, set: {time_step.adaptive: false, time_step.fraction_of_contact_time: 0.1}}
  - {name: fixed-0.2, set: {time_step.adaptive: false, time_step.fraction_of_contact_time: 0.2}}
  - {name: verlet, set: {time_step.integrator: velocity_verlet}}
  - {name: verlet-fixed-0.1, set: {time_step.integrator: velocity_verlet, time_step.adaptive: false}}
  - {name: stiffness-0.3, set: {sand.stiffness_scale: 0.3}}
  - {name: stiffness-0.1, set: {sand.stiffness_scale: 0.1}}
  - {name: speed-0.1, set: {phases.1.speed_m_per_s: 0.1}}
  - {name: speed-0.2, set: {phases.1.speed_m_per_s: 0.2}}
  - {name: speed-0.5, set: {phases.1.speed_m_per_s: 0.5}}
  - {name: skin-0.25mm, set: {neighbours.skin_m: 0.25e-3}}
  - {name: skin-1mm, set: {neighbours.skin_m: 1.0e-3}}
  - {name: with-rolling, set: {effects: "[hcss, damping, friction, cohesion, gravity, rolling]", material.rolling_friction: 0.1}}
  - {name: no-cohesion, set: {effects: "[hcss, damping, friction, gravity]"}}
  - {name: friction-0.3, set: {material.friction: 0.3}}
  - {name: friction-0.7, set: {material.friction: 0.7}}
  - {name: fill-energy-1e-7, set: {phases.0.kinetic_energy_per_element_J: 1.0e-7}}
  - {name: fill-min-0.15s, set: {phases.0.min_time_s: 0.15}}
  - {name: elements-2029, scene: ../squeeze-650-2029.yaml}
  - {name: elements-3181, scene: ../squeeze-650-3181.yaml}
