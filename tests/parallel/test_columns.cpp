// The columns the ranks of a run would step (solver/parallel/columns.hpp): the cross-section cut
// by recursive bisection of the element counts, each element owned by one column, the ghosts of
// each column those of the others within reach.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>

#include "parallel/columns.hpp"
#include "step/simulation.hpp"
#include "support.hpp"

using namespace gsdem;

namespace {
// n elements at random in a box of the given sides (m), ids 0..n-1.
struct Cloud {
  std::vector<double> pos;
  std::vector<std::int64_t> id;
  Cloud(int n, double width_m, double depth_m, unsigned seed = 7) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(0, 1);
    for (int i = 0; i < n; ++i) {
      pos.insert(pos.end(), {width_m * (u(rng) - 0.5), depth_m * (u(rng) - 0.5), 0.1 * u(rng)});
      id.push_back(i);
    }
  }
};
}  // namespace

TEST_CASE("columns: every element owned by one column, the counts equal to one", "[parallel]") {
  for (int n : {1, 7, 100, 942, 5000})
    for (int ranks = 1; ranks <= 9; ++ranks) {
      const Cloud c(n, 0.05, 0.05);
      const Columns cols(c.pos, c.id, ranks);
      REQUIRE(cols.ranks() == ranks);
      std::vector<int> count(ranks, 0);
      for (int i = 0; i < n; ++i) {
        int owners = 0;
        for (int r = 0; r < ranks; ++r) owners += cols.column(r).contains(c.pos[3 * i], c.pos[3 * i + 1]);
        REQUIRE(owners == 1);
        ++count[cols.owner(c.pos[3 * i], c.pos[3 * i + 1])];
      }
      INFO(n << " elements on " << ranks << " ranks");
      if (n >= ranks) CHECK(*std::max_element(count.begin(), count.end()) - *std::min_element(count.begin(), count.end()) <= 1);
      CHECK(std::accumulate(count.begin(), count.end(), 0) == n);
    }
}

TEST_CASE("columns: four ranks on a square cross-section are 2 x 2, a long box is cut across its length", "[parallel]") {
  const Cloud square(4000, 0.05, 0.05);
  const Columns four(square.pos, square.id, 4);
  // Each column has one corner near the centre: two finite bounds, one in x and one in y.
  for (int r = 0; r < 4; ++r) {
    const Column& c = four.column(r);
    CHECK((std::isfinite(c.x_lo) != std::isfinite(c.x_hi)));
    CHECK((std::isfinite(c.y_lo) != std::isfinite(c.y_hi)));
  }
  const Cloud box(3000, 0.30, 0.10);  // 3:1: three ranks cut x only
  const Columns three(box.pos, box.id, 3);
  for (int r = 0; r < 3; ++r) {
    CHECK(std::isinf(three.column(r).y_lo));
    CHECK(std::isinf(three.column(r).y_hi));
  }
}

TEST_CASE("columns: a column's neighbours are the columns within reach, mutual, corners included", "[parallel]") {
  const Cloud square(4000, 0.05, 0.05);
  const Columns four(square.pos, square.id, 4);  // 2 x 2: every column touches the three others
  for (int r = 0; r < 4; ++r) CHECK(four.neighbours(r, 1e-3).size() == 3);
  const Cloud strip(8000, 0.40, 0.02);  // 8:1 on 8 ranks: a row of columns, each about 50 mm wide
  const Columns eight(strip.pos, strip.id, 8);
  for (int r = 0; r < 8; ++r) {
    const std::vector<int> near = eight.neighbours(r, 1e-3), far = eight.neighbours(r, 0.06);
    // Within 1 mm: the columns on either side; within 60 mm, the next ones too.
    CHECK(near.size() == ((r == 0 || r == 7) ? 1u : 2u));
    CHECK(far.size() > near.size());
    for (int q : far) {
      CHECK(eight.column(r).distance_m(eight.column(q)) < 0.06);
      const std::vector<int> theirs = eight.neighbours(q, 0.06);
      CHECK(std::find(theirs.begin(), theirs.end(), r) != theirs.end());
    }
  }
  // Every ghost a column keeps is owned by one of its neighbours.
  for (int r = 0; r < 8; ++r) {
    const std::vector<int> near = eight.neighbours(r, 0.011);
    for (int i : eight.ghosts(r, strip.pos, 0.011)) {
      const int owner = eight.owner(strip.pos[3 * i], strip.pos[3 * i + 1]);
      CHECK(std::find(near.begin(), near.end(), owner) != near.end());
    }
  }
}

TEST_CASE("columns: the cut does not depend on the elements' order", "[parallel]") {
  Cloud c(1000, 0.05, 0.05);
  const Columns before(c.pos, c.id, 5);
  // The same elements in reverse storage order (what a re-sort by cell does to them).
  Cloud reversed = c;
  for (int i = 0; i < 1000; ++i) {
    std::copy_n(&c.pos[3 * (999 - i)], 3, &reversed.pos[3 * i]);
    reversed.id[i] = c.id[999 - i];
  }
  const Columns after(reversed.pos, reversed.id, 5);
  for (int r = 0; r < 5; ++r) {
    CHECK(before.column(r).x_lo == after.column(r).x_lo);
    CHECK(before.column(r).x_hi == after.column(r).x_hi);
    CHECK(before.column(r).y_lo == after.column(r).y_lo);
    CHECK(before.column(r).y_hi == after.column(r).y_hi);
  }
}

TEST_CASE("columns cut by weight: each holds its share of the weight, to the element", "[parallel]") {
  const Cloud c(3000, 0.05, 0.05);
  for (int ranks : {2, 3, 4, 7}) {
    // Equal weights cut as the counts do, to the element at each cut (a share of 428.67 elements
    // is 429 by weight, and may be 428 by count).
    const Columns counted(c.pos, c.id, ranks), weighed(c.pos, c.id, ranks, std::vector<double>(3000, 2.5));
    std::vector<int> by_count(ranks, 0), by_weight(ranks, 0);
    for (int i = 0; i < 3000; ++i) {
      ++by_count[counted.owner(c.pos[3 * i], c.pos[3 * i + 1])];
      ++by_weight[weighed.owner(c.pos[3 * i], c.pos[3 * i + 1])];
    }
    for (int r = 0; r < ranks; ++r) CHECK(std::abs(by_weight[r] - by_count[r]) <= std::ceil(std::log2(ranks)));
    // The elements of the half x > 0 weigh three times as much (they have more contacts): each
    // column's weight is the mean, within the largest element's.
    std::vector<double> weight(3000);
    for (int i = 0; i < 3000; ++i) weight[i] = c.pos[3 * i] > 0 ? 3.0 : 1.0;
    const Columns cut(c.pos, c.id, ranks, weight);
    std::vector<double> held(ranks, 0.0);
    for (int i = 0; i < 3000; ++i) held[cut.owner(c.pos[3 * i], c.pos[3 * i + 1])] += weight[i];
    const double mean = std::accumulate(held.begin(), held.end(), 0.0) / ranks;
    for (int r = 0; r < ranks; ++r) {
      INFO(ranks << " ranks, rank " << r);
      CHECK(std::abs(held[r] - mean) <= 3.0 * std::ceil(std::log2(ranks)));  // an element per cut it is behind
    }
    // Unequal shares (the ranks' paces: here 1, 4, 3, 2, 1, ...): rank r's column holds
    // share[r] / sum of the shares of the whole weight, within an element per cut.
    std::vector<double> share(ranks);
    for (int r = 0; r < ranks; ++r) share[r] = 1.0 + (r * 7) % 4;
    const double shares = std::accumulate(share.begin(), share.end(), 0.0);
    const Columns paced(c.pos, c.id, ranks, weight, share);
    std::vector<double> got(ranks, 0.0);
    for (int i = 0; i < 3000; ++i) got[paced.owner(c.pos[3 * i], c.pos[3 * i + 1])] += weight[i];
    for (int r = 0; r < ranks; ++r) {
      INFO(ranks << " ranks, rank " << r << " of share " << share[r]);
      CHECK(std::abs(got[r] - mean * ranks * share[r] / shares) <= 3.0 * std::ceil(std::log2(ranks)));
    }
  }
  CHECK_THROWS_WITH(Columns(c.pos, c.id, 3, std::vector<double>(3000, 1.0), {1.0, 2.0}),
                    "Columns: 2 shares for 3 ranks");
}

TEST_CASE("columns: a column's ghosts are the other columns' elements within reach, corners included", "[parallel]") {
  const Cloud c(3000, 0.05, 0.05);
  const Columns cols(c.pos, c.id, 4);
  const double reach_m = 0.0112;  // #650: 10.1 mm diameter + 0.5 mm skin + 0.6 mm rupture gap
  for (int r = 0; r < 4; ++r) {
    const std::vector<int> g = cols.ghosts(r, c.pos, reach_m);
    // Against the definition, element by element: the nearest point of the rectangle.
    const Column& col = cols.column(r);
    std::vector<int> expected;
    for (int i = 0; i < 3000; ++i) {
      const double x = c.pos[3 * i], y = c.pos[3 * i + 1];
      const double nx = std::clamp(x, col.x_lo, col.x_hi), ny = std::clamp(y, col.y_lo, col.y_hi);
      if (cols.owner(x, y) != r && std::hypot(x - nx, y - ny) < reach_m) expected.push_back(i);
    }
    CHECK(g == expected);
    // The diagonal column contributes: a ghost beyond both of the column's inner faces.
    const bool corner = std::any_of(g.begin(), g.end(), [&](int i) {
      const double x = c.pos[3 * i], y = c.pos[3 * i + 1];
      return (x < col.x_lo || x >= col.x_hi) && (y < col.y_lo || y >= col.y_hi);
    });
    CHECK(corner);
    // An inner column of a 2 x 2 cut on a 50 mm square has about (2 x 25 mm x 11.2 mm + the
    // corner's quarter disc) / (50 mm)^2 of the elements as ghosts.
    const double share = (2 * 0.025 * reach_m + M_PI * reach_m * reach_m / 4) / (0.05 * 0.05);
    CHECK(g.size() == Approx(share * 3000).epsilon(0.15));
  }
}

TEST_CASE("columns: the loads of the paper's bed on two and four ranks", "[parallel]") {
  const Scene scene = test::scene_from(test::base_scene("hcss, damping, gravity"));
  const Particles p = initial_packing(scene);
  const double reach_m = ghost_reach_m(scene, build_contact_table(scene.classes, scene.material, scene.wall_material, scene.effects));
  CHECK(reach_m == Approx(10.14e-3 + 0.5e-3).margin(0.2e-3));  // the largest element (Table 2) and the skin
  for (int ranks : {2, 4}) {
    const Columns cols(p.pos, p.id, ranks);
    const std::vector<RankLoad> loads = rank_loads(cols, p.pos, reach_m);
    int elements = 0;
    for (const RankLoad& l : loads) {
      elements += l.elements;
      CHECK(std::abs(l.elements - 942.0 / ranks) <= 1);
      if (ranks == 2) {
        // Two half discs of R = 25 mm: the other half's strip within the reach of the cut, as a
        // share of a half disc: (a sqrt(R^2 - a^2) + R^2 asin(a / R)) / (pi R^2 / 2).
        const double R = 0.025, a = reach_m;
        const double strip = (a * std::sqrt(R * R - a * a) + R * R * std::asin(a / R)) / (M_PI * R * R / 2);
        CHECK(l.ghosts == Approx(strip * 471).epsilon(0.15));
      }
    }
    // (On four, each quarter's ghosts outnumber its elements: a bed this small gains nothing.)
    CHECK(elements == 942);
  }
}
