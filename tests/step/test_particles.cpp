// The particle state (solver/step/particles.hpp): its arrays re-ordered, cut to the first
// particles, and one particle's whole state as a row of doubles (what moves with it to another rank).
#include <catch2/catch.hpp>
#include <cmath>
#include <cstring>

#include "step/particles.hpp"

using namespace gsdem;

namespace {
Particles three() {
  Particles p;
  for (int k = 0; k < 3; ++k) {
    p.add(10 + k, k, 1e-3 * (k + 1), 0.5e-3 * (k + 1), 1e-6 * (k + 1), Eigen::Vector3d(k, 2 * k, 3 * k));
    p.v(k) = Eigen::Vector3d(-k, 0.5, 1);
    p.layer[k] = 5 - k;
  }
  return p;
}
}  // namespace

TEST_CASE("particles: a row is the whole state, and adding it back gives the particle again", "[particles]") {
  Particles p = three();
  // id, class, radius, core radius, mass, 1/m, 1/I, layer: 8 scalars; 6 vectors of 3.
  CHECK(Particles::row_doubles() == 8 + 6 * 3);
  std::vector<double> row;
  p.append_row(2, row);
  p.append_row(0, row);
  REQUIRE(row.size() == 2 * Particles::row_doubles());
  Particles q;
  std::size_t at = q.add_row(row, 0);
  at = q.add_row(row, at);
  CHECK(at == row.size());
  REQUIRE(q.size() == 2);
  CHECK(q.id == std::vector<std::int64_t>{12, 10});
  CHECK(q.cls == std::vector<int>{2, 0});
  CHECK(q.layer == std::vector<int>{3, 5});
  CHECK(q.radius[0] == p.radius[2]);
  CHECK(q.inv_inertia[1] == p.inv_inertia[0]);
  CHECK(q.x(0) == p.x(2));
  CHECK(q.v(0) == p.v(2));
  CHECK(q.initial_pos == std::vector<double>{2, 4, 6, 0, 0, 0});
}

TEST_CASE("particles: permute re-orders every array, a shorter order drops the rest; keep_first cuts", "[particles]") {
  Particles p = three();
  p.permute({2, 0});
  REQUIRE(p.size() == 2);
  CHECK(p.id == std::vector<std::int64_t>{12, 10});
  CHECK(p.pos == std::vector<double>{2, 4, 6, 0, 0, 0});
  CHECK(p.vel.size() == 6);
  p.keep_first(1);
  CHECK(p.id == std::vector<std::int64_t>{12});
  CHECK(p.pos.size() == 3);
  CHECK(p.layer == std::vector<int>{3});
  p.keep_first(5);  // more than it has: unchanged
  CHECK(p.size() == 1);
}

TEST_CASE("particles: a large bed is permuted on the threads, each array as one thread would", "[particles]") {
  // Beyond kThreadedFrom elements the threads share the gather and the copy back: a random order
  // of 100000 particles, and one that keeps 60000 of them, give every array's entry k from the
  // particle old_of_new[k] had.
  const int n = 100000;
  Particles p;
  for (int k = 0; k < n; ++k) p.add(k, k % 4, 1e-3, 0.9e-3, 1e-6, Eigen::Vector3d(k, -k, 0.5 * k));
  REQUIRE(n > Particles::kThreadedFrom);
  std::vector<int> order(n);
  for (int k = 0; k < n; ++k) order[k] = static_cast<int>((7919L * k + 13) % n);  // 7919 is prime: a permutation
  for (const int keep : {n, 60000}) {
    Particles q = p;
    const std::vector<int> old_of_new(order.begin(), order.begin() + keep);
    q.permute(old_of_new);
    REQUIRE(q.size() == static_cast<std::size_t>(keep));
    int wrong = 0;
    for (int k = 0; k < keep; ++k) {
      const int o = old_of_new[k];
      wrong += q.id[k] != o || q.cls[k] != o % 4 || q.x(k) != p.x(o) || q.pos.size() != 3u * keep;
    }
    CHECK(wrong == 0);
  }
}

TEST_CASE("particles: an array of nearly all zero rows is permuted as permute_array does, bit for bit", "[particles]") {
  // Rows of 9 doubles (three walls' springs), one in 50 not zero, one of them -0.0 only: the sparse
  // permutation moves those rows and leaves the array as the full gather leaves it, on one thread
  // and, beyond kThreadedFrom rows, on the threads.
  for (const int n : {1000, 100000}) {
    const int width = 9;
    std::vector<double> a(static_cast<std::size_t>(width) * n, 0.0);
    for (int k = 0; k < n; k += 50)
      for (int c = 0; c < width; ++c) a[width * k + c] = (c == k % width) ? 1e-3 * k + c : 0.0;
    a[width * 7 + 4] = -0.0;
    std::vector<int> old_of_new(n), new_of_old(n);
    for (int k = 0; k < n; ++k) old_of_new[k] = static_cast<int>((7919L * k + 13) % n);
    for (int k = 0; k < n; ++k) new_of_old[old_of_new[k]] = k;
    std::vector<double> full = a, sparse = a;
    Particles::permute_array(old_of_new, width, full);
    const double* memory = sparse.data();
    Particles::permute_sparse_rows(new_of_old, width, sparse);
    CHECK(sparse.data() == memory);
    REQUIRE(sparse.size() == full.size());
    CHECK(std::memcmp(sparse.data(), full.data(), full.size() * sizeof(double)) == 0);
    CHECK(std::signbit(sparse[width * new_of_old[7] + 4]));
  }
}
