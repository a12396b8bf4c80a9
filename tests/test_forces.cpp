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

TEST_CASE("threads get contiguous shares of equal work, counted in list entries", "[forces]") {
  // A column of 400 elements, 2 mm apart, loosely at the bottom and in contact at the top half:
  // the top particles own more pairs, so equal work is not equal counts.
  const Scene s = test::scene_from(test::base_scene("hcss"));
  Particles p;
  const double R = s.classes[3].diameter_m / 2;
  for (int k = 0; k < 400; ++k) {
    const double z = k < 200 ? 0.01 + k * 4 * R : 0.01 + 200 * 4 * R + (k - 200) * 1.5 * R;
    test::place(p, s, 3, Eigen::Vector3d(0, 0, z));
  }
  NeighbourList l(0.5e-3, 0, 0);
  l.build(p);
  std::vector<ThreadShare> shares;
  for (int threads : {1, 2, 3}) {
    split_by_cost(l, 400, threads, shares);
    REQUIRE(static_cast<int>(shares.size()) == threads);
    CHECK(shares.front().begin == 0);
    CHECK(shares.back().end == 400);
    const double total = 400 + static_cast<double>(l.size());
    for (int t = 0; t < threads; ++t) {
      if (t > 0) CHECK(shares[t].begin == shares[t - 1].end);
      double cost = 0;
      for (int i = shares[t].begin; i < shares[t].end; ++i) cost += 1 + l.end(i) - l.begin(i);
      CHECK(std::abs(cost - total / threads) <= 3);  // within one particle's cost (1 + 2 entries)
      CHECK(shares[t].spill_end == shares[t].end);
      CHECK(shares[t].spill_force.size() == 3 * 400);
    }
  }
  split_by_cost(l, 400, 2, shares);
  CHECK(shares[0].end > 200);  // the loose bottom half is cheaper than the packed top half
}
