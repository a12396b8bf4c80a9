// The contact law, composed once from its pieces: HCSS (contact_hcss.hpp), the clamped dash-pot
// (contact_damping.hpp), cohesion by the scene's law (contact_cohesion.hpp or contact_sjkr.hpp),
// the Cundall-Strack spring (contact_tangential.hpp) and rolling resistance (contact_rolling.hpp).
//
// Every contact goes through contact_law: the pairs in batches of SIMD lanes (contact_lanes.hpp),
// the flat, cylinder and mesh walls one at a time (evaluate_contact, below: body j is the wall, its
// arm and spin zero). The law works on one lane of a ContactLanes, structure-of-arrays on plain
// doubles with every decision a per-lane select, so that inlined into the pairs' loop GCC
// vectorizes it (Eigen's vectors as lane-local values block the vectorizer; docs/performance.md).
// `if constexpr` removes every piece not in Effects, with its branch and its history.
#pragma once
#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>

#include "contact/contact_cohesion.hpp"
#include "contact/contact_hcss.hpp"
#include "contact/contact_rolling.hpp"
#include "contact/contact_sjkr.hpp"
#include "contact/contact_table.hpp"
#include "contact/contact_tangential.hpp"
#include "contact/inline.hpp"
#include "scene/effects.hpp"

namespace gsdem {

// The tangential spring's k_t / k and c_t / c of the slope in use: the material's, the same for
// every contact (a value, not lane data: PairParams::kt_per_kn, ct_per_cn).
struct TangentialRatios {
  double kt_per_kn, ct_per_cn;
};

// N contacts, one per lane: their constants (a row of the contact table each), their motion, their
// springs, and what the law returns.
template <int N>
struct ContactLanes {
  // In: the arms (centre to contact point: the radii; 0 for a wall), v_i - v_j and the spins.
  double arm_i[N], arm_j[N];               // m
  double vx[N], vy[N], vz[N];              // m/s
  double wix[N], wiy[N], wiz[N];           // rad/s, spin of i
  double wjx[N], wjy[N], wjz[N];           // rad/s, spin of j
  // In: the pair's constants (contact_table.hpp).
  double k_shell[N], k_mixed[N], k_core[N], first_flat[N], both_flat[N];
  double damp_shell[N], damp_mixed[N], damp_core[N], inv_m_eff[N];
  double friction[N], cohesion_strength[N], cohesion_range[N], rolling_arm[N];
  // In and out: the tangential spring force (N); zero again when the contact has opened.
  double hx[N], hy[N], hz[N];
  // Out: the force on i (j gets the opposite), its repulsive normal part (elastic + dash-pot, N,
  // for the walls' loads), the torques on i and j.
  double fx[N], fy[N], fz[N], normal_force[N];
  double tix[N], tiy[N], tiz[N];
  double tjx[N], tjy[N], tjz[N];
  // Out: omega^2 of the slope the contact will be on look_ahead_s ahead (contact_hcss.hpp).
  double omega2[N];

  // The lanes' constants (the members above), and each one's value in a row of the table: one
  // list, for the copy of a row into a lane and the table's columns (contact_lanes.hpp).
  static constexpr int kConstants = 13;
  static constexpr double (ContactLanes::*kConstantLanes[kConstants])[N] = {
      &ContactLanes::k_shell,    &ContactLanes::k_mixed,   &ContactLanes::k_core,
      &ContactLanes::first_flat, &ContactLanes::both_flat, &ContactLanes::damp_shell,
      &ContactLanes::damp_mixed, &ContactLanes::damp_core, &ContactLanes::inv_m_eff,
      &ContactLanes::friction,   &ContactLanes::cohesion_strength, &ContactLanes::cohesion_range,
      &ContactLanes::rolling_arm};
  static constexpr std::array<double, kConstants> constants_of(const PairParams& p) {
    return {p.hcss.k_shell,   p.hcss.k_mixed, p.hcss.k_core,      p.hcss.first_flat_m,    p.hcss.both_flat_m,
            p.damp_shell,     p.damp_mixed,   p.damp_core,        p.inv_m_eff_per_kg,     p.friction,
            p.cohesion.strength, p.cohesion.range_m, p.rolling_arm_m};
  }

  // Lane l: the contact's constants, its arms, v_i - v_j, the spins and the spring (none without
  // friction).
  void set(int l, const PairParams& p, double r_i, double r_j, const double* dv, const double* w_i,
           const double* w_j, const double* spring) {
    set_motion(l, r_i, r_j, dv, w_i, w_j, spring);
    const std::array<double, kConstants> c = constants_of(p);
    for (int k = 0; k < kConstants; ++k) (this->*kConstantLanes[k])[l] = c[k];
  }
  // The same without the constants (for lanes whose constants are filled from the table's columns).
  void set_motion(int l, double r_i, double r_j, const double* dv, const double* w_i, const double* w_j,
                  const double* spring) {
    arm_i[l] = r_i;
    arm_j[l] = r_j;
    vx[l] = dv[0];
    vy[l] = dv[1];
    vz[l] = dv[2];
    wix[l] = w_i[0];
    wiy[l] = w_i[1];
    wiz[l] = w_i[2];
    wjx[l] = w_j[0];
    wjy[l] = w_j[1];
    wjz[l] = w_j[2];
    if (spring) {
      hx[l] = spring[0];
      hy[l] = spring[1];
      hz[l] = spring[2];
    }
  }
};

// The law on lane l, given the contact's unit normal n (from j to i) and overlap delta (m,
// negative: a gap). Fills the lane's outputs and its spring. look_ahead_s: how far ahead omega2
// looks at the present approach speed (step/time_step.hpp).
template <unsigned Effects, int N>
GSDEM_INLINE void contact_law(ContactLanes<N>& b, int l, double nx, double ny, double nz, double delta, double dt_s,
                              TangentialRatios tangential, double look_ahead_s) {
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

  // HCSS and the clamped dash-pot.
  double fn = hcss_force(b.k_shell[l], b.k_mixed[l], b.k_core[l], first_flat, both_flat, delta);
  if constexpr (Effects & kDamping) fn = std::max(fn - damp * v_n, 0.0);
  fn = touch ? fn : 0.0;
  b.normal_force[l] = fn;
  // Cohesion by the scene's law.
  double pull = 0;
  if constexpr ((Effects & kCohesion) && (Effects & kSjkr))
    pull = sjkr_pull(b.cohesion_strength[l], delta, b.arm_i[l], b.arm_j[l]);
  else if constexpr (Effects & kCohesion)
    pull = cohesion_pull(b.cohesion_strength[l], b.cohesion_range[l], delta);
  double fx = (fn - pull) * nx, fy = (fn - pull) * ny, fz = (fn - pull) * nz;
  double tix = 0, tiy = 0, tiz = 0, tjx = 0, tjy = 0, tjz = 0;

  if constexpr (Effects & kFriction) {
    // Cundall-Strack, k_t of the slope in use.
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

// One contact at a time through the same law: the walls' contacts (flat, cylinder and mesh: body j
// is the wall, its arm and spin zero, its velocity the wall's) and the tests' single contacts. The
// caller computes the geometry (normal, overlap, lever arms).
using Vec3 = Eigen::Vector3d;

struct ContactGeometry {
  Vec3 n;        // unit normal from body j towards body i
  double delta;  // m, overlap R_i + R_j - distance (negative: a gap)
  double arm_i;  // m, centre of i to the contact point
  double arm_j;  // m, centre of j to the contact point (0 for a wall)
};

struct BodyMotion {
  Vec3 v;  // m/s
  Vec3 w;  // rad/s
};

struct ContactResult {
  Vec3 force_i = Vec3::Zero();   // N, on body i (body j gets the opposite)
  Vec3 torque_i = Vec3::Zero();  // N m
  Vec3 torque_j = Vec3::Zero();  // N m
  double normal_force = 0;       // N, repulsive part (elastic + dash-pot), for pressures and friction
  double omega2 = 0;             // 1/s^2, of the slope in reach look_ahead_s ahead (contact_law.hpp)
};

// `history` points at the contact's 3-vector tangential spring force (only read with kFriction; it
// is reset when the contact opens). A gap beyond the law's reach gives zero force and torques.
template <unsigned Effects>
GSDEM_INLINE ContactResult evaluate_contact(const PairParams& p, const ContactGeometry& g, const BodyMotion& bi,
                                            const BodyMotion& bj, double dt_s, double* history,
                                            double look_ahead_s = 0) {
  ContactLanes<1> c;
  const Vec3 dv = bi.v - bj.v;
  c.set(0, p, g.arm_i, g.arm_j, dv.data(), bi.w.data(), bj.w.data(), nullptr);
  if constexpr (Effects & kFriction) {
    c.hx[0] = history[0];
    c.hy[0] = history[1];
    c.hz[0] = history[2];
  }
  contact_law<Effects>(c, 0, g.n.x(), g.n.y(), g.n.z(), g.delta, dt_s, TangentialRatios{p.kt_per_kn, p.ct_per_cn},
                       look_ahead_s);
  if constexpr (Effects & kFriction) {
    history[0] = c.hx[0];
    history[1] = c.hy[0];
    history[2] = c.hz[0];
  }
  ContactResult r;
  r.force_i = Vec3(c.fx[0], c.fy[0], c.fz[0]);
  r.torque_i = Vec3(c.tix[0], c.tiy[0], c.tiz[0]);
  r.torque_j = Vec3(c.tjx[0], c.tjy[0], c.tjz[0]);
  r.normal_force = c.normal_force[0];
  r.omega2 = c.omega2[0];
  return r;
}

}  // namespace gsdem
