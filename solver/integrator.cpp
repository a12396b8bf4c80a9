#include "integrator.hpp"

#include <stdexcept>

namespace gsdem {

Scheme parse_scheme(const std::string& name) {
  if (name == "symplectic_euler") return Scheme::kSymplecticEuler;
  if (name == "velocity_verlet") return Scheme::kVelocityVerlet;
  throw std::invalid_argument("integrator: unknown scheme '" + name +
                              "' (known: symplectic_euler, velocity_verlet)");
}

std::string scheme_name(Scheme s) {
  return s == Scheme::kSymplecticEuler ? "symplectic_euler" : "velocity_verlet";
}

void Integrator::kick(Particles& p, double dt_s) const {
  const long n = static_cast<long>(p.size());
  const double gx = g_.x() * dt_s, gy = g_.y() * dt_s, gz = g_.z() * dt_s;
#pragma omp parallel for schedule(static)
  for (long i = 0; i < n; ++i) {
    const double a = p.inv_mass[i] * dt_s, b = p.inv_inertia[i] * dt_s;
    p.vel[3 * i] += a * p.force[3 * i] + gx;
    p.vel[3 * i + 1] += a * p.force[3 * i + 1] + gy;
    p.vel[3 * i + 2] += a * p.force[3 * i + 2] + gz;
    for (int k = 0; k < 3; ++k) p.omega[3 * i + k] += b * p.torque[3 * i + k];
  }
}

void Integrator::kick_drift(Particles& p, double dt_s) const {
  // Symplectic Euler in one pass (one parallel loop per step instead of two).
  const long n = static_cast<long>(p.size());
  const double gx = g_.x() * dt_s, gy = g_.y() * dt_s, gz = g_.z() * dt_s;
#pragma omp parallel for schedule(static)
  for (long i = 0; i < n; ++i) {
    const double a = p.inv_mass[i] * dt_s, b = p.inv_inertia[i] * dt_s;
    const double g[3] = {gx, gy, gz};
    for (int k = 0; k < 3; ++k) {
      p.vel[3 * i + k] += a * p.force[3 * i + k] + g[k];
      p.pos[3 * i + k] += p.vel[3 * i + k] * dt_s;
      p.omega[3 * i + k] += b * p.torque[3 * i + k];
    }
  }
}

void Integrator::drift(Particles& p, double dt_s) {
  const long n3 = static_cast<long>(p.pos.size());
#pragma omp parallel for schedule(static)
  for (long k = 0; k < n3; ++k) p.pos[k] += p.vel[k] * dt_s;
}

void Integrator::before_forces(Particles& p, double dt_s) const {
  if (scheme_ == Scheme::kVelocityVerlet) {
    kick(p, 0.5 * dt_s);
    drift(p, dt_s);
  }
}

void Integrator::after_forces(Particles& p, double dt_s) const {
  if (scheme_ == Scheme::kVelocityVerlet) {
    kick(p, 0.5 * dt_s);
  } else {
    kick_drift(p, dt_s);
  }
}

}  // namespace gsdem
