// Spatial ordering of the particles.
#include <catch2/catch.hpp>

#include "step/spatial_sort.hpp"

using namespace gsdem;

TEST_CASE("particles come out in z-major cell order, ties in the old order", "[sort]") {
  Particles p;
  p.add(0, 0, 1e-3, 1e-3, 1, Eigen::Vector3d(0.001, 0, 0.030));
  p.add(1, 0, 1e-3, 1e-3, 1, Eigen::Vector3d(0.001, 0, 0.001));
  p.add(2, 0, 1e-3, 1e-3, 1, Eigen::Vector3d(0.012, 0, 0.001));
  p.add(3, 0, 1e-3, 1e-3, 1, Eigen::Vector3d(0.002, 0, 0.002));
  p.add(4, 0, 1e-3, 1e-3, 1, Eigen::Vector3d(-0.02, 0, 0.030));
  const auto order = spatial_order(p, 0.01);
  CHECK(order == std::vector<int>{1, 3, 2, 4, 0});
  p.permute(order);
  CHECK(p.id == std::vector<std::int64_t>{1, 3, 2, 4, 0});
  CHECK(p.pos[2] == 0.001);
  CHECK(p.initial_pos[3 * 3] == -0.02);
}

TEST_CASE("the cell order runs across the bed's longest side first, along its shortest last", "[sort]") {
  // A tall bed (the paper's flask): z, then y, then x, as the first test orders.
  Particles tall;
  for (int k = 0; k < 40; ++k) tall.add(k, 0, 1e-3, 1e-3, 1, Eigen::Vector3d(0.001 * (k % 5), 0.002 * (k % 3), 0.003 * k));
  CHECK(sort_axes(tall, 0.01) == std::array<int, 3>{2, 1, 0});
  // A wide, low bed, longer in x than in y: x, then y, then z.
  Particles wide;
  wide.add(0, 0, 1e-3, 1e-3, 1, Eigen::Vector3d(0.105, 0.001, 0.001));
  wide.add(1, 0, 1e-3, 1e-3, 1, Eigen::Vector3d(0.001, 0.015, 0.001));
  wide.add(2, 0, 1e-3, 1e-3, 1, Eigen::Vector3d(0.001, 0.001, 0.015));
  wide.add(3, 0, 1e-3, 1e-3, 1, Eigen::Vector3d(0.001, 0.001, 0.001));
  wide.add(4, 0, 1e-3, 1e-3, 1, Eigen::Vector3d(0.055, 0.035, 0.001));
  CHECK(sort_axes(wide, 0.01) == std::array<int, 3>{0, 1, 2});
  // Cells (x, y, z): 0 (10, 0, 0), 1 (0, 1, 0), 2 (0, 0, 1), 3 (0, 0, 0), 4 (5, 3, 0).
  CHECK(spatial_order(wide, 0.01) == std::vector<int>{3, 2, 1, 4, 0});
  // Longest in y: y, then x, then z.
  Particles deep;
  for (int k = 0; k < 10; ++k) deep.add(k, 0, 1e-3, 1e-3, 1, Eigen::Vector3d(0.001 * k, 0.01 * k, 0.0005 * k));
  CHECK(sort_axes(deep, 0.002) == std::array<int, 3>{1, 0, 2});
  CHECK(sort_axes(Particles{}, 0.01) == std::array<int, 3>{2, 1, 0});
}

TEST_CASE("a box's axes come in the same order: longest first, ties to z, then y", "[sort]") {
  CHECK(longest_first({0.05, 0.05, 0.17}) == std::array<int, 3>{2, 1, 0});  // the paper's flask
  CHECK(longest_first({1.6, 1.6, 0.17}) == std::array<int, 3>{1, 0, 2});    // a wide bed, square in x-y
  CHECK(longest_first({0.3, 0.2, 0.15}) == std::array<int, 3>{0, 1, 2});
  CHECK(longest_first({0.1, 0.1, 0.1}) == std::array<int, 3>{2, 1, 0});
}
