// Time integration against the closed form of free fall, and an oscillator's energy under a varying step.
#include <catch2/catch.hpp>

#include <cmath>

#include "step/integrator.hpp"

using namespace gsdem;

namespace {
Particles one_particle() {
  Particles p;
  p.add(0, 0, 1e-3, 0.9e-3, 2e-3, Eigen::Vector3d(0, 0, 1.0));
  return p;
}
}  // namespace

TEST_CASE("symplectic Euler: v = v0 + a dt, then r = r0 + v dt (eq. 2-3)", "[integrator]") {
  Particles p = one_particle();
  const Integrator euler(Scheme::kSymplecticEuler, Eigen::Vector3d(0, 0, -10));
  const double dt = 1e-3;
  const int n = 1000;
  for (int k = 0; k < n; ++k) {
    euler.before_forces(p, dt, 0, 1);
    euler.after_forces(p, dt, dt, 0, 1);
  }
  // Closed form of the recursion: z_n = z_0 - g dt^2 n (n + 1) / 2, one half step ahead of exact.
  CHECK(p.pos[2] == Approx(1.0 - 10 * dt * dt * n * (n + 1) / 2.0).epsilon(1e-12));
  CHECK(p.vel[2] == Approx(-10.0 * n * dt).epsilon(1e-12));
}

TEST_CASE("velocity Verlet is exact for a constant force", "[integrator]") {
  Particles p = one_particle();
  p.force[0] = 2e-3 * 3.0;  // a = 3 m/s^2 along x from the force
  const Integrator verlet(Scheme::kVelocityVerlet, Eigen::Vector3d(0, 0, -10));
  const double dt = 1e-3;
  for (int k = 0; k < 1000; ++k) {
    verlet.before_forces(p, dt, 0, 1);
    verlet.after_forces(p, dt, dt, 0, 1);  // the force stays constant
  }
  CHECK(p.pos[2] == Approx(1.0 - 0.5 * 10 * 1.0).epsilon(1e-12));
  CHECK(p.pos[0] == Approx(0.5 * 3.0 * 1.0).epsilon(1e-12));
  CHECK(p.vel[0] == Approx(3.0).epsilon(1e-12));
}

TEST_CASE("the spin follows the torque: w += T / I dt", "[integrator]") {
  Particles p = one_particle();
  p.torque[1] = 4e-9;
  const Integrator euler(Scheme::kSymplecticEuler, Eigen::Vector3d::Zero());
  euler.after_forces(p, 1e-3, 1e-3, 0, 1);
  CHECK(p.omega[1] == Approx(4e-9 / (0.4 * 2e-3 * 1e-6) * 1e-3));
}

TEST_CASE("only the given share of particles is integrated", "[integrator]") {
  Particles p = one_particle();
  p.add(1, 0, 1e-3, 0.9e-3, 2e-3, Eigen::Vector3d(0, 0, 1.0));
  const Integrator euler(Scheme::kSymplecticEuler, Eigen::Vector3d(0, 0, -10));
  euler.after_forces(p, 1e-3, 1e-3, 1, 2);
  CHECK(p.vel[2] == 0);
  CHECK(p.vel[5] == Approx(-1e-2));
}

TEST_CASE("symplectic Euler with a step that changes with the state keeps an oscillator's energy",
          "[integrator]") {
  // A spring of k = m (omega = 1 rad/s), the step a third as long where |x| > 0.5 m, as the
  // adaptive step shortens on a stiffer slope. The leapfrog's velocity sits half a step off the
  // position, so each kick spans half of the previous step and half of this one: the energy stays
  // at its start to 1e-3 over ten periods (kicking by this step alone gains 70 % in them).
  Particles p = one_particle();
  p.pos[2] = 1.0;
  const double m = p.mass[0], h = 0.05;
  const Integrator euler(Scheme::kSymplecticEuler, Eigen::Vector3d::Zero());
  double dt = h, previous = h, t = 0;
  while (t < 10 * 2 * M_PI) {
    p.force[2] = -m * p.pos[2];
    euler.after_forces(p, dt, previous, 0, 1);
    previous = dt;
    t += dt;
    dt = std::abs(p.pos[2]) > 0.5 ? h / 3 : h;
  }
  const double energy = 0.5 * p.vel[2] * p.vel[2] + 0.5 * p.pos[2] * p.pos[2];  // per kg
  CHECK(energy == Approx(0.5).epsilon(1e-3));
}
