// Hard-Core/Soft-Shell normal elasticity (paper Fig. 1; Maeda [1-3]), body by body.
//
// An element is a hard core inside a soft bentonite shell of thickness t. Under a contact force F
// its shell compresses by F / k_s until it is flat (F = k_s t), then the core takes the increment
// with slope k_c. The two bodies of a contact are springs in a row carrying the same force, so the
// pair's overlap is delta_i(F) + delta_j(F) (the paper: "the stiffness k_ij is calculated by using
// the combined method"). Inverted, F(delta) is piecewise linear with up to three slopes: both shells
// compress; the weaker shell is flat (its core in series with the other's shell); both are flat.
// Equal elements (or equal flattening forces) skip the middle slope: the classic two-slope law with
// the switch at t_i + t_j. A wall is rigid: the element alone, switching at its own t.
// docs/physics.md says what this replaced (one switch at t_i + t_j for every pair) and why.
#pragma once
#include <algorithm>

namespace gsdem {

inline double series_stiffness(double k_i, double k_j) { return k_i * k_j / (k_i + k_j); }

// One element's HCSS constants.
struct HcssBody {
  double k_shell;  // N/m
  double k_core;   // N/m
  double shell_m;  // m, shell thickness t
};

// A contact's elastic law: three slopes and the two overlaps at which they change.
struct HcssPair {
  double k_shell;      // N/m, both shells compress: k_s,i k_s,j / (k_s,i + k_s,j)
  double k_mixed;      // N/m, the first shell flat: its core in series with the other shell
  double k_core;       // N/m, both flat: k_c,i k_c,j / (k_c,i + k_c,j)
  double first_flat_m; // m, overlap at which the first shell is flat
  double both_flat_m;  // m, overlap at which the second one is (>= first_flat_m)
};

// The pair law of two bodies in series.
inline HcssPair hcss_pair(const HcssBody& i, const HcssBody& j) {
  const double flat_i_N = i.k_shell * i.shell_m, flat_j_N = j.k_shell * j.shell_m;
  if (flat_i_N == flat_j_N) {  // both flat at once: two slopes, switching at t_i + t_j
    const double k_core = series_stiffness(i.k_core, j.k_core);
    return {series_stiffness(i.k_shell, j.k_shell), k_core, k_core, i.shell_m + j.shell_m, i.shell_m + j.shell_m};
  }
  const bool i_first = flat_i_N < flat_j_N;
  const HcssBody& a = i_first ? i : j;  // flat first, at force F_a = k_s,a t_a
  const HcssBody& b = i_first ? j : i;  // flat at F_b = k_s,b t_b
  const double F_a = std::min(flat_i_N, flat_j_N), F_b = std::max(flat_i_N, flat_j_N);
  // delta(F_a) = t_a + F_a / k_s,b; delta(F_b) = t_a + (F_b - F_a) / k_c,a + t_b.
  return {series_stiffness(a.k_shell, b.k_shell), series_stiffness(a.k_core, b.k_shell),
          series_stiffness(a.k_core, b.k_core), a.shell_m + F_a / b.k_shell,
          a.shell_m + b.shell_m + (F_b - F_a) / a.k_core};
}

// An element against a rigid wall: its own shell, then its own core.
inline HcssPair hcss_wall(const HcssBody& i) {
  return {i.k_shell, i.k_core, i.k_core, i.shell_m, i.shell_m};
}

// Elastic normal force (N, repulsive positive) at overlap delta >= 0 (m), continuous:
// F = k_shell delta + (k_mixed - k_shell) (delta - d1)+ + (k_core - k_mixed) (delta - d2)+.
// Written with max() instead of branches, which the contact loop would mispredict wherever the
// ranges mix; with two slopes the last term is an exact zero. On plain doubles for the SIMD lanes
// (contact_lanes.hpp): a 5-double HcssPair built inside their loop stops GCC from vectorizing it.
inline double hcss_force(double k_shell, double k_mixed, double k_core, double first_flat_m, double both_flat_m,
                         double delta) {
  return k_shell * delta + (k_mixed - k_shell) * std::max(delta - first_flat_m, 0.0) +
         (k_core - k_mixed) * std::max(delta - both_flat_m, 0.0);
}
inline double hcss_force(const HcssPair& p, double delta) {
  return hcss_force(p.k_shell, p.k_mixed, p.k_core, p.first_flat_m, p.both_flat_m, delta);
}

// Elastic energy stored at overlap delta (J, zero at a gap): the integral of hcss_force.
inline double hcss_energy(const HcssPair& p, double delta) {
  delta = std::max(delta, 0.0);
  const double d1 = std::max(delta - p.first_flat_m, 0.0), d2 = std::max(delta - p.both_flat_m, 0.0);
  return 0.5 * (p.k_shell * delta * delta + (p.k_mixed - p.k_shell) * d1 * d1 + (p.k_core - p.k_mixed) * d2 * d2);
}

// Of three values given for the three slopes, the one of the slope in use at overlap delta: the
// slope itself, its dash-pot (a select, not a branch, in the SIMD lanes).
inline double by_slope(double first_flat_m, double both_flat_m, double delta, double shell, double mixed,
                       double core) {
  return delta > both_flat_m ? core : (delta > first_flat_m ? mixed : shell);
}
inline double hcss_by_slope(const HcssPair& p, double delta, double shell, double mixed, double core) {
  return by_slope(p.first_flat_m, p.both_flat_m, delta, shell, mixed, core);
}

// dF/d(delta) at overlap delta.
inline double hcss_slope(const HcssPair& p, double delta) {
  return hcss_by_slope(p, delta, p.k_shell, p.k_mixed, p.k_core);
}

// omega^2 = k / m_eff (1/s^2) of the slope in use at overlap delta, 0 at a gap: the contact's
// pi / omega is what the adaptive time step resolves (step/time_step.hpp). Plain doubles, for
// the SIMD lanes.
inline double hcss_omega2(double k_shell, double k_mixed, double k_core, double first_flat_m, double both_flat_m,
                          double inv_m_eff_per_kg, double delta) {
  return delta > 0 ? by_slope(first_flat_m, both_flat_m, delta, k_shell, k_mixed, k_core) * inv_m_eff_per_kg : 0.0;
}

}  // namespace gsdem
