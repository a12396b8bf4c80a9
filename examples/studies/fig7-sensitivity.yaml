# Fig. 7's question: what decides how straight void fraction against plate pressure is, for #650
# (a size distribution) against M650 (one size)? The paper has M650 straight and #650 curved, from
# rearrangement; at the examples' settings this model has both curved, #650 a little less
# (docs/studies.md). Each of friction, rolling resistance, cohesion strength, restitution and plate
# speed moved one at a time to either end of a plausible range, five seeds each, both sands;
# pipelines/figures/fig7_sensitivity.py draws the R^2 of each and their difference.
#   gsdem study examples/studies/fig7-sensitivity.yaml       (about 11 minutes on 2 cores)
name: fig7-sensitivity
set: {output.every_s: 0.05}
sweep: {seed: [1, 2, 3, 4, 5]}
cases:
  - {name: "650-default", scene: ../squeeze-650.yaml}
  - {name: "650-friction-0.3", scene: ../squeeze-650.yaml, set: {material.friction: 0.3}}
  - {name: "650-friction-0.7", scene: ../squeeze-650.yaml, set: {material.friction: 0.7}}
  - {name: "650-rolling-0.05", scene: ../squeeze-650.yaml, set: {effects: "[hcss, damping, friction, rolling, cohesion, gravity]", material.rolling_friction: 0.05}}
  - {name: "650-rolling-0.2", scene: ../squeeze-650.yaml, set: {effects: "[hcss, damping, friction, rolling, cohesion, gravity]", material.rolling_friction: 0.2}}
  - {name: "650-cohesion-160", scene: ../squeeze-650.yaml, set: {material.cohesion_strength_N_per_m: 160}}
  - {name: "650-cohesion-640", scene: ../squeeze-650.yaml, set: {material.cohesion_strength_N_per_m: 640}}
  - {name: "650-restitution-0.2", scene: ../squeeze-650.yaml, set: {material.restitution: 0.2}}
  - {name: "650-restitution-0.8", scene: ../squeeze-650.yaml, set: {material.restitution: 0.8}}
  - {name: "650-speed-0.025", scene: ../squeeze-650.yaml, set: {phases.1.speed_m_per_s: 0.025, phases.1.max_time_s: 3.0}}
  - {name: "650-speed-0.1", scene: ../squeeze-650.yaml, set: {phases.1.speed_m_per_s: 0.1}}
  - {name: "M650-default", scene: ../squeeze-M650-961.yaml}
  - {name: "M650-friction-0.3", scene: ../squeeze-M650-961.yaml, set: {material.friction: 0.3}}
  - {name: "M650-friction-0.7", scene: ../squeeze-M650-961.yaml, set: {material.friction: 0.7}}
  - {name: "M650-rolling-0.05", scene: ../squeeze-M650-961.yaml, set: {effects: "[hcss, damping, friction, rolling, cohesion, gravity]", material.rolling_friction: 0.05}}
  - {name: "M650-rolling-0.2", scene: ../squeeze-M650-961.yaml, set: {effects: "[hcss, damping, friction, rolling, cohesion, gravity]", material.rolling_friction: 0.2}}
  - {name: "M650-cohesion-160", scene: ../squeeze-M650-961.yaml, set: {material.cohesion_strength_N_per_m: 160}}
  - {name: "M650-cohesion-640", scene: ../squeeze-M650-961.yaml, set: {material.cohesion_strength_N_per_m: 640}}
  - {name: "M650-restitution-0.2", scene: ../squeeze-M650-961.yaml, set: {material.restitution: 0.2}}
  - {name: "M650-restitution-0.8", scene: ../squeeze-M650-961.yaml, set: {material.restitution: 0.8}}
  - {name: "M650-speed-0.025", scene: ../squeeze-M650-961.yaml, set: {phases.1.speed_m_per_s: 0.025, phases.1.max_time_s: 3.0}}
  - {name: "M650-speed-0.1", scene: ../squeeze-M650-961.yaml, set: {phases.1.speed_m_per_s: 0.1}}
