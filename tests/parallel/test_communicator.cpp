// The communicator the ranks exchange through (solver/parallel/communicator.hpp): its reductions
// and its exchange, on however many ranks the test program was started on (one without mpirun;
// ctest runs it on 2, 3 and 4 too: label mpi). Every case is collective: CHECK, never REQUIRE, so
// a failure on one rank does not leave the others waiting.
#include <catch2/catch.hpp>

#include <algorithm>

#include "parallel/communicator.hpp"

using namespace gsdem;

TEST_CASE("communicator: reductions give every rank the same result", "[parallel][mpi]") {
  const Communicator world = Communicator::world();
  const int R = world.size(), r = world.rank();
  CHECK(world.sum(r + 1.0) == R * (R + 1) / 2.0);
  CHECK(world.sum(static_cast<long>(r) * 1000000000L) == 1000000000L * R * (R - 1) / 2);
  CHECK(world.max(-1.0 * r) == 0.0);
  CHECK(world.min(-1.0 * r) == -(R - 1.0));
  CHECK(world.any(r == R - 1));
  CHECK_FALSE(world.any(r == R));
  const std::vector<double> all = world.gather_all(10.0 * r);
  REQUIRE(all.size() == static_cast<std::size_t>(R));
  for (int q = 0; q < R; ++q) CHECK(all[q] == 10.0 * q);
  // Rank q gives q + 1 values q: all of them, in rank order.
  std::vector<double> expected;
  for (int q = 0; q < R; ++q) expected.insert(expected.end(), q + 1, 1.0 * q);
  CHECK(world.gather_all(std::vector<double>(r + 1, 1.0 * r)) == expected);
}

TEST_CASE("communicator: the sum is in rank order, the same on every rank", "[parallel][mpi]") {
  // 1 + 1e-16 + 1e-16 + ...: added in rank order the small terms are lost one by one; in another
  // order they could add up first. Every rank must see the one rank-order result.
  const Communicator world = Communicator::world();
  const double value = world.rank() == 0 ? 1.0 : 1e-16;
  double in_order = 0;
  for (int q = 0; q < world.size(); ++q) in_order += q == 0 ? 1.0 : 1e-16;
  CHECK(world.sum(value) == in_order);
  CHECK(world.max(world.sum(value)) == world.min(world.sum(value)));
}

TEST_CASE("communicator: exchange delivers each rank's message to its rank, empty ones too", "[parallel][mpi]") {
  const Communicator world = Communicator::world();
  const int R = world.size(), r = world.rank();
  // Rank r sends rank q (r + q) % 3 values: r, q, r * q (some messages are empty).
  auto message = [](int from, int to) {
    std::vector<double> m{1.0 * from, 1.0 * to, 1.0 * from * to};
    m.resize((from + to) % 3);
    return m;
  };
  std::vector<std::vector<double>> to_rank(R);
  for (int q = 0; q < R; ++q) to_rank[q] = message(r, q);
  const std::vector<std::vector<double>> got = world.exchange(to_rank);
  REQUIRE(got.size() == static_cast<std::size_t>(R));
  for (int q = 0; q < R; ++q) CHECK(got[q] == message(q, r));
  CHECK_THROWS_AS(world.exchange(std::vector<std::vector<double>>(R + 1)), std::logic_error);
}

TEST_CASE("communicator: exchange between neighbours alone delivers what they sent, nothing else", "[parallel][mpi]") {
  const Communicator world = Communicator::world();
  const int R = world.size(), r = world.rank();
  // A ring: each rank's partners are the ranks before and after it (one neighbour on 2 ranks).
  std::vector<int> partners;
  for (int q : {(r + R - 1) % R, (r + 1) % R})
    if (q != r && std::find(partners.begin(), partners.end(), q) == partners.end()) partners.push_back(q);
  std::sort(partners.begin(), partners.end());
  auto message = [](int from, int to) {  // from + 1 values; from's own message to itself too
    return std::vector<double>(static_cast<std::size_t>(from + 1), 10.0 * from + to);
  };
  std::vector<std::vector<double>> to_rank(R);
  for (int q : partners) to_rank[q] = message(r, q);
  to_rank[r] = message(r, r);
  const std::vector<std::vector<double>> got = world.exchange(to_rank, partners);
  REQUIRE(got.size() == static_cast<std::size_t>(R));
  for (int q = 0; q < R; ++q) {
    const bool partner = std::find(partners.begin(), partners.end(), q) != partners.end();
    CHECK(got[q] == (partner || q == r ? message(q, r) : std::vector<double>{}));
  }
  // A message to a rank that is not a partner is a mistake, said before anything is sent.
  if (R > 3) {
    std::vector<std::vector<double>> stray(R);
    stray[(r + 2) % R] = {1.0};
    CHECK_THROWS_AS(world.exchange(stray, partners), std::logic_error);
  }
}

TEST_CASE("communicator: the first rank's message that is not empty reaches every rank", "[parallel][mpi]") {
  const Communicator world = Communicator::world();
  const int R = world.size(), r = world.rank();
  CHECK(world.first_message("").empty());
  // The last rank alone finds something: every rank gets its words, whole.
  const std::string last = "element " + std::to_string(R - 1) + " left the flask \xc2\xb0";
  CHECK(world.first_message(r == R - 1 ? last : "") == last);
  // Every rank from the middle on finds something: the first of them, in rank order, is said.
  const int from = R / 2;
  CHECK(world.first_message(r >= from ? "rank " + std::to_string(r) : std::string()) == "rank " + std::to_string(from));
}
