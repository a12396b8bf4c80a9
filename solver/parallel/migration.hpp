// Migration: at each neighbour list build of a run on several ranks, every element that has moved
// into another rank's column goes there with its whole state, so each rank steps exactly the
// elements its column holds (docs/scale.md). Elements move sideways by a fraction of a diameter
// between builds, so nearly all that leave go to a neighbouring column.
#pragma once
#include <vector>

#include "parallel/columns.hpp"
#include "parallel/communicator.hpp"
#include "step/particles.hpp"
#include "step/rank_exchange.hpp"

namespace gsdem {

struct MigrationCount {
  long sent = 0, received = 0;
};

// Sends each of this rank's elements that `columns` gives to another rank there, with every array
// of its state (Particles::append_row) and its entries of `along`, and adds the elements sent here.
// The elements kept stay in their order; those that arrive follow, by sending rank, each rank's in
// its order. With `springs` (sorted by ids), each spring a leaving element is in goes with it, and
// those that come are merged in (a pair known on both sides keeps this rank's). Collective: every
// rank calls it at the same point.
MigrationCount migrate(Particles& p, const Columns& columns, const Communicator& comm,
                       const std::vector<PerElement>& along = {}, std::vector<PairSpring>* springs = nullptr);

}  // namespace gsdem
