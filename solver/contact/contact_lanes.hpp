// The particle-particle contact law over a batch of pairs, one SIMD lane per pair.
//
// The same law as evaluate_contact (contact_model.hpp: HCSS, dash-pot, cohesion, Cundall-Strack
// spring with turn, rescale and slip, rolling resistance), written so that GCC vectorizes the loop
// over the lanes: the inputs and outputs are structure-of-arrays, every decision is a per-lane
// select instead of a branch (the contact is open or closed, the spring sticks or slips), and
// the 3-vectors in the loop are plain doubles (Eigen's vectors as lane-local values block the
// vectorizer; docs/performance.md). Each piece of the law is the one function the walls use too
// (hcss_force, cohesion_pull, tangential_step, rolling_torque, on plain doubles); what is written
// here is the geometry, the batch and the open/closed selects. The walls keep evaluate_contact,
// one contact at a time.
// tests/test_contact_lanes.cpp checks each lane against evaluate_contact on random contacts.
#pragma once
#include <Eigen/Core>
#include <algorithm>
#include <cmath>

#include "contact/contact_cohesion.hpp"
#include "contact/contact_hcss.hpp"
#include "contact/contact_rolling.hpp"
#include "contact/contact_table.hpp"
#include "contact/contact_tangential.hpp"
#include "scene/effects.hpp"

namespace gsdem {

constexpr int kLanes = 32;

// The tangential spring's k_t / k and c_t / c of the slope in use: the material's, the same for
// every pair (a value, not lane data: PairParams::kt_per_kn, ct_per_cn).
struct TangentialRatios {
  double kt_per_kn, ct_per_cn;
};

// One batch of pairs: filled lane by lane by the force loop, evaluated at once, then scattered.
struct PairLanes {
  // In: the geometry and motion of each pair (body i minus body j), its constants, its spring.
  double dx[kLanes], dy[kLanes], dz[kLanes];     // m, x_i - x_j
  double dist2[kLanes];                          // m^2, |x_i - x_j|^2
  double arm_i[kLanes], arm_j[kLanes];           // m, the radii: centre to contact point
  double vx[kLanes], vy[kLanes], vz[kLanes];     // m/s, v_i - v_j
  double wix[kLanes], wiy[kLanes], wiz[kLanes];  // rad/s, spin of i
  double wjx[kLanes], wjy[kLanes], wjz[kLanes];  // rad/s, spin of j
  double k_shell[kLanes], k_mixed[kLanes], k_core[kLanes], first_flat[kLanes], both_flat[kLanes];
  double damp_shell[kLanes], damp_mixed[kLanes], damp_core[kLanes], inv_m_eff[kLanes];
  double friction[kLanes], pull[kLanes], rupture_gap[kLanes], rolling_arm[kLanes];
  // In and out: the tangential spring force (N); zero again when the contact has opened.
  double hx[kLanes], hy[kLanes], hz[kLanes];
  // Out: the force on i (j gets the opposite) and the torques on i and j.
  double fx[kLanes], fy[kLanes], fz[kLanes];
  double tix[kLanes], tiy[kLanes], tiz[kLanes];
  double tjx[kLanes], tjy[kLanes], tjz[kLanes];
  // Out: omega^2 of the slope the contact will be on look_ahead_s ahead (contact_hcss.hpp).
  double omega2[kLanes];

  // Lane l: the pair's constants (its row of the table), x_i - x_j and its square, the radii,
  // v_i - v_j, the spins and the spring (none without friction).
  void set(int l, const PairParams& p, const Eigen::Vector3d& d, double d_sq, double r_i, double r_j,
           const Eigen::Vector3d& dv, const Eigen::Vector3d& w_i, const Eigen::Vector3d& w_j, const double* spring) {
    dx[l] = d.x();
    dy[l] = d.y();
    dz[l] = d.z();
    dist2[l] = d_sq;
    arm_i[l] = r_i;
    arm_j[l] = r_j;
    vx[l] = dv.x();
    vy[l] = dv.y();
    vz[l] = dv.z();
    wix[l] = w_i.x();
    wiy[l] = w_i.y();
    wiz[l] = w_i.z();
    wjx[l] = w_j.x();
    wjy[l] = w_j.y();
    wjz[l] = w_j.z();
    if (spring) {
      hx[l] = spring[0];
      hy[l] = spring[1];
      hz[l] = spring[2];
    }
    k_shell[l] = p.hcss.k_shell;
    k_mixed[l] = p.hcss.k_mixed;
    k_core[l] = p.hcss.k_core;
    first_flat[l] = p.hcss.first_flat_m;
    both_flat[l] = p.hcss.both_flat_m;
    damp_shell[l] = p.damp_shell;
    damp_mixed[l] = p.damp_mixed;
    damp_core[l] = p.damp_core;
    inv_m_eff[l] = p.inv_m_eff_per_kg;
    friction[l] = p.friction;
    pull[l] = p.cohesion.pull_N;
    rupture_gap[l] = p.cohesion.rupture_gap_m;
    rolling_arm[l] = p.rolling_arm_m;
  }
};

// Fills every lane's outputs and springs (all kLanes: lanes the caller did not fill compute
// harmless numbers that it ignores; PairLanes starts with every lane at a benign open contact).
// look_ahead_s: how far ahead omega2 looks at the present approach speed (step/time_step.hpp).
template <unsigned Effects>
inline void evaluate_lanes(PairLanes& b, double dt_s, TangentialRatios tangential, double look_ahead_s) {
#pragma omp simd
  for (int l = 0; l < kLanes; ++l) {
    // The geometry: one square root and one division, for the normal and the overlap.
    const double inv_dist = 1 / std::sqrt(b.dist2[l]);
    const double nx = b.dx[l] * inv_dist, ny = b.dy[l] * inv_dist, nz = b.dz[l] * inv_dist;
    const double delta = b.arm_i[l] + b.arm_j[l] - b.dist2[l] * inv_dist;  // overlap (negative: a gap)
    const bool touch = delta > 0;
    const double first_flat = b.first_flat[l], both_flat = b.both_flat[l];
    const double damp = by_slope(first_flat, both_flat, delta, b.damp_shell[l], b.damp_mixed[l], b.damp_core[l]);
    // Velocity of i relative to j at the contact point: v_i - v_j - (a_i w_i + a_j w_j) x n.
    const double sx = b.arm_i[l] * b.wix[l] + b.arm_j[l] * b.wjx[l];
    const double sy = b.arm_i[l] * b.wiy[l] + b.arm_j[l] * b.wjy[l];
    const double sz = b.arm_i[l] * b.wiz[l] + b.arm_j[l] * b.wjz[l];
    const double rx = b.vx[l] - (sy * nz - sz * ny);
    const double ry = b.vy[l] - (sz * nx - sx * nz);
    const double rz = b.vz[l] - (sx * ny - sy * nx);
    const double v_n = rx * nx + ry * ny + rz * nz;
    b.omega2[l] = hcss_omega2(b.k_shell[l], b.k_mixed[l], b.k_core[l], first_flat, both_flat, b.inv_m_eff[l],
                              delta - look_ahead_s * std::min(v_n, 0.0));

    // HCSS (contact_hcss.hpp) and the clamped dash-pot (contact_damping.hpp).
    double fn = hcss_force(b.k_shell[l], b.k_mixed[l], b.k_core[l], first_flat, both_flat, delta);
    if constexpr (Effects & kDamping) fn = std::max(fn - damp * v_n, 0.0);
    fn = touch ? fn : 0.0;
    // Cohesion (contact_cohesion.hpp): the full pull while touching, falling to zero at the gap.
    double pull = 0;
    if constexpr (Effects & kCohesion) pull = cohesion_pull(CohesionParams{b.pull[l], b.rupture_gap[l]}, delta);
    double fx = (fn - pull) * nx, fy = (fn - pull) * ny, fz = (fn - pull) * nz;
    double tix = 0, tiy = 0, tiz = 0, tjx = 0, tjy = 0, tjz = 0;

    if constexpr (Effects & kFriction) {
      // Cundall-Strack (contact_tangential.hpp), k_t of the slope in use.
      double hx = b.hx[l], hy = b.hy[l], hz = b.hz[l], ftx, fty, ftz;
      const double tx = rx - v_n * nx, ty = ry - v_n * ny, tz = rz - v_n * nz;
      const double slope = by_slope(first_flat, both_flat, delta, b.k_shell[l], b.k_mixed[l], b.k_core[l]);
      tangential_step(nx, ny, nz, tx, ty, tz, tangential.kt_per_kn * slope * dt_s, tangential.ct_per_cn * damp,
                      b.friction[l] * fn, hx, hy, hz, ftx, fty, ftz);
      b.hx[l] = touch ? hx : 0.0;
      b.hy[l] = touch ? hy : 0.0;
      b.hz[l] = touch ? hz : 0.0;
      ftx = touch ? ftx : 0.0;
      fty = touch ? fty : 0.0;
      ftz = touch ? ftz : 0.0;
      fx += ftx;
      fy += fty;
      fz += ftz;
      // Torques: -a n x F_t on each body.
      const double mx = ny * ftz - nz * fty, my = nz * ftx - nx * ftz, mz = nx * fty - ny * ftx;
      tix = -b.arm_i[l] * mx;
      tiy = -b.arm_i[l] * my;
      tiz = -b.arm_i[l] * mz;
      tjx = -b.arm_j[l] * mx;
      tjy = -b.arm_j[l] * my;
      tjz = -b.arm_j[l] * mz;
    }
    if constexpr (Effects & kRolling) {
      // Rolling resistance (contact_rolling.hpp).
      double mx, my, mz;
      rolling_torque(b.rolling_arm[l], fn, b.wix[l] - b.wjx[l], b.wiy[l] - b.wjy[l], b.wiz[l] - b.wjz[l], mx, my, mz);
      tix += mx;
      tiy += my;
      tiz += mz;
      tjx -= mx;
      tjy -= my;
      tjz -= mz;
    }
    b.fx[l] = fx;
    b.fy[l] = fy;
    b.fz[l] = fz;
    b.tix[l] = tix;
    b.tiy[l] = tiy;
    b.tiz[l] = tiz;
    b.tjx[l] = tjx;
    b.tjy[l] = tjy;
    b.tjz[l] = tjz;
  }
}

}  // namespace gsdem
