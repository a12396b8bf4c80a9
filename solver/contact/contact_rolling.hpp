// Rolling resistance, constant directional torque (Zhou et al., Physica A 269 (1999) 536, model A
// in Ai et al., Powder Technology 206 (2011) 269): M_r = -mu_r R_eff F_n w_r / |w_r|.
#pragma once
#include <Eigen/Core>

namespace gsdem {

// Torque on body i (N m) from the relative rolling velocity w_r = w_i - w_j (rad/s).
// Below a tiny |w_r| the direction is undefined and the torque is left out, which keeps a resting
// contact from chattering.
inline Eigen::Vector3d rolling_torque(double mu_r_times_radius_m, double normal_force,
                                      const Eigen::Vector3d& w_r) {
  const double w = w_r.norm();
  if (w < 1e-9) return Eigen::Vector3d::Zero();
  return (-mu_r_times_radius_m * normal_force / w) * w_r;
}

}  // namespace gsdem
