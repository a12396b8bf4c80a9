# The paper's Fig. 6 and 7: void fraction against plate pressure for silica, #650 and #950 (sands
# with a size distribution) and the mono-size M650 and M950, five random placements each; every
# scene's cohesion is calibrated to a fill void fraction of 0.60 (docs/calibration.md).
#   gsdem study examples/studies/sands.yaml      (about 7 minutes on 2 cores)
name: sands
set: {output.every_s: 0.05}
sweep: {seed: [1, 2, 3, 4, 5]}
cases:
  - {name: silica, scene: ../squeeze-silica-1017.yaml}
  - {name: "650", scene: ../squeeze-650.yaml}
  - {name: "950", scene: ../squeeze-950-3007.yaml}
  - {name: M650, scene: ../squeeze-M650-961.yaml}
  - {name: M950, scene: ../squeeze-M950-2998.yaml}
