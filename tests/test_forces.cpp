// The kernel selection and the contact count.
#include <catch2/catch.hpp>

#include "forces.hpp"
#include "support.hpp"

using namespace gsdem;

TEST_CASE("each set of effects gets its own compiled kernel; others are ignored", "[forces]") {
  CHECK(select_force_kernel(kHcss) != select_force_kernel(kHcss | kFriction));
  CHECK(select_force_kernel(kHcss | kFriction) != select_force_kernel(kHcss | kFriction | kCohesion));
  CHECK(select_force_kernel(kHcss) == select_force_kernel(kHcss | kGravity));  // gravity is not a contact effect
}

TEST_CASE("coordination counts touching pairs only", "[forces]") {
  const Scene s = test::scene_from(test::base_scene("hcss"));
  Particles p;
  const double R = s.classes[2].diameter_m / 2;
  test::place(p, s, 2, Eigen::Vector3d(0, 0, 0.05));
  test::place(p, s, 2, Eigen::Vector3d(2 * R - 1e-5, 0, 0.05));  // touching
  test::place(p, s, 2, Eigen::Vector3d(0, 2 * R + 1e-4, 0.05));  // within the skin, not touching
  NeighbourList l(0.5e-3, 0, 0);
  l.build(p);
  std::vector<int> c;
  CHECK(count_contacts(p, l, c) == 1);
  CHECK(c == std::vector<int>{1, 1, 0});
  CHECK(l.size() == 2);  // pairs 0-1 and 0-2; 1 and 2 are too far apart
}
