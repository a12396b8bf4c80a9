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
