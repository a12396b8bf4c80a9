// Ghosts (solver/parallel/ghosts.hpp): each rank holds, after its own elements, a copy of exactly
// the other columns' elements within reach of its column, equal to its owner's in every array, and
// a refresh brings their motion up to date. On however many ranks the program was started on
// (ctest: 1, 2, 3 and 4, label mpi); collective, so CHECK, never REQUIRE.
#include <catch2/catch.hpp>

#include <algorithm>
#include <set>

#include "parallel/ghosts.hpp"
#include "parallel/migration.hpp"
#include "rank_cloud.hpp"

using namespace gsdem;
using namespace gsdem::test;

TEST_CASE("ghosts: the other columns' elements within reach, whole, refreshed with their motion", "[parallel][mpi]") {
  const Communicator world = Communicator::world();
  constexpr int n = 800;
  constexpr double reach_m = 0.008;
  const Particles whole = whole_cloud(n);
  const Columns columns(whole.pos, whole.id, world.size());
  Particles p;
  for (int id = world.rank(); id < n; id += world.size()) add_cloud_element(p, id);
  migrate(p, columns, world);
  const std::size_t own = p.size();
  Ghosts ghosts;
  ghosts.build(p, columns, reach_m, world);
  CHECK(ghosts.owned() == static_cast<int>(own));
  CHECK(static_cast<std::size_t>(ghosts.owned() + ghosts.count()) == p.size());

  // The ghosts expected from the whole cloud (Columns::ghosts: what `gsdem check --ranks` counts).
  std::set<std::int64_t> expected;
  for (int i : columns.ghosts(world.rank(), whole.pos, reach_m)) expected.insert(whole.id[i]);
  const std::set<std::int64_t> got(p.id.begin() + own, p.id.end());
  CHECK(got == expected);
  CHECK(got.size() == static_cast<std::size_t>(ghosts.count()));  // none twice
  int wrong = 0;
  for (std::size_t g = own; g < p.size(); ++g) wrong += !equals_cloud_element(p, g);
  CHECK(wrong == 0);
  // What each rank sends is what the others receive.
  CHECK(world.sum(ghosts.sent_per_refresh()) == world.sum(static_cast<long>(ghosts.count())));
  if (world.size() > 1) CHECK(world.sum(static_cast<long>(ghosts.count())) > 0);

  SECTION("a refresh: each ghost's position, velocity and spin as its owner's now, bit for bit") {
    // Each rank moves its own elements by their velocity for 1 ms and spins them up.
    for (std::size_t i = 0; i < own; ++i)
      for (int c = 0; c < 3; ++c) {
        p.pos[3 * i + c] += 1e-3 * p.vel[3 * i + c];
        p.vel[3 * i + c] *= 1.5;
        p.omega[3 * i + c] -= 7;
      }
    ghosts.refresh(p, world);
    int stale = 0;
    for (std::size_t g = own; g < p.size(); ++g) {
      Particles now;
      add_cloud_element(now, p.id[g]);
      for (int c = 0; c < 3; ++c) {
        stale += p.pos[3 * g + c] != now.pos[c] + 1e-3 * now.vel[c];
        stale += p.vel[3 * g + c] != now.vel[c] * 1.5;
        stale += p.omega[3 * g + c] != now.omega[c] - 7;
      }
    }
    CHECK(stale == 0);
  }

  SECTION("dropped, the rank keeps its own elements as they were") {
    ghosts.drop(p);
    CHECK(p.size() == own);
    int wrong_own = 0;
    for (std::size_t i = 0; i < own; ++i) wrong_own += !equals_cloud_element(p, i);
    CHECK(wrong_own == 0);
  }
}
