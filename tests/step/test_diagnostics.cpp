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
