// The particle-particle contacts in batches, one SIMD lane per pair: each lane finds its pair's
// normal and overlap from the centres' offset, then runs the one contact law (contact_law.hpp).
// The force loop fills the lanes one pair at a time, evaluates them at once, and scatters them.
#pragma once
#include <cmath>
#include <cstdint>
#include <vector>
#if defined(__AVX512F__)
#include <immintrin.h>
#endif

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
    set_offset(l, d, d_sq);
    ContactLanes::set(l, p, r_i, r_j, dv, w_i, w_j, spring);
  }
  // The same, the constants left to fill_constants: the pair's row of the table instead.
  void set_row(int l, int row, const double* d, double d_sq, double r_i, double r_j, const double* dv,
               const double* w_i, const double* w_j, const double* spring) {
    set_offset(l, d, d_sq);
    table_row[l] = row;
    set_motion(l, r_i, r_j, dv, w_i, w_j, spring);
  }
  std::int64_t table_row[kLanes] = {};  // set_row's rows (64-bit: as the permutation reads them)

 private:
  void set_offset(int l, const double* d, double d_sq) {
    dx[l] = d[0];
    dy[l] = d[1];
    dz[l] = d[2];
    dist2[l] = d_sq;
  }
};

// The contact table's constants by column, for a table of at most kRows rows (four classes): then
// a column is two SIMD registers, and a batch's constants are picked from them by the lanes'
// rows with one permutation each per 8 lanes, instead of 13 scalar copies per lane (the copies
// were a third of the stores in the pairs' loop).
struct TableColumns {
  static constexpr int kRows = 16;
  static constexpr int kConstants = ContactLanes<1>::kConstants;
  bool usable = false;  // the table fits, and the machine has the permutation (AVX-512)
  alignas(64) double column[kConstants][kRows] = {};

  explicit TableColumns(const std::vector<PairParams>& rows) {
#if defined(__AVX512F__)
    if (rows.size() > kRows) return;
    for (std::size_t r = 0; r < rows.size(); ++r) {
      const std::array<double, kConstants> c = ContactLanes<1>::constants_of(rows[r]);
      for (int k = 0; k < kConstants; ++k) column[k][r] = c[k];
    }
    usable = true;
#else
    (void)rows;
#endif
  }

  // Lanes [0, used) of b: the constants of their table_row.
  void fill_constants(PairLanes& b, int used) const {
#if defined(__AVX512F__)
    for (int l = 0; l < used; l += 8) {
      const __m512i row = _mm512_loadu_si512(b.table_row + l);
      for (int k = 0; k < kConstants; ++k) {
        const __m512d picked = _mm512_permutex2var_pd(_mm512_load_pd(column[k]), row, _mm512_load_pd(column[k] + 8));
        _mm512_storeu_pd(&(b.*PairLanes::kConstantLanes[k])[l], picked);
      }
    }
#else
    (void)b;
    (void)used;
#endif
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
