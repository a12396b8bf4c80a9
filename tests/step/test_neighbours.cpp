// Cell-grid Verlet lists against brute force; history survives rebuilds and re-numbering, and
// follows the elements by their ids.
#include <catch2/catch.hpp>
#include <algorithm>
#include <cmath>
#include <numeric>
#include <omp.h>
#include <random>
#include <set>

#include "step/neighbours.hpp"
#include "step/spatial_sort.hpp"

using namespace gsdem;

namespace {
// Random polydisperse cloud: radii from 0.5 to 2.5 mm (5:1), some overlapping, some far apart.
Particles random_cloud(int n, unsigned seed) {
  Particles p;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  for (int i = 0; i < n; ++i) {
    const double r = 0.5e-3 + 2.0e-3 * u(rng) * u(rng);
    p.add(i, 0, r, 0.9 * r, 1e-4, Eigen::Vector3d(0.03 * u(rng), 0.03 * u(rng), 0.05 * u(rng)));
  }
  return p;
}

std::set<std::pair<int, int>> list_pairs(const Particles& p, const NeighbourList& l, double range) {
  std::set<std::pair<int, int>> s;
  for (std::size_t i = 0; i < p.size(); ++i)
    for (int k = l.begin(i); k < l.end(i); ++k) {
      const int j = l.partner(k);
      if ((p.x(i) - p.x(j)).norm() < p.radius[i] + p.radius[j] + range) s.emplace(std::min<int>(i, j), std::max<int>(i, j));
    }
  return s;
}
}  // namespace

TEST_CASE("the cell grid finds exactly the brute-force pairs (size ratio 5:1)", "[neighbours]") {
  for (unsigned seed : {1u, 2u, 3u}) {
    const Particles p = random_cloud(3000, seed);
    for (double range : {0.0, 1e-4}) {
      NeighbourList l(0.5e-3, range, 0);
      l.build(p);
      const auto brute = brute_force_pairs(p, range);
      CHECK(list_pairs(p, l, range) == std::set<std::pair<int, int>>(brute.begin(), brute.end()));
      CHECK(brute.size() > 100);  // the test has contacts to find
    }
  }
}

TEST_CASE("the list is built in parallel by rows: the same list and springs for any thread count", "[neighbours]") {
  // 12000 elements: 1 to 4 threads take contiguous ranges of rows (2048 rows a thread at least).
  const Particles p = random_cloud(12000, 4);
  const int threads_before = omp_get_max_threads();
  std::vector<int> first_partners;
  std::vector<double> first_springs;
  for (int threads : {1, 2, 3, 4}) {
    omp_set_num_threads(threads);
    NeighbourList l(0.5e-3, 1e-4, 3);
    l.build(p);
    // Springs tagged by pair, carried over a second build (the merge runs in parallel too).
    for (std::size_t i = 0; i < p.size(); ++i)
      for (int k = l.begin(i); k < l.end(i); ++k) l.history(k)[1] = static_cast<double>(i * 100000 + l.partner(k));
    l.build(p);
    std::vector<int> partners;
    std::vector<double> springs;
    for (std::size_t i = 0; i < p.size(); ++i)
      for (int k = l.begin(i); k < l.end(i); ++k) {
        partners.push_back(l.partner(k));
        springs.push_back(l.history(k)[1]);
        CHECK(l.history(k)[1] == static_cast<double>(i * 100000 + l.partner(k)));
      }
    if (threads == 1) {
      const auto brute = brute_force_pairs(p, 1e-4);
      CHECK(list_pairs(p, l, 1e-4) == std::set<std::pair<int, int>>(brute.begin(), brute.end()));
      first_partners = partners;
      first_springs = springs;
    }
    CHECK(partners == first_partners);
    CHECK(springs == first_springs);
  }
  omp_set_num_threads(threads_before);
  CHECK(first_partners.size() > 5000);
}

TEST_CASE("elements strewn over 20 m: coarser cells, the same pairs", "[neighbours]") {
  // Pairs of touching elements 1 m apart over a 20 x 20 x 20 m region: cells of the pair cutoff
  // would be 10^10; the grid keeps a few per element and finds the same pairs.
  Particles p;
  int id = 0;
  for (int x = 0; x < 20; ++x)
    for (int y = 0; y < 20; y += 4)
      for (int z = 0; z < 20; z += 10) {
        const Eigen::Vector3d at(x, y, z);
        p.add(id, 0, 2e-3, 1.8e-3, 1e-4, at);
        ++id;
        p.add(id, 0, 2e-3, 1.8e-3, 1e-4, at + Eigen::Vector3d(3.9e-3, 0, 0));
        ++id;
      }
  NeighbourList l(0.5e-3, 0, 0);
  l.build(p);
  const auto expect = brute_force_pairs(p, 0);
  CHECK(expect.size() == p.size() / 2);
  CHECK(list_pairs(p, l, 0) == std::set<std::pair<int, int>>(expect.begin(), expect.end()));
}

TEST_CASE("the list stays valid until a particle moves half the skin", "[neighbours]") {
  Particles p = random_cloud(500, 7);
  NeighbourList l(0.5e-3, 0, 0);
  l.build(p);
  p.pos[0] += 0.2e-3;
  CHECK_FALSE(l.needs_rebuild(p));
  // Every pair in contact now is still in the list.
  const auto brute = brute_force_pairs(p, 0);
  const auto in_list = list_pairs(p, l, 0);
  CHECK(in_list == std::set<std::pair<int, int>>(brute.begin(), brute.end()));
  p.pos[0] += 0.1e-3;
  CHECK(l.needs_rebuild(p));
  CHECK(l.update(p));
  CHECK(l.builds() == 2);
}

TEST_CASE("a bed that moves as a whole keeps its list: the test is from the displacements' middle", "[neighbours]") {
  Particles p = random_cloud(500, 7);
  NeighbourList l(0.5e-3, 0, 0);
  l.build(p);
  const std::vector<double> built_at = p.pos;
  const int n = static_cast<int>(p.size());
  // Everything 2 mm down (8 times half the skin) and each particle up to 0.2 mm more along x: the
  // pairs' distances changed by at most 0.4 mm, less than the skin.
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> jitter(0, 0.2e-3);
  for (int i = 0; i < n; ++i) {
    p.pos[3 * i] += jitter(rng);
    p.pos[3 * i + 2] -= 2e-3;
  }
  CHECK(l.needs_rebuild(p));  // from where they were built: every one beyond half the skin
  Displacements seen;
  CHECK(l.needs_rebuild(p, 0, n, {0, 0, 0}, seen));
  // Exactly the displacements' least and greatest, axis by axis (the test's loop is a SIMD loop
  // whose lanes' boxes are merged at its end; 500 elements also leave it a remainder).
  for (int a = 0; a < 3; ++a) {
    double lo = HUGE_VAL, hi = -HUGE_VAL;
    for (int i = 0; i < n; ++i) {
      lo = std::min(lo, p.pos[3 * i + a] - built_at[3 * i + a]);
      hi = std::max(hi, p.pos[3 * i + a] - built_at[3 * i + a]);
    }
    CHECK(seen.lo[a] == lo);
    CHECK(seen.hi[a] == hi);
  }
  // The box the displacements span, and its middle: the shift the next test is from.
  CHECK(seen.lo[2] == Approx(-2e-3));
  CHECK(seen.hi[2] == Approx(-2e-3));
  CHECK(seen.lo[0] >= 0);
  CHECK(seen.hi[0] <= 0.2e-3);
  CHECK(seen.hi[0] - seen.lo[0] > 0.19e-3);
  const std::array<double, 3> shift = seen.middle();
  CHECK(shift[0] == Approx(0.5 * (seen.lo[0] + seen.hi[0])));
  CHECK(shift[1] == 0);
  CHECK(shift[2] == Approx(-2e-3));
  Displacements again;
  CHECK_FALSE(l.needs_rebuild(p, 0, n, shift, again));
  CHECK_FALSE(again.beyond_skin);
  // And the list still holds every pair in contact.
  const auto brute = brute_force_pairs(p, 0);
  CHECK(list_pairs(p, l, 0) == std::set<std::pair<int, int>>(brute.begin(), brute.end()));
  // One particle 0.3 mm off the others' common motion is beyond half the skin from any shift that
  // keeps the rest within it: its pairs could have closed by more than the skin.
  p.pos[3 * 17 + 1] += 0.3e-3;
  Displacements one_off;
  CHECK(l.needs_rebuild(p, 0, n, shift, one_off));
  CHECK(one_off.beyond_skin);
  // Split into two ranges (two threads' shares), the merged box and verdict are the whole one's.
  Displacements first, second;
  CHECK_FALSE(l.needs_rebuild(p, 0, 10, shift, first));
  CHECK(l.needs_rebuild(p, 10, n, shift, second));
  first.merge(second);
  CHECK(first.beyond_skin);
  for (int a = 0; a < 3; ++a) {
    CHECK(first.lo[a] == one_off.lo[a]);
    CHECK(first.hi[a] == one_off.hi[a]);
  }
  // A NaN position asks for a build (the guards then name it).
  p.pos[3 * 3] = std::nan("");
  Displacements with_nan;
  CHECK(l.needs_rebuild(p, 0, n, shift, with_nan));
}

TEST_CASE("tangential history is carried over rebuilds and re-numbering, with the right sign", "[neighbours]") {
  Particles p = random_cloud(800, 11);
  NeighbourList l(0.5e-3, 0, 3);
  l.build(p);
  // Tag each entry with a value that encodes its pair: +(i*10000+j) for the row owner i.
  for (std::size_t i = 0; i < p.size(); ++i)
    for (int k = l.begin(i); k < l.end(i); ++k) l.history(k)[0] = static_cast<double>(i * 10000 + l.partner(k));
  l.build(p);
  for (std::size_t i = 0; i < p.size(); ++i)
    for (int k = l.begin(i); k < l.end(i); ++k) CHECK(l.history(k)[0] == static_cast<double>(i * 10000 + l.partner(k)));

  const std::vector<int> old_of_new = spatial_order(p, 5e-3);
  p.permute(old_of_new);
  l.renumber(old_of_new);
  l.build(p);
  long checked = 0;
  for (std::size_t a = 0; a < p.size(); ++a)
    for (int k = l.begin(a); k < l.end(a); ++k) {
      const int i = old_of_new[a], j = old_of_new[l.partner(k)];  // old indices
      const double expect = i < j ? static_cast<double>(i * 10000 + j) : -static_cast<double>(j * 10000 + i);
      CHECK(l.history(k)[0] == expect);
      ++checked;
    }
  CHECK(checked > 100);
}

namespace {
// A history for the pair (a, b) of element ids that says which pair and which way round it is.
std::array<double, 3> pair_tag(std::int64_t a, std::int64_t b) {
  const double s = a < b ? 1.0 : -1.0, lo = static_cast<double>(std::min(a, b)), hi = static_cast<double>(std::max(a, b));
  return {s * (lo * 10000 + hi), s * lo, s * 1e-3 * hi};
}
}  // namespace

TEST_CASE("history by element ids: it follows the elements through any change of order, with its sign", "[neighbours]") {
  Particles p = random_cloud(800, 5);
  NeighbourList l(0.5e-3, 0, 3);
  l.build(p);
  // Every listed pair tagged; a few left at zero (no spring: not exported).
  long tagged = 0;
  for (std::size_t i = 0; i < p.size(); ++i)
    for (int k = l.begin(i); k < l.end(i); ++k) {
      if ((i + k) % 5 == 0) continue;
      const std::array<double, 3> t = pair_tag(p.id[i], p.id[l.partner(k)]);
      std::copy(t.begin(), t.end(), l.history(k));
      ++tagged;
    }
  const std::vector<PairSpring> springs = l.springs_by_id(p);
  CHECK(static_cast<long>(springs.size()) == tagged);
  CHECK(std::is_sorted(springs.begin(), springs.end()));
  for (const PairSpring& s : springs) {
    CHECK(s.first < s.second);
    CHECK(s.spring == pair_tag(s.first, s.second));
  }

  // Shuffled at random (not through renumber), 100 elements gone, moved a little: each listed
  // pair that had a spring has it again, the right way round; the others none.
  std::mt19937 rng(2);
  std::vector<int> order(p.size());
  std::iota(order.begin(), order.end(), 0);
  std::shuffle(order.begin(), order.end(), rng);
  order.resize(700);
  Particles q = p;
  q.permute(order);
  for (double& x : q.pos) x += 1e-5;
  NeighbourList m(0.5e-3, 0, 3);
  m.build(q, -1, springs);
  long found = 0;
  for (std::size_t i = 0; i < q.size(); ++i)
    for (int k = m.begin(i); k < m.end(i); ++k) {
      const std::int64_t a = q.id[i], b = q.id[m.partner(k)];
      const PairSpring key{std::min(a, b), std::max(a, b), {}};
      const bool had = std::binary_search(springs.begin(), springs.end(), key);
      const std::array<double, 3> expect = had ? pair_tag(a, b) : std::array<double, 3>{0, 0, 0};
      CHECK(std::equal(expect.begin(), expect.end(), m.history(k)));
      found += had;
    }
  CHECK(found > 0.5 * tagged);  // most pairs have both elements still
}

TEST_CASE("history by element ids carries it as the index merge does, bit for bit", "[neighbours]") {
  Particles p = random_cloud(600, 8);
  NeighbourList by_index(0.5e-3, 0, 3);
  by_index.build(p);
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> u(-1, 1);
  for (std::size_t k = 0; k < by_index.size(); ++k)
    for (int c = 0; c < 3; ++c) by_index.history(static_cast<int>(k))[c] = u(rng);
  const std::vector<PairSpring> springs = by_index.springs_by_id(p);
  for (double& x : p.pos) x += 2e-4 * u(rng);  // some pairs end, some begin
  NeighbourList by_id = by_index;
  by_index.build(p);
  by_id.build(p, -1, springs);
  REQUIRE(by_id.size() == by_index.size());
  for (std::size_t k = 0; k < by_id.size(); ++k)
    for (int c = 0; c < 3; ++c) CHECK(by_id.history(static_cast<int>(k))[c] == by_index.history(static_cast<int>(k))[c]);
}

TEST_CASE("a list keeps at most three history doubles per contact by id", "[neighbours]") {
  CHECK_THROWS_AS(NeighbourList(0.5e-3, 0, 4), std::logic_error);
}
