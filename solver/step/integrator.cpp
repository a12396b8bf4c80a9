#include "step/integrator.hpp"

namespace gsdem {

void Integrator::kick(Particles& p, double dt_s, int begin, int end) const {
  const double g[3] = {g_.x() * dt_s, g_.y() * dt_s, g_.z() * dt_s};
  for (int i = begin; i < end; ++i) {
    const double a = p.inv_mass[i] * dt_s, b = p.inv_inertia[i] * dt_s;
    for (int k = 0; k < 3; ++k) {
      p.vel[3 * i + k] += a * p.force[3 * i + k] + g[k];
      p.omega[3 * i + k] += b * p.torque[3 * i + k];
    }
  }
}

void Integrator::drift(Particles& p, double dt_s, int begin, int end) {
  for (int k = 3 * begin; k < 3 * end; ++k) p.pos[k] += p.vel[k] * dt_s;
}

void Integrator::before_forces(Particles& p, double dt_s, int begin, int end) const {
  if (scheme_ == Scheme::kVelocityVerlet) {
    kick(p, 0.5 * dt_s, begin, end);
    drift(p, dt_s, begin, end);
  }
}

void Integrator::after_forces(Particles& p, double dt_s, double previous_dt_s, int begin, int end) const {
  if (scheme_ == Scheme::kVelocityVerlet) {
    kick(p, 0.5 * dt_s, begin, end);
  } else {
    // Two passes over the thread's own share, which is still in its cache for the second.
    kick(p, 0.5 * (previous_dt_s + dt_s), begin, end);
    drift(p, dt_s, begin, end);
  }
}

}  // namespace gsdem
