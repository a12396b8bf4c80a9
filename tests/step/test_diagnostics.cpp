// Bed quantities: solid volume, void fraction, kinetic energy, layers.
#include <catch2/catch.hpp>

#include "step/diagnostics.hpp"

using namespace gsdem;

TEST_CASE("void fraction of known spheres in the flask", "[diagnostics]") {
  Particles p;
  const double r = 5e-3;
  for (int k = 0; k < 10; ++k) p.add(k, 0, r, 0.9 * r, 1e-3, Eigen::Vector3d(0, 0, r + 2 * r * k));
  const Flask f;
  CHECK(solid_volume_m3(p) == Approx(10 * 4.0 / 3.0 * M_PI * r * r * r));
  CHECK(bed_top_m(p) == Approx(20 * r));
  const double h = 0.1;
  CHECK(void_fraction(p, f, h) == Approx(1 - solid_volume_m3(p) / (M_PI * 0.025 * 0.025 * h)));
}

TEST_CASE("mean surface: the mean of a sphere's cap over the flask's cross-section", "[diagnostics]") {
  // The mean of sqrt(R^2 - r^2) over a disc of radius R is 2R/3; where no element lies above a
  // point the probe reads the bottom (0).
  const double r = 5e-3, z = 0.04;
  Particles p;
  p.add(0, 0, r, 0.9 * r, 1e-3, Eigen::Vector3d(0, 0, z));
  Flask tight;
  tight.radius_m = r;
  CHECK(bed_surface_m(p, tight, r / 200) == Approx(z + 2 * r / 3).epsilon(1e-4));
  CHECK(bed_surface_m(p, tight, surface_probe_spacing_m(p)) == Approx(z + 2 * r / 3).epsilon(0.02));
  Flask wide;
  wide.radius_m = 2 * r;  // the sphere covers a quarter of the cross-section
  CHECK(bed_surface_m(p, wide, r / 200) == Approx((z + 2 * r / 3) / 4).epsilon(1e-3));
  CHECK(bed_top_m(p) == Approx(z + r));
}

TEST_CASE("mean surface: a flask of square metres is probed more coarsely, at most 10^7 points", "[diagnostics]") {
  Flask paper;  // phi 50 mm: probed at the spacing asked for
  paper.radius_m = 0.025;
  CHECK(probe_grid_spacing_m(paper, 0.3e-3) == 0.3e-3);
  Flask wide = paper;  // 30 m (a slip of units): 10^7 points over its 60 m square
  wide.radius_m = 30;
  const double h = probe_grid_spacing_m(wide, 0.3e-3);
  CHECK(h == Approx(std::sqrt(60.0 * 60.0 / 1e7)));
  CHECK(std::pow(60 / h, 2) == Approx(1e7));
}

TEST_CASE("mean surface: a flat layer reads its mean, not one element standing proud", "[diagnostics]") {
  // A square layer of touching spheres (spacing 2R) covering the flask reads the cap average of the
  // square cell: (pi/4)(z + 2R/3) + (1 - pi/4) 0; one more sphere on top lifts the highest point by
  // 2R but the mean by the area it covers only.
  const double r = 1e-3, z = r;
  Flask f;
  f.radius_m = 0.02;
  Particles p;
  int id = 0;
  for (int i = -12; i < 12; ++i)
    for (int j = -12; j < 12; ++j) p.add(id++, 0, r, 0.9 * r, 1e-6, Eigen::Vector3d((2 * i + 1) * r, (2 * j + 1) * r, z));
  const double layer = bed_surface_m(p, f, r / 40);
  CHECK(layer == Approx(M_PI / 4 * (z + 2 * r / 3)).epsilon(0.01));
  p.add(id++, 0, r, 0.9 * r, 1e-6, Eigen::Vector3d(r, r, z + 2 * r));
  CHECK(bed_top_m(p) == Approx(z + 3 * r));
  const double with_one_more = bed_surface_m(p, f, r / 40);
  CHECK(with_one_more > layer);
  CHECK(with_one_more - layer < 4 * r * r / (M_PI * f.radius_m * f.radius_m) * 3 * r);
}

TEST_CASE("kinetic energy counts translation and rotation", "[diagnostics]") {
  Particles p;
  p.add(0, 0, 1e-3, 0.9e-3, 2.0, Eigen::Vector3d::Zero());
  p.v(0) = Eigen::Vector3d(1, 0, 0);
  p.w(0) = Eigen::Vector3d(0, 0, 100);
  CHECK(kinetic_energy_J(p) == Approx(0.5 * 2.0 * 1 + 0.5 * 0.4 * 2.0 * 1e-6 * 1e4));
}

TEST_CASE("layers: equal counts from the bottom up", "[diagnostics]") {
  Particles p;
  for (int k = 0; k < 23; ++k) p.add(k, 0, 1e-3, 0.9e-3, 1.0, Eigen::Vector3d(0, 0, 0.1 - 0.004 * k));
  assign_layers(p, 5);
  std::vector<int> count(5, 0);
  for (int l : p.layer) ++count.at(l);
  for (int c : count) CHECK(std::abs(c - 23.0 / 5) < 1);
  CHECK(p.layer[22] == 0);  // the lowest
  CHECK(p.layer[0] == 4);   // the highest
}
