// The walls each element may reach before the neighbour list's next build: taken at the build by
// the gap and the margin, never leaving out an element that a wall reaches wherever the list's
// test lets the elements go (and the plate has gone), taken again when the bed or the plate has
// come too far, and a bed falling as a whole (the list never rebuilt) still lands on the bottom.
#include <catch2/catch.hpp>

#include <random>

#include "step/simulation.hpp"
#include "step/wall_candidates.hpp"
#include "support.hpp"

using namespace gsdem;
using V = Eigen::Vector3d;

namespace {

// The gap between an element's surface and a wall of the flask (m).
double gap_m(const AnalyticWall& w, const V& x, double radius_m) { return -wall_contact(w, x, radius_m).delta; }

struct Bed {
  Scene scene = test::scene_from(test::base_scene("hcss, damping, friction, cohesion"));
  ContactTable table = build_contact_table(scene.classes, scene.material, scene.wall_material, scene.effects);
  Particles p;
  WallTable walls = flask_walls(scene.flask);
  NeighbourList list{scene.skin_m, table.max_range_m(), 3};
  std::vector<double> springs;  // 3 doubles per wall and element
  // n elements anywhere in the flask up to 60 mm, the plate just above them at 62 mm, the list
  // built.
  explicit Bed(int n, unsigned seed = 7) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(0, 1);
    const double R = scene.flask.radius_m;
    for (int k = 0; k < n; ++k) {
      const int c = k % static_cast<int>(scene.classes.size());
      const double r = scene.classes[c].diameter_m / 2, rho = (R - r) * std::sqrt(u(rng)), phi = 2 * M_PI * u(rng);
      test::place(p, scene, c, V(rho * std::cos(phi), rho * std::sin(phi), r + (0.06 - 2 * r) * u(rng)));
    }
    walls.follow(Plate{true, 0.062, -0.05});
    list.build(p);
    springs.assign(3 * walls.size() * p.size(), 0.0);
  }
  double reach_gap_m(int w, int i) const {  // the gap less the element's cohesive range
    return gap_m(walls.walls[w], p.x(i), p.radius[i]) - table.wall[p.cls[i]].range_m;
  }
  const std::uint8_t* update(WallCandidates& c, const std::array<double, 3>& shift_m) {
    return c.update(walls, p, list, table, &shift_m, 0, static_cast<int>(p.size()), springs, 3);
  }
};

}  // namespace

TEST_CASE("at the list's build an element is a wall's candidate when its gap is within its reach and a skin",
          "[wall_candidates]") {
  Bed bed(400);
  WallCandidates c;
  const std::uint8_t* near = bed.update(c, {0, 0, 0});
  int left_out = 0, candidates = 0;
  for (int i = 0; i < static_cast<int>(bed.p.size()); ++i)
    for (int w = 0; w < bed.walls.size(); ++w) {
      const bool is_near = near[i] >> w & 1;
      CHECK(is_near == (bed.reach_gap_m(w, i) < bed.scene.skin_m));
      (is_near ? candidates : left_out) += 1;
    }
  CHECK(candidates > 20);  // the elements by the cylinder, on the bottom and under the plate
  CHECK(left_out > 1000);
}

TEST_CASE("no element a wall reaches is left out, wherever the list's test lets the bed and the plate go",
          "[wall_candidates]") {
  // Each trial moves the bed by a common shift s (up to 6 skins: a falling bed, which the list's
  // test does not rebuild for) and each element by up to half the skin from it, the plate down
  // by up to 2 skins: every element that is then within reach of a wall is among its candidates.
  Bed bed(400, 11);
  const double skin = bed.scene.skin_m;
  std::vector<double> built = bed.p.pos;
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1, 1);
  WallCandidates c;
  bed.update(c, {0, 0, 0});
  int within_reach = 0;
  double plate_z = 0.062;
  for (int trial = 0; trial < 200; ++trial) {
    // The bed's shift and the plate grow as a run's do (a retake keeps up with them), and now and
    // then jump (a wide retake at once).
    const double scale = trial % 20 == 19 ? 6 : trial / 40.0;
    const std::array<double, 3> shift{scale * skin * u(rng) / 3, scale * skin * u(rng) / 3, -scale * skin * std::abs(u(rng))};
    plate_z -= skin / 50 * std::abs(u(rng));
    bed.walls.follow(Plate{true, plate_z, -0.05});
    for (std::size_t i = 0; i < bed.p.size(); ++i) {
      V off(u(rng), u(rng), u(rng));
      off *= (trial % 2 ? 1.0 : std::abs(u(rng))) * skin / 2 / off.norm();  // on the half skin's sphere every other trial
      for (int a = 0; a < 3; ++a) bed.p.pos[3 * i + a] = built[3 * i + a] + shift[a] + off[a];
    }
    const std::uint8_t* near = bed.update(c, shift);
    for (int i = 0; i < static_cast<int>(bed.p.size()); ++i)
      for (int w = 0; w < bed.walls.size(); ++w)
        if (bed.reach_gap_m(w, i) <= 0) {
          ++within_reach;
          REQUIRE((near[i] >> w & 1));
        }
  }
  CHECK(within_reach > 1000);
}

TEST_CASE("the plate coming down is met by the elements under it, the bed at rest", "[wall_candidates]") {
  Bed bed(400, 5);
  WallCandidates c;
  bed.update(c, {0, 0, 0});
  const int plate = bed.walls.plate;
  int within_reach = 0;
  for (int k = 1; k <= 100; ++k) {  // 10 skins down
    bed.walls.follow(Plate{true, 0.062 - k * bed.scene.skin_m / 10, -0.05});
    const std::uint8_t* near = bed.update(c, {0, 0, 0});
    for (int i = 0; i < static_cast<int>(bed.p.size()); ++i)
      if (bed.reach_gap_m(plate, i) <= 0) {
        ++within_reach;
        REQUIRE((near[i] >> plate & 1));
      }
  }
  CHECK(within_reach > 100);
}

TEST_CASE("an element left out has its wall springs forgotten; a wall that is not there keeps them",
          "[wall_candidates]") {
  Bed bed(50);
  int far = -1;
  for (int i = 0; i < static_cast<int>(bed.p.size()) && far < 0; ++i)
    if (bed.reach_gap_m(0, i) > 2 * bed.scene.skin_m && bed.reach_gap_m(1, i) > 2 * bed.scene.skin_m) far = i;
  REQUIRE(far >= 0);
  const int plate = bed.walls.plate;
  std::fill(bed.springs.begin(), bed.springs.end(), 1e-6);
  bed.walls.walls[plate].present = false;
  WallCandidates c;
  const std::uint8_t* near = bed.update(c, {0, 0, 0});
  CHECK((near[far] & 3) == 0);
  for (int w = 0; w < 2; ++w)
    for (int k = 0; k < 3; ++k) CHECK(bed.springs[(far * bed.walls.size() + w) * 3 + k] == 0.0);
  CHECK((near[far] >> plate & 1) == 0);
  for (int k = 0; k < 3; ++k) CHECK(bed.springs[(far * bed.walls.size() + plate) * 3 + k] == 1e-6);
}

TEST_CASE("without the list's shift every wall is tested", "[wall_candidates]") {
  Bed bed(20);
  WallCandidates c;
  const std::uint8_t* near = c.update(bed.walls, bed.p, bed.list, bed.table, nullptr, 0, 20, bed.springs, 3);
  for (int i = 0; i < 20; ++i) CHECK(near[i] == 0xff);
}

TEST_CASE("a bed falling as a whole lands on the bottom, though its list is never rebuilt", "[wall_candidates]") {
  // A lattice of elements apart from each other falls from 30 skins above the bottom: they move
  // together, so the list's test (from their common shift) never asks for a build, and the bottom
  // was beyond every element's reach at the only one. It must stop them at their radius.
  const Scene s = test::scene_from(test::base_scene("hcss, damping, friction, gravity"));
  const double R = s.classes[2].diameter_m / 2, drop_m = 30 * s.skin_m;
  Particles p;
  for (int a = -2; a <= 2; ++a)
    for (int b = -2; b <= 2; ++b) test::place(p, s, 2, V(a * 3 * R, b * 3 * R, R + drop_m));
  Simulation sim(s, p);
  const int builds = sim.neighbours().builds();
  for (int k = 0; k < 60000 && sim.particles().v(0).z() <= 0; ++k) sim.step();  // until the first rebound
  CHECK(sim.neighbours().builds() == builds);
  CHECK(sim.particles().v(0).z() > 0);
  for (std::size_t i = 0; i < p.size(); ++i) CHECK(sim.particles().x(i).z() > 0.9 * R);
}
