// The kernel selection, the threads' shares, the contact count, the pair constants from the table's
// columns against their copies, and a rank's share with its ghosts.
#include <catch2/catch.hpp>

#include <random>

#include "contact/contact_lanes.hpp"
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

TEST_CASE("touching_pairs lists the pairs in contact with the energy their shells store", "[forces]") {
  const Scene s = test::scene_from(test::base_scene("hcss"));
  const ContactTable table = build_contact_table(s.classes, s.material, s.wall_material, s.effects);
  const ElementClass& c = s.classes[2];
  const double R = c.diameter_m / 2, t = c.shell_m;  // the law's shell: the table's column
  Particles p;
  test::place(p, s, 2, Eigen::Vector3d(0, 0, 0.05));
  test::place(p, s, 2, Eigen::Vector3d(2 * R - 1e-5, 0, 0.05));       // shells overlap by 1e-5 m
  test::place(p, s, 2, Eigen::Vector3d(0, 2 * R + 1e-4, 0.05));       // within the skin, apart
  test::place(p, s, 2, Eigen::Vector3d(0, 0, 0.05 - 2 * R + 2.5 * t));  // both shells flat, 0.5 t more
  NeighbourList l(0.5e-3, 0, 0);
  l.build(p);
  const std::vector<TouchingPair> pairs = touching_pairs(p, l, table);
  REQUIRE(pairs.size() == 2);
  // Two equal bodies in series: k_s / 2 up to the overlap 2t where both shells are flat, k_c / 2 on.
  const double ks = c.shell_stiffness_N_per_m / 2, kc = c.core_stiffness_N_per_m / 2;
  for (const TouchingPair& q : pairs) {
    CHECK(q.i == 0);
    if (q.j == 1) {
      CHECK(q.overlap_m == Approx(1e-5).epsilon(1e-6));
      CHECK(q.elastic_energy_J == Approx(0.5 * ks * 1e-10).epsilon(1e-6));
      CHECK(q.flat_shells == 0);
    } else {
      CHECK(q.j == 3);
      CHECK(q.overlap_m == Approx(2.5 * t).epsilon(1e-6));
      // The shells' work to flat, the flat shells' force over the core's 0.5 t, the core's own.
      CHECK(q.elastic_energy_J == Approx(0.5 * ks * 4 * t * t + ks * 2 * t * 0.5 * t + 0.5 * kc * 0.25 * t * t).epsilon(1e-6));
      CHECK(q.flat_shells == 2);  // equal shells go flat together
    }
  }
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

namespace {
// The list's test has measured no shift: the elements are where the list was built.
const std::array<double, 3> kAtTheBuild{0, 0, 0};

// The forces of one step on particles p from the kernel of the scene's effects, on two threads'
// shares of the first `owned` (all by default), the shares run one after the other. Returns the
// flask walls' loads (N, summed over the shares).
std::array<double, kMaxAnalyticWalls> one_step_forces(const Scene& s, const ContactTable& table, Particles& p,
                                                       int owned = -1) {
  NeighbourList list(s.skin_m, table.max_range_m(), contact_history_doubles(s.effects));
  list.build(p, owned);
  std::vector<ThreadShare> shares;
  split_by_cost(p, list, 2, shares, owned);
  const WallTable walls = flask_walls(s.flask);
  std::vector<double> wall_history(contact_history_doubles(s.effects) * walls.size() * p.size(), 0.0);
  std::vector<MeshWall> meshes;
  std::vector<double> mesh_history;
  std::vector<MeshCandidates> candidates;
  ForceContext ctx{p, list, table, walls, s.material, wall_history, meshes, mesh_history, candidates, 1e-6, 1e-5, &kAtTheBuild};
  const ForceKernel kernel = select_force_kernel(s.effects);
  for (ThreadShare& share : shares) kernel(ctx, share);
  gather_spills(p, shares, 1);
  std::array<double, kMaxAnalyticWalls> load{};
  for (const ThreadShare& share : shares)
    for (int w = 0; w < kMaxAnalyticWalls; ++w) load[w] += share.wall_load_N[w];
  return load;
}
}  // namespace

TEST_CASE("a share's pair reaches are taken again when the list is rebuilt: its forces are a new share's", "[forces]") {
  // Cohesion on: each pair's reach is its radii and its classes' range. A bed stepped once (the
  // shares take their reaches), then half of it lifted by 0.3 of a diameter and the list
  // rebuilt: the same share (one, so that it spans the same particles), stepped again, gives the
  // forces that a share never used before does.
  const Scene s = test::scene_from(test::base_scene("hcss, damping, friction, cohesion, gravity",
                                                    "material: {cohesion_strength_N_per_m: 100}\n"));
  const ContactTable table = build_contact_table(s.classes, s.material, s.wall_material, s.effects);
  const double spacing = 0.95 * s.classes[2].diameter_m;
  Particles p;
  for (int z = 0; z < 3; ++z)
    for (int y = -4; y <= 4; ++y)
      for (int x = -4; x <= 4; ++x)
        test::place(p, s, (x + y + z + 12) % 4, Eigen::Vector3d(x * spacing, y * spacing, 0.006 + z * spacing));
  NeighbourList list(s.skin_m, table.max_range_m(), contact_history_doubles(s.effects));
  list.build(p);
  const WallTable walls = flask_walls(s.flask);
  std::vector<double> wall_history(contact_history_doubles(s.effects) * walls.size() * p.size(), 0.0);
  std::vector<MeshWall> meshes;
  std::vector<double> mesh_history;
  std::vector<MeshCandidates> candidates;
  const ForceKernel kernel = select_force_kernel(s.effects);
  std::vector<ThreadShare> used;
  split_by_cost(p, list, 1, used);
  ForceContext first{p, list, table, walls, s.material, wall_history, meshes, mesh_history, candidates, 1e-6, 1e-5, &kAtTheBuild};
  for (ThreadShare& share : used) kernel(first, share);
  const std::vector<double> before = p.force;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.pos[3 * i] > 0) p.pos[3 * i + 2] += 0.3 * 2 * p.radius[i];
  list.build(p);
  split_by_cost(p, list, 1, used);
  REQUIRE(used.front().reach_build == 1);  // taken for the first build, which the list is past
  Particles fresh_p = p;
  NeighbourList fresh_list = list;
  std::vector<double> fresh_wall_history = wall_history;
  std::vector<ThreadShare> fresh;
  split_by_cost(fresh_p, fresh_list, 1, fresh);
  ForceContext again{p, list, table, walls, s.material, wall_history, meshes, mesh_history, candidates, 1e-6, 1e-5, &kAtTheBuild};
  ForceContext anew{fresh_p,  fresh_list, table, walls, s.material, fresh_wall_history, meshes, mesh_history,
                    candidates, 1e-6,       1e-5,         &kAtTheBuild};
  for (ThreadShare& share : used) kernel(again, share);
  for (ThreadShare& share : fresh) kernel(anew, share);
  CHECK(p.force != before);  // the lifted half's pairs changed
  CHECK(p.force == fresh_p.force);
  CHECK(p.torque == fresh_p.torque);
  CHECK(used.front().reach_build == list.builds());
}

TEST_CASE("the pair constants from the table's columns give the forces their copies into the lanes give, bit for bit",
          "[forces]") {
  // A bed of all four #650 classes at random, overlapping, moving and spinning, pressed into the
  // bottom and the side: its forces from the four-class table (16 rows: the constants are picked
  // from its columns where the machine has AVX-512) and from the same table with a fifth class
  // that no element is of (25 rows: the constants are copied into each lane). Every constant
  // counts: cohesion and rolling resistance are on.
  const Scene s = test::scene_from(test::base_scene(
      "hcss, damping, friction, cohesion, rolling, gravity",
      "material: {restitution: 0.5, friction: 0.5, cohesion_strength_N_per_m: 100, rolling_friction: 0.1}\n"));
  const ContactTable four = build_contact_table(s.classes, s.material, s.wall_material, s.effects);
  std::vector<ElementClass> classes = s.classes;
  classes.push_back(classes[1]);
  const ContactTable five = build_contact_table(classes, s.material, s.wall_material, s.effects);
  REQUIRE(four.pair.size() == 16);
  REQUIRE(five.pair.size() == 25);
  const double spacing = 0.97 * s.classes[2].diameter_m, R = s.flask.radius_m;
  Particles bed;
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1, 1);
  std::uniform_int_distribution<int> any_class(0, 3);
  for (int z = 0; z < 4; ++z)
    for (int y = -3; y <= 3; ++y)
      for (int x = -3; x <= 3; ++x) {
        const int c = any_class(rng);
        const Eigen::Vector3d at(x * spacing + 0.25 * R, y * spacing, 0.45 * s.classes[c].diameter_m + z * spacing);
        test::place(bed, s, c, at, Eigen::Vector3d(u(rng), u(rng), u(rng)) * 0.05);
        bed.w(bed.size() - 1) = Eigen::Vector3d(u(rng), u(rng), u(rng)) * 20;
      }
  Particles copied = bed;
  const auto picked_load = one_step_forces(s, four, bed);
  const auto copied_load = one_step_forces(s, five, copied);
#if defined(__AVX512F__)
  REQUIRE(TableColumns(four.pair).usable);  // else both runs copy, and this compares nothing
#endif
  REQUIRE_FALSE(TableColumns(five.pair).usable);
  double largest = 0;
  for (double f : bed.force) largest = std::max(largest, std::abs(f));
  REQUIRE(largest > 0);
  CHECK(bed.force == copied.force);
  CHECK(bed.torque == copied.torque);
  CHECK(picked_load == copied_load);
  CHECK(picked_load[0] != 0);  // the bottom carries the bed
  CHECK(picked_load[1] != 0);  // and the side is pressed
}

TEST_CASE("a rank's ghosts: its own elements get the whole bed's forces, and the ranks' wall loads add up to the bed's",
          "[forces][parallel]") {
  // A dense block of 7 x 7 x 5 class-3 elements, overlapping their neighbours and resting on the
  // flask's bottom, moving and spinning at random, cut at x = 0 into two ranks' columns. Each rank
  // holds its own elements first and, after them, the other's within the pair reach: the pairs
  // across the cut are evaluated on both ranks, each keeping its own element's side.
  const Scene s = test::scene_from(test::base_scene("hcss, damping, friction, cohesion, rolling, gravity"));
  const ContactTable table = build_contact_table(s.classes, s.material, s.wall_material, s.effects);
  const double d = s.classes[3].diameter_m, spacing = 0.97 * d;
  Particles whole;
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int z = 0; z < 5; ++z)
    for (int y = 0; y < 7; ++y)
      for (int x = 0; x < 7; ++x) {
        const Eigen::Vector3d at((x - 3.2) * spacing, (y - 3) * spacing, 0.49 * d + z * spacing);
        test::place(whole, s, 3, at + 0.02 * d * Eigen::Vector3d(u(rng), u(rng), 0),
                    Eigen::Vector3d(u(rng), u(rng), u(rng)) * 0.05);
        whole.w(whole.size() - 1) = Eigen::Vector3d(u(rng), u(rng), u(rng)) * 20;
      }
  Particles bed = whole;
  const auto bed_load = one_step_forces(s, table, bed);
  const double reach = 2 * d + table.max_range_m() + s.skin_m;
  double largest = 0;
  for (double f : bed.force) largest = std::max(largest, std::abs(f));
  REQUIRE(largest > 0);

  std::array<double, kMaxAnalyticWalls> ranks_load{};
  long ghosts_total = 0;
  for (int side : {0, 1}) {
    const auto own = [&](std::size_t i) { return (whole.pos[3 * i] >= 0) == (side == 1); };
    std::vector<int> order;  // own first, then the ghosts: the other side's within reach of x = 0
    for (std::size_t i = 0; i < whole.size(); ++i)
      if (own(i)) order.push_back(static_cast<int>(i));
    const int owned = static_cast<int>(order.size());
    for (std::size_t i = 0; i < whole.size(); ++i)
      if (!own(i) && std::abs(whole.pos[3 * i]) < reach) order.push_back(static_cast<int>(i));
    ghosts_total += static_cast<long>(order.size()) - owned;
    Particles rank = whole;
    rank.permute(order);
    const auto load = one_step_forces(s, table, rank, owned);
    for (int w = 0; w < kMaxAnalyticWalls; ++w) ranks_load[w] += load[w];
    double worst = 0;
    for (int k = 0; k < owned; ++k)
      for (int c = 0; c < 3; ++c) {
        worst = std::max(worst, std::abs(rank.force[3 * k + c] - bed.force[3 * order[k] + c]));
        worst = std::max(worst, std::abs(rank.torque[3 * k + c] - bed.torque[3 * order[k] + c]) / d);
      }
    INFO("side " << side << ": " << owned << " own elements, " << order.size() - owned << " ghosts");
    CHECK(worst <= 1e-12 * largest);  // the same pairs, summed in another order
    CHECK(order.size() > static_cast<std::size_t>(owned));
  }
  CHECK(ghosts_total > 0);
  for (int w = 0; w < kMaxAnalyticWalls; ++w) CHECK(ranks_load[w] == Approx(bed_load[w]).epsilon(1e-12).margin(1e-12));
  CHECK(bed_load[0] != 0);  // the bottom carries the block
}

TEST_CASE("a rank's ghosts are partners only: their rows are empty, the shares end at the own elements", "[forces][parallel]") {
  const Scene s = test::scene_from(test::base_scene("hcss"));
  Particles p;
  const double R = s.classes[3].diameter_m / 2;
  for (int k = 0; k < 300; ++k) test::place(p, s, 3, Eigen::Vector3d(0, 0, 0.01 + k * 1.9 * R));
  NeighbourList l(0.5e-3, 0, 0);
  l.build(p, 200);  // the top 100 are another rank's
  for (int i = 0; i < 200; ++i) CHECK(l.end(i) - l.begin(i) == 1);  // the next one up (199: ghost 200)
  for (int i = 200; i < 300; ++i) CHECK(l.begin(i) == l.end(i));
  std::vector<ThreadShare> shares;
  split_by_cost(p, l, 2, shares, 200);
  CHECK(shares.back().end == 200);
  CHECK(shares[1].shared_end == shares[1].begin + 1);  // the band is one particle, the ghost does not widen it
  CHECK(shares[1].spill_force.size() == 3);  // the ghost's side of the pair 199-200, dropped
}
