// Cell-grid Verlet lists against brute force; history survives rebuilds and re-numbering.
#include <catch2/catch.hpp>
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
  std::vector<int> new_of_old(old_of_new.size());
  for (std::size_t k = 0; k < old_of_new.size(); ++k) new_of_old[old_of_new[k]] = static_cast<int>(k);
  p.permute(old_of_new);
  l.renumber(new_of_old);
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
