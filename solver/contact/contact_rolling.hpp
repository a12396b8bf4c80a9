// Rolling resistance, constant directional torque (Zhou et al., Physica A 269 (1999) 536, model A
// in Ai et al., Powder Technology 206 (2011) 269): M_r = -mu_r R_eff F_n w_r / |w_r|.
#pragma once
#include <algorithm>
#include <cmath>

#include "contact/inline.hpp"

namespace gsdem {

// Torque m on body i (N m) from the relative rolling velocity w_r = w_i - w_j (rad/s), on plain
// doubles for the SIMD lanes and the wall contacts alike. Below a tiny |w_r| the direction is
// undefined and the torque is left out, which keeps a resting contact from chattering.
GSDEM_INLINE void rolling_torque(double mu_r_times_radius_m, double normal_force, double wx, double wy, double wz,
                                 double& mx, double& my, double& mz) {
  const double w = std::sqrt(wx * wx + wy * wy + wz * wz);
  const double c = w < 1e-9 ? 0.0 : -mu_r_times_radius_m * normal_force / std::max(w, 1e-9);
  mx = c * wx;
  my = c * wy;
  mz = c * wz;
}

}  // namespace gsdem
