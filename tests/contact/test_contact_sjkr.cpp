// The simplified JKR cohesion (LIGGGHTS's `cohesion sjkr`): F = k A, the energy density k times the
// area of the circle in which the two spheres intersect, nothing across a gap.
#include <catch2/catch.hpp>

#include <cmath>

#include "contact/contact_law.hpp"
#include "contact/contact_sjkr.hpp"
#include "support.hpp"

using namespace gsdem;
using V = Eigen::Vector3d;

namespace {
// The intersection circle of two spheres by elementary geometry: the circle's plane lies at x from
// the centre of i, x = (d^2 + r_i^2 - r_j^2) / (2 d), and its radius is sqrt(r_i^2 - x^2).
double circle_radius2(double d, double r_i, double r_j) {
  const double x = (d * d + r_i * r_i - r_j * r_j) / (2 * d);
  return r_i * r_i - x * x;
}
// LIGGGHTS's contact area of the same two spheres (cohesion_model_sjkr.h), written as it gives it:
// A = -pi/4 (d - r_i - r_j)(d + r_i - r_j)(d - r_i + r_j)(d + r_i + r_j) / d^2.
double liggghts_area(double d, double r_i, double r_j) {
  return -M_PI / 4 * ((d - r_i - r_j) * (d + r_i - r_j) * (d - r_i + r_j) * (d + r_i + r_j)) / (d * d);
}
}  // namespace

TEST_CASE("sjkr: the contact area is the spheres' intersection circle, LIGGGHTS's area", "[cohesion]") {
  for (double r_i : {1.79e-3, 5.07e-3})
    for (double r_j : {1.79e-3, 3.2e-3, 5.07e-3})
      for (double delta : {1e-7, 2e-5, 1.5e-4, 6e-4}) {
        const double d = r_i + r_j - delta;
        INFO("r_i " << r_i << " r_j " << r_j << " delta " << delta);
        CHECK(sjkr_contact_radius2(delta, r_i, r_j) == Approx(circle_radius2(d, r_i, r_j)).epsilon(1e-9));
        CHECK(sjkr_pull(3e5, delta, r_i, r_j) == Approx(3e5 * liggghts_area(d, r_i, r_j)).epsilon(1e-9));
      }
  // Small overlaps: a^2 = 2 R_eff delta to first order.
  const double r = 2.5e-3;
  CHECK(sjkr_contact_radius2(1e-8, r, r) == Approx(2 * (r / 2) * 1e-8).epsilon(1e-5));
}

TEST_CASE("sjkr: against a flat wall the circle is delta (2 r - delta); no pull across a gap", "[cohesion]") {
  const double r = 2.5e-3, delta = 1e-4;
  CHECK(sjkr_contact_radius2(delta, r, 0) == Approx(r * r - (r - delta) * (r - delta)).epsilon(1e-12));
  // The wall is the limit of a sphere growing without end (here r_j = 1 km: r_i / r_j = 2.5e-6).
  CHECK(sjkr_contact_radius2(delta, r, 1e3) == Approx(sjkr_contact_radius2(delta, r, 0)).epsilon(1e-5));
  CHECK(sjkr_pull(3e5, 0.0, r, r) == 0);
  CHECK(sjkr_pull(3e5, -1e-6, r, r) == 0);
  CHECK(sjkr_pull(3e5, -1e-6, r, 0) == 0);
}

TEST_CASE("sjkr in the contact law: F = k_s delta - k pi a^2 along the normal, pairs and walls", "[cohesion]") {
  const double k = 2.0e5;
  const test::ContactSetup s("hcss, cohesion",
                             "{cohesion_law: sjkr, cohesion_energy_density_J_per_m3: " + std::to_string(k) + "}");
  REQUIRE(s.scene.effects == (kHcss | kCohesion | kSjkr));
  constexpr unsigned E = kHcss | kCohesion | kSjkr;
  const PairParams& p = s.pair();
  CHECK(p.cohesion.strength == k);
  CHECK(p.range_m == 0);  // the neighbour list reaches no further than touching
  CHECK(s.table.wall[2].range_m == 0);
  const double R = 5.07e-3 / 2, delta = 0.5 * p.hcss.first_flat_m;
  const BodyMotion still{V::Zero(), V::Zero()};
  const ContactResult pair = evaluate_contact<E>(p, ContactGeometry{V(1, 0, 0), delta, R, R}, still, still, 1e-6, nullptr);
  // Two equal spheres: a^2 = delta (4 R - delta) / 4.
  CHECK(pair.force_i.x() == Approx(p.hcss.k_shell * delta - k * M_PI * delta * (4 * R - delta) / 4).epsilon(1e-12));
  CHECK(pair.normal_force == Approx(p.hcss.k_shell * delta));
  // A wall pulls only where the bentonite sticks to it (walls.cohesion), with the flat wall's circle.
  const ContactGeometry on_wall{V(0, 0, 1), delta, R, 0};
  const PairParams& dry = s.table.wall[2];
  CHECK(evaluate_contact<E>(dry, on_wall, still, still, 1e-6, nullptr).force_i.z() ==
        Approx(dry.hcss.k_shell * delta).epsilon(1e-12));
  const Scene sticky = test::scene_from(test::base_scene(
      "hcss, cohesion", "material: {cohesion_law: sjkr, cohesion_energy_density_J_per_m3: 2.0e5}\nwalls: {cohesion: true}\n"));
  const ContactTable t = build_contact_table(sticky.classes, sticky.material, sticky.wall_material, sticky.effects);
  const PairParams& wet = t.wall[2];
  CHECK(evaluate_contact<E>(wet, on_wall, still, still, 1e-6, nullptr).force_i.z() ==
        Approx(wet.hcss.k_shell * delta - k * M_PI * delta * (2 * R - delta)).epsilon(1e-12));
  const ContactResult gap = evaluate_contact<E>(p, ContactGeometry{V(1, 0, 0), -1e-6, R, R}, still, still, 1e-6, nullptr);
  CHECK(gap.force_i.norm() == 0);
}
