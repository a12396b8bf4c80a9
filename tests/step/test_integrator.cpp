// Time integration against the closed form of free fall.
#include <catch2/catch.hpp>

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
    euler.after_forces(p, dt, 0, 1);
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
    verlet.after_forces(p, dt, 0, 1);  // the force stays constant
  }
  CHECK(p.pos[2] == Approx(1.0 - 0.5 * 10 * 1.0).epsilon(1e-12));
  CHECK(p.pos[0] == Approx(0.5 * 3.0 * 1.0).epsilon(1e-12));
  CHECK(p.vel[0] == Approx(3.0).epsilon(1e-12));
}

TEST_CASE("the spin follows the torque: w += T / I dt", "[integrator]") {
  Particles p = one_particle();
  p.torque[1] = 4e-9;
  const Integrator euler(Scheme::kSymplecticEuler, Eigen::Vector3d::Zero());
  euler.after_forces(p, 1e-3, 0, 1);
  CHECK(p.omega[1] == Approx(4e-9 / (0.4 * 2e-3 * 1e-6) * 1e-3));
}

TEST_CASE("only the given share of particles is integrated", "[integrator]") {
  Particles p = one_particle();
  p.add(1, 0, 1e-3, 0.9e-3, 2e-3, Eigen::Vector3d(0, 0, 1.0));
  const Integrator euler(Scheme::kSymplecticEuler, Eigen::Vector3d(0, 0, -10));
  euler.after_forces(p, 1e-3, 1, 2);
  CHECK(p.vel[2] == 0);
  CHECK(p.vel[5] == Approx(-1e-2));
  CHECK_THROWS_WITH(parse_scheme("rk4"), Catch::Contains("symplectic_euler, velocity_verlet"));
}
