# Benchmark scene, step 1 of 2: the free-fall fill of the #650 sand with 3181 elements (the paper's
# table), dt = 2e-6 s and a 0.5 mm skin as the peer decks in bench/peers. Its end state is the packing
# squeeze-3181.yaml starts from, so every timed run starts from the same particles:
#   gsdem run bench/scenes/fill-3181.yaml -o out/bench/fill-3181   (bench/run_bench.sh does this)
name: bench-fill-3181
seed: 1
sand: {preset: "650", elements: 3181}
material: {density_kg_per_m3: 2185, restitution: 0.5, friction: 0.5, cohesion_strength_N_per_m: 160.0}
walls: {restitution: 0.5, friction: 0.3}
effects: [hcss, damping, friction, cohesion, gravity]
time_step: {dt_s: 2.0e-6}
neighbours: {skin_m: 0.5e-3}
phases:
  - {type: fill, min_time_s: 0.25, max_time_s: 0.6, kinetic_energy_per_element_J: 1.0e-8}
output: {every_s: 1.0, history_every_s: 0.01, walls: false}
