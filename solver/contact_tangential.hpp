// Cundall & Strack tangential contact: a spring with history, a dash-pot and a Coulomb slider.
#pragma once
#include <Eigen/Core>
#include <cmath>

#include "inline.hpp"

namespace gsdem {

struct TangentialParams {
  double stiffness;  // N/m, k_t (a fixed ratio of the current normal slope)
  double damping;    // N s/m, c_t
  double friction;   // mu, |F_t| <= mu F_n
};

// Updates the spring elongation xi (m, 3-vector of contact history) with the tangential relative
// velocity v_t (m/s, already in the tangent plane) and returns the tangential force on body i (N).
// The history is first turned into the current tangent plane (keeping its length), so a rolling
// contact does not build a normal component. At the slider limit the spring is reset to the length
// that gives exactly mu F_n, so unloading starts from the slip force (no stored over-stretch).
GSDEM_INLINE Eigen::Vector3d tangential_force(const TangentialParams& p, const Eigen::Vector3d& n,
                                        const Eigen::Vector3d& v_t, double normal_force, double dt,
                                        Eigen::Vector3d& xi) {
  const double len0_sq = xi.squaredNorm();
  if (len0_sq > 0) {  // a new contact has no spring to turn
    const double along_n = xi.dot(n);
    xi -= along_n * n;
    // Back to the old length: sqrt(len0^2 / len1^2) = (1 - u)^(-1/2), u = along_n^2 / len0^2. In one
    // step the normal turns by ~ |v_t| dt / R (~1e-4 rad), so u ~ 1e-8 and the series 1 + u/2 + 3u^2/8
    // is exact to round-off without the square root on the kernel's critical path.
    const double u = along_n * along_n / len0_sq;
    if (u < 1e-4) xi *= 1 + u * (0.5 + 0.375 * u);
    else if (u < 1) xi *= 1 / std::sqrt(1 - u);
  }
  xi += v_t * dt;
  Eigen::Vector3d f = -p.stiffness * xi - p.damping * v_t;
  const double f_max = p.friction * normal_force;
  const double f_sq = f.squaredNorm();
  if (f_sq > f_max * f_max) {
    f *= f_max / std::sqrt(f_sq);
    xi = -(f + p.damping * v_t) / p.stiffness;
  }
  return f;
}

}  // namespace gsdem
