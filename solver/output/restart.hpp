// Continuing a run from its checkpoints (gsdem run --restart DIR). Of every rank count that wrote
// checkpoints into DIR (one process, or R ranks: output/checkpoint.hpp), the newest step is taken:
//  - written on this rank count, the run goes on bit for bit (with the same threads per rank too);
//  - written on another (R ranks continued on R' or in one process, one process continued on R
//    ranks), each rank takes up the saved elements of old ranks j = rank, rank + R', ... with
//    their springs with the walls and with each other, kept by element ids, and sends them to
//    their columns' ranks (Simulation::from_pieces): the run goes on equal to the uninterrupted
//    one to round-off, as between thread counts.
// A checkpoint that does not read back whole is passed over for the one before it (on every rank
// alike).
#pragma once
#include <memory>

#include "output/run_directory.hpp"
#include "parallel/communicator.hpp"
#include "scene/scene.hpp"
#include "step/rank_exchange.hpp"
#include "step/simulation.hpp"

namespace gsdem {

// A run continued: the simulation, then its outputs.
struct Continued {
  std::unique_ptr<Simulation> sim;
  std::unique_ptr<RunDirectory> out;
};

// The run of scene.output_dir continued on the ranks of `world` (`exchange` their columns: null in
// one process). Says on stderr which checkpoint it continues from (unless quiet) and what it
// passed over.
Continued continue_run(const Communicator& world, const Scene& scene, RankExchange* exchange, bool quiet);

}  // namespace gsdem
