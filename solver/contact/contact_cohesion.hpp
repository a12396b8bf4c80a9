// Cohesion of the bentonite shell.
//
// While two shells overlap the wet bentonite bonds them with a constant pull F_coh; when they part
// the bridge thins and the pull falls linearly to zero at the rupture gap. The pull is continuous in
// the separation, so cohesion stores no energy it cannot give back: the dash-pot alone dissipates.
// F_coh = strength * R_eff (R_eff = R_i R_j / (R_i + R_j)), like a liquid bridge's 2 pi gamma R;
// strength and rupture gap are scene inputs, calibrated in docs/calibration.md so the free-fall fill
// rests at the paper's void fraction of about 0.6.
#pragma once

namespace gsdem {

struct CohesionParams {
  double pull_N;        // F_coh, attraction while the shells overlap
  double rupture_gap_m; // separation at which the bridge breaks
};

// Attractive force magnitude (N, >= 0) at overlap delta (m, negative: a gap).
inline double cohesion_pull(const CohesionParams& p, double delta) {
  if (delta >= 0) return p.pull_N;
  const double fraction = 1 + delta / p.rupture_gap_m;
  return fraction > 0 ? p.pull_N * fraction : 0.0;
}

}  // namespace gsdem
