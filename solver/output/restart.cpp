#include "output/restart.hpp"

#include <omp.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "output/checkpoint.hpp"
#include "parallel/column_exchange.hpp"

namespace gsdem {

namespace {

std::string on_ranks(int ranks) { return ranks == 1 ? "in one process" : "on " + std::to_string(ranks) + " ranks"; }

// Opens a continued run's outputs with `open`, the first rank's first (it cuts the files back),
// unless the first rank finds that the checkpoint is not of the run's outputs (a copy from another
// run of the scene: ForeignHistory). Then every rank gets its message, said by the first rank,
// and the caller takes an older checkpoint.
std::string open_outputs(const Communicator& world, const std::function<void()>& open) {
  std::string foreign;
  on_every_rank(world, [&] {
    if (!world.is_root()) return;
    try {
      open();
    } catch (const ForeignHistory& e) {
      foreign = e.what();
    }
  });
  foreign = world.first_message(foreign);
  if (foreign.empty()) {
    on_every_rank(world, [&] {
      if (!world.is_root()) open();
    });
  } else if (world.is_root()) {
    std::fprintf(stderr, "gsdem: warning: %s; an older one is used\n", foreign.c_str());
  }
  return foreign;
}

// One process, from the checkpoints it wrote: the newest that reads back whole and was written
// after the rows history.csv holds (one copied in from another run of the same scene was not).
Continued continue_one_process(const Scene& scene, bool quiet) {
  const std::string& dir = scene.output_dir;
  Continued run;
  Checkpoint c;
  for (long long at_most = -1; !run.out;) {
    std::vector<std::string> skipped;
    c = newest_checkpoint(dir, scene_checksum(scene), skipped, {}, at_most);
    for (const std::string& s : skipped) std::fprintf(stderr, "gsdem: warning: %s; an older one is used\n", s.c_str());
    StateReader saved(c.state.data(), c.state.size());
    try {
      run.sim = std::make_unique<Simulation>(scene, saved);
    } catch (const StateReadError& e) {
      throw CheckpointError("checkpoint " + c.path + " does not read back as a state of this scene: " + e.what());
    }
    if (!open_outputs({}, [&] { run.out = std::make_unique<RunDirectory>(dir, *run.sim, quiet, c, saved); }).empty())
      at_most = c.header.step - 1;
  }
  if (c.header.threads != static_cast<std::uint32_t>(omp_get_max_threads()))
    std::fprintf(stderr,
                 "gsdem: warning: the checkpoint was written by a run on %u threads; on %d the run continues, equal "
                 "to the uninterrupted one only to round-off (bit for bit with --threads %u)\n",
                 c.header.threads, omp_get_max_threads(), c.header.threads);
  if (!quiet)
    std::fprintf(stderr, "gsdem: continuing %s from %s (%.6g s simulated, step %lld)\n", dir.c_str(), c.path.c_str(),
                 c.header.time_s, static_cast<long long>(c.header.step));
  return run;
}

// Several ranks, from the checkpoints this rank count wrote: each rank's newest whole one, until
// they are of one step (a rank whose newest is damaged takes its older one, and so do the others).
Continued continue_same_ranks(const Communicator& world, const Scene& scene, RankExchange& exchange, bool quiet) {
  const Piece piece{world.rank(), world.size()};
  Checkpoint c;
  Continued run;
  for (long long at_most = -1; !run.out;) {
    std::vector<std::string> skipped;
    for (;;) {
      on_every_rank(world, [&] {
        skipped.clear();
        c = newest_checkpoint(scene.output_dir, scene_checksum(scene), skipped, piece, at_most);
      });
      const long long agreed = std::llround(-world.max(-static_cast<double>(c.header.step)));
      if (!world.any(c.header.step != agreed)) break;
      at_most = agreed;
    }
    for (const std::string& s : skipped)
      std::fprintf(stderr, "gsdem: rank %d: warning: %s; an older one is used\n", world.rank(), s.c_str());
    StateReader saved(c.state.data(), c.state.size());
    run.sim = std::make_unique<Simulation>(scene, saved, exchange);
    if (!open_outputs(world, [&] {
          run.out = std::make_unique<RunDirectory>(scene.output_dir, *run.sim, quiet, c, saved, world);
        }).empty())
      at_most = c.header.step - 1;
  }
  if (world.is_root() && c.header.threads != static_cast<std::uint32_t>(omp_get_max_threads()))
    std::fprintf(stderr, "gsdem: warning: the checkpoints were written on %u threads per rank; on %d the run continues, "
                 "equal to the uninterrupted one only to round-off\n", c.header.threads, omp_get_max_threads());
  if (!quiet && world.is_root())
    std::fprintf(stderr, "gsdem: continuing %s on %d ranks from their checkpoints of step %lld (%.6g s simulated)\n",
                 scene.output_dir.c_str(), world.size(), static_cast<long long>(c.header.step), c.header.time_s);
  return run;
}

// From the checkpoints of a run on `ranks_before` ranks (1: one process) at one of `steps`
// (newest first): this rank takes up the elements of old ranks j = rank, rank + size, ...; a rank
// beyond the old count reads the first old rank's state for the run's clock alone.
Continued continue_other_ranks(const Communicator& world, const Scene& scene, RankExchange* exchange, bool quiet,
                               int ranks_before, const std::vector<long long>& steps) {
  const std::string& dir = scene.output_dir;
  std::vector<int> read;
  for (int j = world.rank(); j < ranks_before; j += world.size()) read.push_back(j);
  const bool clock_only = read.empty();
  if (clock_only) read.push_back(0);
  const auto piece_of = [&](int j) { return ranks_before == 1 ? Piece{} : Piece{j, ranks_before}; };
  std::vector<std::string> passed_over;
  for (const long long step : steps) {
    std::vector<Checkpoint> saved;
    std::string damaged;
    on_every_rank(world, [&] {
      try {
        for (const int j : read) saved.push_back(read_checkpoint_of(dir, piece_of(j), step, scene_checksum(scene)));
      } catch (const CheckpointOfAnotherScene&) {
        throw;
      } catch (const CheckpointError& e) {
        damaged = e.what();
      }
    });
    damaged = world.first_message(damaged);  // every rank passes over the step, the first rank says why
    if (!damaged.empty()) {
      passed_over.push_back(damaged);
      if (world.is_root()) std::fprintf(stderr, "gsdem: warning: %s; an older one is used\n", damaged.c_str());
      continue;
    }
    // Each old rank's state restored alone: with its exchange's (which of its elements were ghosts).
    std::vector<SavedColumn> columns(saved.size());
    std::vector<StateReader> readers;
    readers.reserve(saved.size());
    std::vector<Simulation> pieces;
    on_every_rank(world, [&] {
      for (std::size_t k = 0; k < saved.size(); ++k) {
        readers.emplace_back(saved[k].state.data(), saved[k].state.size());
        try {
          if (ranks_before == 1) pieces.emplace_back(scene, readers[k]);
          else pieces.emplace_back(scene, readers[k], columns[k]);
        } catch (const StateReadError& e) {
          throw CheckpointError("checkpoint " + saved[k].path + " does not read back as a state of this scene: " +
                                e.what());
        }
      }
    });
    Continued run;
    run.sim = Simulation::from_pieces(std::move(pieces), clock_only ? 1 : 0, exchange);
    const std::string foreign = open_outputs(world, [&] {
      run.out = std::make_unique<RunDirectory>(dir, *run.sim, quiet, saved.front(), readers.front(), world);
    });
    if (!foreign.empty()) {
      passed_over.push_back(foreign);
      continue;
    }
    if (!quiet && world.is_root())
      std::fprintf(stderr,
                   "gsdem: continuing %s %s from the checkpoints of step %lld (%.6g s simulated) written %s: from "
                   "the elements' state by id, equal to the uninterrupted run to round-off\n",
                   dir.c_str(), on_ranks(world.size()).c_str(), static_cast<long long>(step),
                   saved.front().header.time_s, on_ranks(ranks_before).c_str());
    return run;
  }
  std::string why;
  for (const std::string& s : passed_over) why += "; " + s;
  throw CheckpointError("run directory " + dir + " holds no checkpoint of its run " + on_ranks(ranks_before) +
                        " that reads back whole" + why);
}

}  // namespace

Continued continue_run(const Communicator& world, const Scene& scene, RankExchange* exchange, bool quiet) {
  // The rank count whose newest step is the newest (this one's among equals), chosen by the first
  // rank and taken by all: [ranks, steps newest first].
  std::vector<double> choice;
  if (world.is_root()) {
    const std::map<int, std::vector<long long>> steps = checkpoint_steps(scene.output_dir);
    int from = world.size();
    long long newest = -1;
    for (const auto& [ranks, of] : steps)
      if (of.front() > newest || (of.front() == newest && ranks == world.size())) {
        from = ranks;
        newest = of.front();
      }
    choice.push_back(from);
    if (from != world.size()) choice.insert(choice.end(), steps.at(from).begin(), steps.at(from).end());
  }
  choice = world.gather_all(choice);
  const int from = static_cast<int>(choice.front());
  if (from == world.size())  // also when there is none: newest_checkpoint says so
    return exchange ? continue_same_ranks(world, scene, *exchange, quiet) : continue_one_process(scene, quiet);
  const std::vector<long long> steps(choice.begin() + 1, choice.end());
  return continue_other_ranks(world, scene, exchange, quiet, from, steps);
}

}  // namespace gsdem
