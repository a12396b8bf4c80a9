// Cohesion of the bentonite shell: the liquid-bridge law (material.cohesion_law: bridge, the
// default), and what every cohesion law gives a contact.
//
// While two shells overlap the wet bentonite bonds them with a constant pull F_coh; when they part
// the bridge thins and the pull falls linearly to zero at the rupture gap. The pull is continuous in
// the separation, so cohesion stores no energy it cannot give back: the dash-pot alone dissipates.
// F_coh = strength * R_eff (R_eff = R_i R_j / (R_i + R_j)), like a liquid bridge's 2 pi gamma R;
// strength and rupture gap are scene inputs, calibrated in docs/calibration.md so the free-fall fill
// rests at the paper's void fraction of about 0.6.
#pragma once

namespace gsdem {

// A cohesion law's two constants per pair of element classes (and per class against a wall): its
// strength, in the law's own unit, and the largest gap it pulls across (0: touching contacts only),
// which the neighbour list reaches out to. Zero without the 'cohesion' effect.
struct CohesionPair {
  double strength;  // the bridge: F_coh (N); sjkr: the energy density (J/m^3, contact_sjkr.hpp)
  double range_m;
};

// The bridge's constants: F_coh = strength * R_eff; rupture gap = ratio * (t_i + t_j), the shells.
inline CohesionPair bridge_pair(double strength_N_per_m, double rupture_ratio, double r_eff_m, double shells_m) {
  return {strength_N_per_m * r_eff_m, rupture_ratio * shells_m};
}

// Attractive force magnitude (N, >= 0) at overlap delta (m, negative: a gap), F_coh = pull_N.
inline double cohesion_pull(double pull_N, double rupture_gap_m, double delta) {
  if (delta >= 0) return pull_N;
  const double fraction = 1 + delta / rupture_gap_m;
  return fraction > 0 ? pull_N * fraction : 0.0;
}

}  // namespace gsdem
