#include "contact/contact_damping.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace gsdem {

double clamped_contact_time(double zeta, double omega0) {
  const double beta = zeta * omega0;
  const double omega = omega0 * std::sqrt(1 - zeta * zeta);
  return (M_PI - std::atan2(2 * beta * omega, omega * omega - beta * beta)) / omega;
}

double restitution_from_zeta(double zeta) {
  return std::exp(-zeta * clamped_contact_time(zeta, 1.0));
}

double zeta_from_restitution(double restitution) {
  if (!(restitution > kMinRestitution && restitution <= 1))
    throw std::invalid_argument("restitution: must be in (" + std::to_string(kMinRestitution) +
                                ", 1], got " + std::to_string(restitution));
  if (restitution == 1) return 0;
  // e(zeta) falls monotonically from 1 at zeta = 0 to exp(-2) as zeta -> 1: bisect.
  double lo = 0, hi = 1 - 1e-12;
  for (int it = 0; it < 200 && hi - lo > 1e-15; ++it) {
    const double mid = 0.5 * (lo + hi);
    (restitution_from_zeta(mid) > restitution ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace gsdem
