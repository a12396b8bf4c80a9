// Hard-Core/Soft-Shell normal elasticity (paper Fig. 1; Maeda [1-3]).
//
// The element is a hard core of diameter d_c inside a soft bentonite shell of thickness t. Two
// elements in contact first compress their shells (slope k_s); once the overlap passes the combined
// shell range t_ij = t_i + t_j the shells are squeezed flat and the cores take the increment (k_c).
// Pair stiffnesses combine in series, k = k_i k_j / (k_i + k_j): the two bodies are springs in a row.
#pragma once
#include <algorithm>

namespace gsdem {

inline double series_stiffness(double k_i, double k_j) { return k_i * k_j / (k_i + k_j); }

struct HcssPair {
  double k_shell;      // N/m, series-combined shell stiffness
  double k_core;       // N/m, series-combined core stiffness
  double shell_range;  // m, t_ij = t_i + t_j
};

// Elastic normal force (N, repulsive positive) at overlap delta >= 0 (m). Continuous at t_ij:
// F = k_s delta for delta <= t_ij, k_s t_ij + k_c (delta - t_ij) beyond.
// Written as k_s delta + (k_c - k_s) max(delta - t_ij, 0): the same function without a branch,
// which the contact loop would mispredict wherever shell and core contacts mix.
inline double hcss_force(const HcssPair& p, double delta) {
  return p.k_shell * delta + (p.k_core - p.k_shell) * std::max(delta - p.shell_range, 0.0);
}

// The slope dF/d(delta) at overlap delta: what the dash-pot and tangential spring scale with.
inline bool in_core_range(const HcssPair& p, double delta) { return delta > p.shell_range; }

}  // namespace gsdem
