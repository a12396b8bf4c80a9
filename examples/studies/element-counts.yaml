# The paper's Fig. 5: the squeeze of #650 with 942 (Table 2), 2029 (identified) and 3181 (Table 4)
# elements, five random placements each; 3181 elements identified with Table 2's element law
# (k_c = C sqrt(d_e), k_s = 0.2 k_c, docs/psd.md) instead of Table 4's stiffer shells; and 2029 and
# 3181 elements with the stiffness per diameter of Table 2's (k proportional to d_e, the same
# stress-strain curve at any element count). Every scene's cohesion is calibrated to a fill void
# fraction of 0.60 (docs/calibration.md).
#   gsdem study examples/studies/element-counts.yaml      (about 11 minutes on 2 cores)
name: element-counts
set: {output.every_s: 0.05}   # snapshots every 50 ms are enough for a study
sweep: {seed: [1, 2, 3, 4, 5]}
cases:
  - {name: n942, scene: ../squeeze-650.yaml}
  - {name: n2029, scene: ../squeeze-650-2029.yaml}
  - {name: n3181, scene: ../squeeze-650-3181.yaml}
  - {name: n3181-identified, scene: ../squeeze-650-3181.yaml, set: {sand.table: identified}}
  - {name: n2029-per-diameter, scene: ../squeeze-650-2029.yaml, set: {sand.stiffness_from_elements: 942}}
  - {name: n3181-per-diameter, scene: ../squeeze-650-3181.yaml, set: {sand.stiffness_from_elements: 942}}
