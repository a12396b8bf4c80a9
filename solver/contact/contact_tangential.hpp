// Cundall & Strack tangential contact: a spring with history, a dash-pot and a Coulomb slider.
//
// The spring is incremental: its history is the elastic tangential force itself (N), and each step
// adds -k_t v_t dt with k_t of the normal slope in use now. When the normal law changes slope (a
// shell goes flat) the stored force carries over unchanged and only later increments are stiffer;
// a spring stored as a displacement and multiplied by the current k_t would jump by k_c / k_s.
#pragma once
#include <algorithm>
#include <cmath>

#include "contact/inline.hpp"

namespace gsdem {

// One step of the spring, on plain doubles for the contact law (contact_law.hpp), which the SIMD
// lanes of the pairs and the walls' contacts run alike: every decision is a select, no branch.
// In: the unit normal n (from j to i), the tangential relative velocity t (m/s, in the tangent
// plane), k_t dt (N/m s), c_t (N s/m) and mu F_n (N). In and out: the spring force h (N on body i).
// Out: the tangential force f on body i (N): h - c_t t, at most mu F_n.
// The spring is first turned into the current tangent plane keeping its length, so a rolling
// contact does not build a normal component. At the slider limit the spring is set to the slip
// force itself (the dash-pot's part is not stored in it): a sliding contact then carries exactly
// mu F_n also where the normal slope, and with it c_t, changes, and unloading starts from the slip
// force. (Storing f + c_t t instead, as LAMMPS's gran/hooke/history does with its fixed c_t, makes
// F_t drop by the change of c_t times the sliding speed when a core contact unloads to the shell
// slope: 5 % of the tangential impulse of a 30 m/s glancing impact on the bottom.)
GSDEM_INLINE void tangential_step(double nx, double ny, double nz, double tx, double ty, double tz, double kt_dt,
                                  double ct, double f_max, double& hx, double& hy, double& hz, double& fx,
                                  double& fy, double& fz) {
  const double len0_sq = hx * hx + hy * hy + hz * hz;
  const double along_n = hx * nx + hy * ny + hz * nz;
  hx -= along_n * nx;
  hy -= along_n * ny;
  hz -= along_n * nz;
  // Back to the old length: sqrt(len0^2 / len1^2) = (1 - u)^(-1/2), u = along_n^2 / len0^2. In one
  // step the normal turns by ~ |v_t| dt / R (~1e-4 rad), so u ~ 1e-8 and the series 1 + u/2 + 3u^2/8
  // is exact to round-off without the square root on the kernel's critical path. A new contact
  // (h = 0) has u = 0.
  const double u = along_n * along_n / std::max(len0_sq, 1e-300);
  const double grow = u < 1e-4 ? 1 + u * (0.5 + 0.375 * u) : (u < 1 ? 1 / std::sqrt(std::max(1 - u, 1e-300)) : 1.0);
  hx = hx * grow - kt_dt * tx;
  hy = hy * grow - kt_dt * ty;
  hz = hz * grow - kt_dt * tz;
  fx = hx - ct * tx;
  fy = hy - ct * ty;
  fz = hz - ct * tz;
  const double f_sq = fx * fx + fy * fy + fz * fz;
  const bool slip = f_sq > f_max * f_max;
  const double scale = slip ? f_max / std::sqrt(std::max(f_sq, 1e-300)) : 1.0;
  fx *= scale;
  fy *= scale;
  fz *= scale;
  hx = slip ? fx : hx;
  hy = slip ? fy : hy;
  hz = slip ? fz : hz;
}

}  // namespace gsdem
