// The particle-particle contacts in batches, one SIMD lane per pair: each lane finds its pair's
// normal and overlap from the centres' offset, then runs the one contact law (contact_law.hpp).
// The force loop fills the lanes one pair at a time, evaluates them at once, and scatters them.
#pragma once
#include <cmath>

#include "contact/contact_law.hpp"

namespace gsdem {

constexpr int kLanes = 32;

// One batch of pairs: the law's lanes, and each pair's x_i - x_j.
struct PairLanes : ContactLanes<kLanes> {
  double dx[kLanes], dy[kLanes], dz[kLanes];  // m, x_i - x_j
  double dist2[kLanes];                       // m^2, |x_i - x_j|^2

  // Lane l: the pair's constants (its row of the table), x_i - x_j and its square, the radii,
  // v_i - v_j, the spins and the spring (none without friction).
  void set(int l, const PairParams& p, const double* d, double d_sq, double r_i, double r_j, const double* dv,
           const double* w_i, const double* w_j, const double* spring) {
    dx[l] = d[0];
    dy[l] = d[1];
    dz[l] = d[2];
    dist2[l] = d_sq;
    ContactLanes::set(l, p, r_i, r_j, dv, w_i, w_j, spring);
  }
};

// Fills every lane's outputs and springs (all kLanes: lanes the caller did not fill compute
// harmless numbers that it ignores; PairLanes starts with every lane at a benign open contact).
template <unsigned Effects>
inline void evaluate_lanes(PairLanes& b, double dt_s, TangentialRatios tangential, double look_ahead_s) {
#pragma omp simd
  for (int l = 0; l < kLanes; ++l) {
    // The geometry: one square root and one division, for the normal and the overlap.
    const double inv_dist = 1 / std::sqrt(b.dist2[l]);
    const double delta = b.arm_i[l] + b.arm_j[l] - b.dist2[l] * inv_dist;  // overlap (negative: a gap)
    contact_law<Effects>(b, l, b.dx[l] * inv_dist, b.dy[l] * inv_dist, b.dz[l] * inv_dist, delta, dt_s, tangential,
                         look_ahead_s);
  }
}

}  // namespace gsdem
