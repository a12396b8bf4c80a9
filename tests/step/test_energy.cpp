// Undamped, frictionless elastic collisions conserve energy: kinetic + gravitational + the elastic
// energy stored in the contacts (the integral of the HCSS force), over 10^5 steps of bouncing
// between the elements, the bottom and the cylinder.
#include <catch2/catch.hpp>
#include <cmath>

#include "contact/contact_table.hpp"
#include "step/simulation.hpp"
#include "support.hpp"

using namespace gsdem;
using V = Eigen::Vector3d;

namespace {
double total_energy(const Simulation& sim, double g) {
  const Particles& p = sim.particles();
  const ContactTable& t = sim.contact_table();
  const Flask& f = sim.scene().flask;
  double e = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    e += 0.5 * p.mass[i] * p.v(i).squaredNorm() + 0.5 / p.inv_inertia[i] * p.w(i).squaredNorm() + p.mass[i] * g * p.x(i).z();
    const double R = p.radius[i];
    e += hcss_energy(t.wall[p.cls[i]].hcss, R - p.x(i).z());
    e += hcss_energy(t.wall[p.cls[i]].hcss, R - (f.radius_m - std::hypot(p.x(i).x(), p.x(i).y())));
    for (std::size_t j = i + 1; j < p.size(); ++j)
      e += hcss_energy(t.between(p.cls[i], p.cls[j]).hcss, R + p.radius[j] - (p.x(i) - p.x(j)).norm());
  }
  return e;
}

double max_relative_drift(const std::string& scheme, double fraction, long steps) {
  const Scene s = test::scene_from(test::base_scene("hcss, gravity",
      "time_step: {integrator: " + scheme + ", fraction_of_contact_time: " + std::to_string(fraction) + "}\n"));
  Particles p;
  // Mixed sizes, thrown at each other and at the walls.
  test::place(p, s, 2, V(0.0, 0.0, 0.004), V(0.3, 0.1, 0.0));
  test::place(p, s, 3, V(0.01, 0.0, 0.01), V(-0.4, 0.0, -0.2));
  test::place(p, s, 1, V(-0.01, 0.005, 0.02), V(0.2, -0.3, 0.0));
  test::place(p, s, 0, V(0.0, -0.012, 0.03), V(0.0, 0.5, 0.1));
  Simulation sim(s, p);
  const double g = s.gravity_m_per_s2;
  const double e0 = total_energy(sim, g);
  double worst = 0;
  long touching = 0;
  for (long k = 0; k < steps; ++k) {
    sim.step();
    if (k % 10 == 0) worst = std::max(worst, std::abs(total_energy(sim, g) - e0) / e0);
    for (double f : sim.particles().force) touching += f != 0;
  }
  REQUIRE(touching > 1000);  // the elements did collide, many times
  return worst;
}
}  // namespace

TEST_CASE("elastic collisions conserve energy to 1e-4 over 10^5 steps (velocity Verlet)", "[energy]") {
  const double drift = max_relative_drift("velocity_verlet", 0.02, 100000);
  INFO("max relative energy error " << drift);
  CHECK(drift < 1e-4);
}

TEST_CASE("symplectic Euler: bounded energy error, first order in dt", "[energy]") {
  // Its error does not grow over the run, and halves when dt halves (bench/ records the cost).
  const double coarse = max_relative_drift("symplectic_euler", 0.02, 50000);
  const double fine = max_relative_drift("symplectic_euler", 0.01, 100000);
  INFO("coarse " << coarse << ", fine " << fine);
  CHECK(fine < 1e-2);
  CHECK(fine / coarse == Approx(0.5).margin(0.15));
}
