# The question of fig7-sensitivity.yaml for #950 against M950 (about 3000 elements each), where
# the paper's trend does show at the examples' settings (docs/studies.md): the settings that moved
# #650 against M650 most, three seeds each; cohesion halved and doubled from each sand's own
# calibrated strength (#950 640 N/m, M950 320).
#   gsdem study examples/studies/fig7-sensitivity-950.yaml   (about 16 minutes on 2 cores)
name: fig7-sensitivity-950
set: {output.every_s: 0.05}
sweep: {seed: [1, 2, 3]}
cases:
  - {name: "950-default", scene: ../squeeze-950-3007.yaml}
  - {name: "950-friction-0.3", scene: ../squeeze-950-3007.yaml, set: {material.friction: 0.3}}
  - {name: "950-rolling-0.05", scene: ../squeeze-950-3007.yaml, set: {effects: "[hcss, damping, friction, rolling, cohesion, gravity]", material.rolling_friction: 0.05}}
  - {name: "950-cohesion-half", scene: ../squeeze-950-3007.yaml, set: {material.cohesion_strength_N_per_m: 320}}
  - {name: "950-cohesion-double", scene: ../squeeze-950-3007.yaml, set: {material.cohesion_strength_N_per_m: 1280}}
  - {name: "M950-default", scene: ../squeeze-M950-2998.yaml}
  - {name: "M950-friction-0.3", scene: ../squeeze-M950-2998.yaml, set: {material.friction: 0.3}}
  - {name: "M950-rolling-0.05", scene: ../squeeze-M950-2998.yaml, set: {effects: "[hcss, damping, friction, rolling, cohesion, gravity]", material.rolling_friction: 0.05}}
  - {name: "M950-cohesion-half", scene: ../squeeze-M950-2998.yaml, set: {material.cohesion_strength_N_per_m: 160}}
  - {name: "M950-cohesion-double", scene: ../squeeze-M950-2998.yaml, set: {material.cohesion_strength_N_per_m: 640}}
