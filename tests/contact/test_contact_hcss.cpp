// Hard-Core/Soft-Shell normal elasticity, body by body: each element's shell compresses under the
// contact force until it is flat, then its core; a pair's overlap is the sum of the two.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

#include "contact/contact_hcss.hpp"
#include "scene/sand_presets.hpp"

using namespace gsdem;

namespace {
// The definition, one body at a time: its compression under force F.
double body_compression(const HcssBody& b, double F) {
  const double flat_N = b.k_shell * b.shell_m;
  return F <= flat_N ? F / b.k_shell : b.shell_m + (F - flat_N) / b.k_core;
}

HcssBody body_of(const ElementClass& c) { return {c.shell_stiffness_N_per_m, c.core_stiffness_N_per_m, c.shell_m}; }

// Row `row` of the paper's element table for `sand` with `elements` elements.
HcssBody paper_body(const char* sand, int elements, int row) { return body_of(paper_table(sand, elements)->at(row)); }

// The pair law against the definition: at 60 forces from 0 to 3x the second flattening force, the
// overlap delta_i(F) + delta_j(F) gives back F to round-off.
void check_inverse_of_the_bodies(const HcssBody& i, const HcssBody& j) {
  const HcssPair p = hcss_pair(i, j);
  const double F_top = 3 * std::max(i.k_shell * i.shell_m, j.k_shell * j.shell_m);
  for (int k = 1; k <= 60; ++k) {
    const double F = F_top * k / 60;
    const double delta = body_compression(i, F) + body_compression(j, F);
    INFO("F = " << F << " N, delta = " << delta << " m");
    CHECK(std::abs(hcss_force(p, delta) - F) <= 1e-12 * F);
  }
}
}  // namespace

TEST_CASE("series combination of two springs", "[hcss]") {
  CHECK(series_stiffness(51075, 51075) == Approx(25537.5));
  CHECK(series_stiffness(72227, 42931) == Approx(72227.0 * 42931 / (72227.0 + 42931)));
  CHECK(series_stiffness(1e5, 2e5) < 1e5);  // two springs in a row are softer than either
}

TEST_CASE("equal elements: two slopes, switching at t_i + t_j, as the classic law", "[hcss]") {
  const HcssBody b{51075, 255374, 2.83e-4};  // #650 Table 2, 5.07 mm
  const HcssPair p = hcss_pair(b, b);
  CHECK(p.first_flat_m == 2 * 2.83e-4);
  CHECK(p.both_flat_m == p.first_flat_m);
  CHECK(p.k_shell == series_stiffness(51075, 51075));
  CHECK(p.k_core == series_stiffness(255374, 255374));
  // Bit for bit the law k_s delta + (k_c - k_s) (delta - t_ij)+.
  for (double delta : {0.0, 1e-4, 5.66e-4, 6e-4, 9e-4, 2e-3})
    CHECK(hcss_force(p, delta) == p.k_shell * delta + (p.k_core - p.k_shell) * std::max(delta - 5.66e-4, 0.0));
  check_inverse_of_the_bodies(b, b);
}

TEST_CASE("10.1 mm against 3.58 mm (#650): the small shell is flat at 8.6 N, three slopes", "[hcss]") {
  const HcssBody big = paper_body("650", 942, 0), small = paper_body("650", 942, 3);
  const HcssPair p = hcss_pair(big, small);
  // The small element's shell flattens first, at k_s t = 42931 N/m x 0.2 mm = 8.59 N.
  CHECK(hcss_force(p, p.first_flat_m) == Approx(42931 * 2.00e-4).epsilon(1e-12));
  CHECK(hcss_force(p, p.both_flat_m) == Approx(72227 * 5.67e-4).epsilon(1e-12));
  CHECK(p.first_flat_m < 5.67e-4 + 2.00e-4);  // before the old switch at t_i + t_j
  CHECK(p.k_mixed == Approx(series_stiffness(214656, 72227)));
  // Between 8.6 N and 41 N the pair is the small core in series with the big shell: 2.0x the old
  // law's k_s there (both shells in series), which is what the old law got wrong.
  CHECK(p.k_mixed / p.k_shell == Approx(2.0).epsilon(0.02));
  check_inverse_of_the_bodies(big, small);
  check_inverse_of_the_bodies(small, big);
  CHECK(hcss_force(hcss_pair(small, big), 7e-4) == hcss_force(p, 7e-4));  // order does not matter
}

TEST_CASE("12.1 mm against 3.04 mm (silica): the force-overlap curve of the two bodies", "[hcss]") {
  const HcssBody big = paper_body("silica", 1017, 0), small = paper_body("silica", 1017, 4);
  check_inverse_of_the_bodies(big, small);
  const HcssPair p = hcss_pair(big, small);
  // Slopes in the order they come: soft, stiffer, stiffest; the law is continuous at both changes.
  CHECK(p.k_shell < p.k_mixed);
  CHECK(p.k_mixed < p.k_core);
  for (double d : {p.first_flat_m, p.both_flat_m}) {
    const double eps = 1e-12;
    CHECK(hcss_force(p, d + eps) - hcss_force(p, d - eps) == Approx(0).margin(1e-6));
    CHECK(hcss_slope(p, d - 1e-7) < hcss_slope(p, d + 1e-7));
  }
}

TEST_CASE("a wall is rigid: the element's own shell, then its own core", "[hcss]") {
  const HcssBody b{42931, 214656, 2.00e-4};
  const HcssPair w = hcss_wall(b);
  CHECK(hcss_force(w, 1e-4) == Approx(42931 * 1e-4));
  CHECK(hcss_force(w, 3e-4) == Approx(42931 * 2e-4 + 214656 * 1e-4));
  check_inverse_of_the_bodies(b, HcssBody{1e300, 1e300, 0});  // against an infinitely stiff body
}

TEST_CASE("energy is the integral of the force; slope and dash-pot pick the range", "[hcss]") {
  const HcssPair p = hcss_pair(paper_body("650", 942, 0), paper_body("650", 942, 3));
  // Trapezoid rule on each linear piece is exact: integrate on a grid through both breakpoints.
  const double top = 2 * p.both_flat_m;
  double e = 0, prev = 0;
  for (double d : {p.first_flat_m, p.both_flat_m, top}) {
    e += 0.5 * (hcss_force(p, prev) + hcss_force(p, d)) * (d - prev);
    prev = d;
  }
  CHECK(hcss_energy(p, top) == Approx(e).epsilon(1e-12));
  CHECK(hcss_energy(p, -1e-4) == 0);
  CHECK(hcss_by_slope(p, 0.5 * p.first_flat_m, 1, 2, 3) == 1);
  CHECK(hcss_by_slope(p, 0.5 * (p.first_flat_m + p.both_flat_m), 1, 2, 3) == 2);
  CHECK(hcss_by_slope(p, 1.5 * p.both_flat_m, 1, 2, 3) == 3);
  CHECK(hcss_slope(p, 1.1 * p.first_flat_m) == p.k_mixed);
}

TEST_CASE("omega^2 of the slope in use: k / m_eff on each slope, zero at a gap", "[hcss]") {
  const HcssPair p = hcss_pair(paper_body("650", 942, 0), paper_body("650", 942, 3));
  REQUIRE(p.first_flat_m < p.both_flat_m);
  const double inv_m = 1 / 2e-4;  // 1 / kg
  const auto omega2 = [&](double delta) {
    return hcss_omega2(p.k_shell, p.k_mixed, p.k_core, p.first_flat_m, p.both_flat_m, inv_m, delta);
  };
  CHECK(omega2(-1e-6) == 0);
  CHECK(omega2(0) == 0);
  CHECK(omega2(0.5 * p.first_flat_m) == Approx(p.k_shell * inv_m).epsilon(1e-15));
  CHECK(omega2(0.5 * (p.first_flat_m + p.both_flat_m)) == Approx(p.k_mixed * inv_m).epsilon(1e-15));
  CHECK(omega2(2 * p.both_flat_m) == Approx(p.k_core * inv_m).epsilon(1e-15));
}
