// One contact, composed at compile time from the effects a scene switched on.
//
// The geometry (normal, overlap, lever arms) is computed once by the caller and handed to the pieces
// in a fixed order: normal elasticity (HCSS), dash-pot, cohesion, tangential friction, rolling
// resistance. `if constexpr` removes every piece not in Effects, with its branch and its history.
// It serves the particle-wall contacts (body j is the wall: its lever arm and spin are zero, its
// velocity the wall's); the particle-particle contacts go through the same law in batches of SIMD
// lanes (contact_lanes.hpp) with the same pieces, which tests/contact/test_contact_lanes.cpp checks against
// this function.
#pragma once
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>

#include "contact/contact_cohesion.hpp"
#include "contact/contact_hcss.hpp"
#include "contact/contact_rolling.hpp"
#include "contact/contact_table.hpp"
#include "contact/contact_tangential.hpp"
#include "scene/effects.hpp"
#include "contact/inline.hpp"

namespace gsdem {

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
};

// Returns false (and leaves `out` untouched) when the bodies do not interact. `history` points at the
// contact's 3-vector tangential spring force (only read with kFriction; it is reset when the contact opens).
template <unsigned Effects>
GSDEM_INLINE bool evaluate_contact(const PairParams& p, const ContactGeometry& g, const BodyMotion& bi,
                             const BodyMotion& bj, double dt_s, double* history, ContactResult& out) {
  if (g.delta <= 0) {
    if constexpr (Effects & kFriction) history[0] = history[1] = history[2] = 0;
    if constexpr (Effects & kCohesion) {
      const double pull = cohesion_pull(p.cohesion, g.delta);
      if (pull > 0) {
        out.force_i = -pull * g.n;
        out.torque_i.setZero();
        out.torque_j.setZero();
        out.normal_force = 0;
        return true;
      }
    }
    return false;
  }
  // Velocity of i relative to j at the contact point.
  const Vec3 v_rel = bi.v - bj.v - (g.arm_i * bi.w + g.arm_j * bj.w).cross(g.n);
  const double v_n = v_rel.dot(g.n);  // > 0: separating

  double fn = hcss_force(p.hcss, g.delta);
  if constexpr (Effects & kDamping) fn = std::max(fn - damping_at(p, g.delta) * v_n, 0.0);
  out.normal_force = fn;
  out.force_i = fn * g.n;
  if constexpr (Effects & kCohesion) out.force_i -= cohesion_pull(p.cohesion, g.delta) * g.n;

  out.torque_i.setZero();
  out.torque_j.setZero();
  if constexpr (Effects & kFriction) {
    const TangentialParams tp{p.kt_per_kn * hcss_slope(p.hcss, g.delta), p.ct_per_cn * damping_at(p, g.delta),
                              p.friction};
    Eigen::Map<Vec3> spring(history);
    Vec3 spring_local = spring;
    const Vec3 ft = tangential_force(tp, g.n, v_rel - v_n * g.n, fn, dt_s, spring_local);
    spring = spring_local;
    out.force_i += ft;
    const Vec3 n_x_ft = g.n.cross(ft);
    out.torque_i = -g.arm_i * n_x_ft;
    out.torque_j = -g.arm_j * n_x_ft;
  }
  if constexpr (Effects & kRolling) {
    const Vec3 m = rolling_torque(p.rolling_arm_m, fn, bi.w - bj.w);
    out.torque_i += m;
    out.torque_j -= m;
  }
  return true;
}

}  // namespace gsdem
