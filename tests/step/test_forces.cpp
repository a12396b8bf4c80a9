// The kernel selection and the contact count.
#include <catch2/catch.hpp>

#include "step/forces.hpp"
#include "support.hpp"

using namespace gsdem;

TEST_CASE("each set of effects gets its own compiled kernel; others are ignored", "[forces]") {
  CHECK(select_force_kernel(kHcss) != select_force_kernel(kHcss | kFriction));
  CHECK(select_force_kernel(kHcss | kFriction) != select_force_kernel(kHcss | kFriction | kCohesion));
  CHECK(select_force_kernel(kHcss) == select_force_kernel(kHcss | kGravity));  // gravity is not a contact effect
  // Each cohesion law its own kernel.
  CHECK(select_force_kernel(kHcss | kCohesion | kSjkr) != select_force_kernel(kHcss | kCohesion));
  CHECK_THROWS(select_force_kernel(kHcss | kSjkr));
}

TEST_CASE("contact_stats counts touching pairs only and measures the deepest overlaps", "[forces]") {
  const Scene s = test::scene_from(test::base_scene("hcss"));
  Particles p;
  const double R = s.classes[2].diameter_m / 2;
  test::place(p, s, 2, Eigen::Vector3d(0, 0, 0.05));
  test::place(p, s, 2, Eigen::Vector3d(2 * R - 1e-5, 0, 0.05));  // touching
  test::place(p, s, 2, Eigen::Vector3d(0, 2 * R + 1e-4, 0.05));  // within the skin, not touching
  NeighbourList l(0.5e-3, 0, 0);
  l.build(p);
  std::vector<int> c;
  const ContactStats st = contact_stats(p, l, c);
  CHECK(st.contacts == 1);
  CHECK(c == std::vector<int>{1, 1, 0});
  // The touching pair overlaps by 1e-5 m of its two shells (R - r_c = 0.285 mm each: the geometry,
  // not the table's rounded shell column); the cores do not touch.
  const double shell = (s.classes[2].diameter_m - s.classes[2].core_diameter_m) / 2;
  CHECK(st.max_overlap_over_shell == Approx(1e-5 / (2 * shell)).epsilon(1e-6));
  CHECK(st.max_core_interpenetration == 0);
  CHECK(l.size() == 2);  // pairs 0-1 and 0-2; 1 and 2 are too far apart
}

TEST_CASE("threads get contiguous shares of equal work, counted in list entries and contacts", "[forces]") {
  // A column of 400 elements, far apart in the bottom half and overlapping in the top half: the
  // top particles own a touching pair each (cost 1 + 1 entry + 1 contact = 3, the bottom ones 1),
  // so equal work is not equal counts.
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
    split_by_cost(p, l, threads, shares);
    REQUIRE(static_cast<int>(shares.size()) == threads);
    CHECK(shares.front().begin == 0);
    CHECK(shares.back().end == 400);
    const double total = 200 + 3 * 199 + 1;  // the last particle owns no pair
    for (int t = 0; t < threads; ++t) {
      if (t > 0) CHECK(shares[t].begin == shares[t - 1].end);
      double cost = 0;
      for (int i = shares[t].begin; i < shares[t].end; ++i) cost += i < 200 || i == 399 ? 1 : 3;
      CHECK(std::abs(cost - total / threads) <= 3);  // within one particle's cost
      CHECK(shares[t].spill_end == shares[t].end);
      // No pair of an earlier share reaches beyond shared_end: those particles are this share's alone.
      for (int i = 0; i < shares[t].begin; ++i)
        for (int k = l.begin(i); k < l.end(i); ++k) CHECK(l.partner(k) < std::max(shares[t].shared_end, shares[t].begin));
      CHECK(shares[t].shared_end >= shares[t].begin);
      CHECK(shares[t].shared_end <= shares[t].end);
      // The spill buffers span [end, one past the highest partner of the share), not all 400.
      int reach = shares[t].end;
      for (int i = shares[t].begin; i < shares[t].end; ++i)
        for (int k = l.begin(i); k < l.end(i); ++k) reach = std::max(reach, l.partner(k) + 1);
      CHECK(shares[t].spill_force.size() == 3 * static_cast<std::size_t>(reach - shares[t].end));
      CHECK(shares[t].spill_torque.size() == shares[t].spill_force.size());
      if (t + 1 < threads) CHECK(reach == shares[t].end + 1);  // a pair of neighbours across the boundary
    }
  }
  split_by_cost(p, l, 2, shares);
  CHECK(shares[0].end > 200);  // the loose bottom half is cheaper than the packed top half
}

TEST_CASE("contact_stats finds the pair whose cores overlap most", "[forces]") {
  const Scene s = test::scene_from(test::base_scene("hcss"));
  Particles p;
  const ElementClass& big = s.classes[0];
  const ElementClass& small = s.classes[3];
  // Cores overlapping by 0.1 of the small core's radius: d = r_c,big + r_c,small - 0.1 r_c,small.
  const double rc_b = big.core_diameter_m / 2, rc_s = small.core_diameter_m / 2;
  test::place(p, s, 0, Eigen::Vector3d(0, 0, 0.05));
  test::place(p, s, 3, Eigen::Vector3d(rc_b + 0.9 * rc_s, 0, 0.05));
  test::place(p, s, 3, Eigen::Vector3d(0, -(big.diameter_m / 2 + small.diameter_m / 2 - 1e-5), 0.05));
  NeighbourList l(0.5e-3, 0, 0);
  l.build(p);
  std::vector<int> c;
  const ContactStats st = contact_stats(p, l, c);
  CHECK(st.contacts == 2);
  CHECK(st.max_core_interpenetration == Approx(0.1).epsilon(1e-9));
  CHECK(((st.core_i == 0 && st.core_j == 1) || (st.core_i == 1 && st.core_j == 0)));
  const double shells = (big.diameter_m - big.core_diameter_m) / 2 + (small.diameter_m - small.core_diameter_m) / 2;
  CHECK(st.max_overlap_over_shell == Approx((shells + 0.1 * rc_s) / shells).epsilon(1e-9));
}
