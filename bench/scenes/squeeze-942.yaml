# Benchmark scene: the #650 squeeze with 942 elements (the paper's table), dt = 2e-6 s and a 0.5 mm
# skin as the peer decks in bench/peers; the fill, then a fixed 0.1 s (50000 steps) of the squeeze,
# which is the stretch timed. No particle output: the bench times the solver, not the disk.
name: bench-squeeze-942
seed: 1
sand: {preset: "650", elements: 942}
material: {density_kg_per_m3: 2185, restitution: 0.5, friction: 0.5, cohesion_strength_N_per_m: 160.0}
walls: {restitution: 0.5, friction: 0.3}
effects: [hcss, damping, friction, cohesion, gravity]
time_step: {dt_s: 2.0e-6}
neighbours: {skin_m: 0.5e-3}
phases:
  - {type: fill, min_time_s: 0.25, max_time_s: 0.6, kinetic_energy_per_element_J: 1.0e-8}
  - {type: squeeze, speed_m_per_s: 0.05, target_pressure_Pa: 0.98e6, max_time_s: 0.1}
output: {every_s: 1.0, history_every_s: 0.01, particles: false, walls: false}
