// Migration (solver/parallel/migration.hpp): after it, each rank holds exactly the elements its
// column owns, every id once over the ranks, each with its whole state. On however many ranks the
// program was started on (ctest: 1, 2, 3 and 4, label mpi); collective, so CHECK, never REQUIRE.
#include <catch2/catch.hpp>

#include <algorithm>

#include "parallel/migration.hpp"
#include "rank_cloud.hpp"

using namespace gsdem;
using namespace gsdem::test;

namespace {
// Every id of the ranks' elements, gathered on every rank, sorted.
std::vector<double> all_ids(const Particles& p, const Communicator& world) {
  std::vector<double> all = world.gather_all(std::vector<double>(p.id.begin(), p.id.end()));
  std::sort(all.begin(), all.end());
  return all;
}
}  // namespace

TEST_CASE("migration: each element goes to its column's rank, whole, every id once", "[parallel][mpi]") {
  const Communicator world = Communicator::world();
  constexpr int n = 600;
  const Particles whole = whole_cloud(n);
  const Columns columns(whole.pos, whole.id, world.size());
  // Dealt by id, not by position: nearly every element is on the wrong rank at first.
  Particles p;
  std::vector<double> springs;  // a per-element array of width 2 that travels along: id, -id
  for (int id = world.rank(); id < n; id += world.size()) {
    add_cloud_element(p, id);
    springs.insert(springs.end(), {1.0 * id, -1.0 * id});
  }
  const long dealt = static_cast<long>(p.size());
  const MigrationCount moved = migrate(p, columns, world, {{&springs, 2}});
  CHECK(world.sum(moved.sent) == world.sum(moved.received));
  CHECK(static_cast<long>(p.size()) == dealt - moved.sent + moved.received);
  if (world.size() > 1) CHECK(moved.sent > 0);
  CHECK(world.sum(static_cast<long>(p.size())) == n);
  std::vector<double> expected(n);
  for (int id = 0; id < n; ++id) expected[id] = id;
  CHECK(all_ids(p, world) == expected);
  int wrong_owner = 0, wrong_state = 0, wrong_spring = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    wrong_owner += columns.owner(p.pos[3 * i], p.pos[3 * i + 1]) != world.rank();
    wrong_state += !equals_cloud_element(p, i);
    wrong_spring += springs[2 * i] != p.id[i] || springs[2 * i + 1] != -p.id[i];
  }
  CHECK(wrong_owner == 0);
  CHECK(wrong_state == 0);
  CHECK(wrong_spring == 0);
  CHECK(springs.size() == 2 * p.size());
  // The columns hold equal counts of this cloud (they were cut from it).
  CHECK(world.max(static_cast<double>(p.size())) - world.min(static_cast<double>(p.size())) <= 1);

  SECTION("the elements move 15 mm in x: those that crossed a face move on, the others stay in order") {
    std::vector<std::int64_t> before(p.id);
    for (std::size_t i = 0; i < p.size(); ++i) p.pos[3 * i] += 0.015;
    std::vector<std::int64_t> staying;
    for (std::size_t i = 0; i < p.size(); ++i)
      if (columns.owner(p.pos[3 * i], p.pos[3 * i + 1]) == world.rank()) staying.push_back(p.id[i]);
    migrate(p, columns, world);
    CHECK(all_ids(p, world) == expected);
    CHECK(std::vector<std::int64_t>(p.id.begin(), p.id.begin() + std::min(p.size(), staying.size())) == staying);
    int wrong = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
      wrong += columns.owner(p.pos[3 * i], p.pos[3 * i + 1]) != world.rank();
      wrong += !equals_cloud_element(p, i, 0.015);
    }
    CHECK(wrong == 0);
  }
}

TEST_CASE("migration: columns for another rank count are refused", "[parallel][mpi]") {
  const Communicator world = Communicator::world();
  Particles p = whole_cloud(10);
  const Columns columns(p.pos, p.id, world.size() + 1);
  CHECK_THROWS_AS(migrate(p, columns, world), std::logic_error);
}
