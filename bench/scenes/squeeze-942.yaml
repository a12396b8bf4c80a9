# Benchmark scene, step 2 of 2: a fixed 0.1 s (50000 steps at dt = 2e-6 s) of the #650 squeeze with
# 942 elements, from the packing fill-942.yaml settled; this is the stretch bench/run_bench.sh times.
# No particle output: the bench times the solver, not the disk.
name: bench-squeeze-942
seed: 1
sand: {preset: "650", elements: 942}
material: {density_kg_per_m3: 2185, restitution: 0.5, friction: 0.5, cohesion_strength_N_per_m: 160.0}
walls: {restitution: 0.5, friction: 0.3}
effects: [hcss, damping, friction, cohesion, gravity]
time_step: {dt_s: 2.0e-6}
neighbours: {skin_m: 0.5e-3}
insertion: {from: ../../out/bench/fill-942}
phases:
  - {type: squeeze, speed_m_per_s: 0.05, target_pressure_Pa: 0.98e6, max_time_s: 0.1}
output: {every_s: 1.0, history_every_s: 0.01, particles: false, walls: false}
