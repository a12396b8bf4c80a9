// Cundall & Strack tangential contact: a spring with history, a dash-pot and a Coulomb slider.
//
// The spring is incremental: its history is the elastic tangential force itself (N), and each step
// adds -k_t v_t dt with k_t of the normal slope in use now. When the normal law changes slope (a
// shell goes flat) the stored force carries over unchanged and only later increments are stiffer;
// a spring stored as a displacement and multiplied by the current k_t would jump by k_c / k_s.
#pragma once
#include <Eigen/Core>
#include <cmath>

#include "contact/inline.hpp"

namespace gsdem {

struct TangentialParams {
  double stiffness;  // N/m, k_t (a fixed ratio of the normal slope in use)
  double damping;    // N s/m, c_t
  double friction;   // mu, |F_t| <= mu F_n
};

// Updates the spring force f_s (N on body i, 3-vector of contact history) with the tangential
// relative velocity v_t (m/s, already in the tangent plane) and returns the tangential force on body
// i (N): f_s - c_t v_t, at most mu F_n. The history is first turned into the current tangent plane
// (keeping its length), so a rolling contact does not build a normal component. At the slider limit
// the spring is reset to what gives exactly mu F_n, so unloading starts from the slip force.
GSDEM_INLINE Eigen::Vector3d tangential_force(const TangentialParams& p, const Eigen::Vector3d& n,
                                        const Eigen::Vector3d& v_t, double normal_force, double dt,
                                        Eigen::Vector3d& f_s) {
  const double len0_sq = f_s.squaredNorm();
  if (len0_sq > 0) {  // a new contact has no spring to turn
    const double along_n = f_s.dot(n);
    f_s -= along_n * n;
    // Back to the old length: sqrt(len0^2 / len1^2) = (1 - u)^(-1/2), u = along_n^2 / len0^2. In one
    // step the normal turns by ~ |v_t| dt / R (~1e-4 rad), so u ~ 1e-8 and the series 1 + u/2 + 3u^2/8
    // is exact to round-off without the square root on the kernel's critical path.
    const double u = along_n * along_n / len0_sq;
    if (u < 1e-4) f_s *= 1 + u * (0.5 + 0.375 * u);
    else if (u < 1) f_s *= 1 / std::sqrt(1 - u);
  }
  f_s -= p.stiffness * dt * v_t;
  Eigen::Vector3d f = f_s - p.damping * v_t;
  const double f_max = p.friction * normal_force;
  const double f_sq = f.squaredNorm();
  if (f_sq > f_max * f_max) {
    f *= f_max / std::sqrt(f_sq);
    f_s = f + p.damping * v_t;
  }
  return f;
}

}  // namespace gsdem
