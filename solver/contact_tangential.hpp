// Cundall & Strack tangential contact: a spring with history, a dash-pot and a Coulomb slider.
#pragma once
#include <Eigen/Core>
#include <cmath>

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
inline Eigen::Vector3d tangential_force(const TangentialParams& p, const Eigen::Vector3d& n,
                                        const Eigen::Vector3d& v_t, double normal_force, double dt,
                                        Eigen::Vector3d& xi) {
  const double len0 = xi.norm();
  xi -= xi.dot(n) * n;
  const double len1 = xi.norm();
  if (len1 > 0) xi *= len0 / len1;
  xi += v_t * dt;
  Eigen::Vector3d f = -p.stiffness * xi - p.damping * v_t;
  const double f_max = p.friction * normal_force;
  const double f_len = f.norm();
  if (f_len > f_max) {
    f *= f_max / f_len;
    xi = -(f + p.damping * v_t) / p.stiffness;
  }
  return f;
}

}  // namespace gsdem
