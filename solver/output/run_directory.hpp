// The run directory of the output contract: scene.yaml (the resolved scene), particles.pvd,
// walls.pvd, history.csv and run.json, written as the run goes, and the checkpoints a run continues
// from (output/checkpoint.hpp). run.json is written when the run
// starts (status "running") and rewritten at the end ("finished" or "failed" with the error). So
// that the last rewrite succeeds on a full disk, the run keeps a small reserve file until then.
#pragma once
#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "output/checkpoint.hpp"
#include "output/history_csv.hpp"
#include "output/output_vtk.hpp"
#include "output/progress.hpp"
#include "output/stop_signal.hpp"
#include "parallel/communicator.hpp"
#include "step/simulation.hpp"

namespace gsdem {

nlohmann::json yaml_to_json(const YAML::Node& node);

// A run directory's run.json read back; null when there is none or it does not parse (a run killed
// while it was rewritten).
nlohmann::json read_run_json(const std::string& dir);
nlohmann::json element_table_json(const std::vector<ElementClass>& classes);

// Holds DIR/.gsdem.lock (an flock) while a run writes DIR, so a second run into the same directory
// is refused instead of both corrupting each other's files. Creates DIR. Released at destruction or
// when the process ends, however it ends. With `clear`, removes every other file of DIR once it
// holds the lock (an earlier run's, replaced by --overwrite).
class DirectoryLock {
 public:
  explicit DirectoryLock(const std::string& dir, bool clear = false);
  ~DirectoryLock();
  DirectoryLock(const DirectoryLock&) = delete;
  DirectoryLock& operator=(const DirectoryLock&) = delete;

 private:
  int fd_ = -1;
};

class RunDirectory : public RunObserver {
 public:
  // A new or empty `dir`; with `overwrite`, also an earlier run's directory, cleared first. Any
  // other directory with files in it is refused before anything is written.
  //
  // A run on several ranks has one on each rank: the first rank's holds the lock and writes the
  // run's files as above, each other rank's only its pieces of the particles' snapshots
  // (PvdSeries), once the first rank's exists. The hooks are called on every rank at the same
  // steps; those that need the whole bed (the walls' loads, the layers) exchange with the ranks.
  RunDirectory(const std::string& dir, const Simulation& sim, bool quiet, bool overwrite,
               const Communicator& ranks = {});
  // Continues the run of `dir` from checkpoint `from`, whose simulation state `saved` has been
  // read (Simulation(scene, saved)): history.csv and the .pvd series are cut back to what they
  // held at the checkpoint, and run.json records the restart.
  RunDirectory(const std::string& dir, const Simulation& sim, bool quiet, const Checkpoint& from, StateReader& saved,
               const Communicator& ranks = {});
  void on_sample(const Simulation& sim, const Sample& s) override;
  void on_snapshot(const Simulation& sim, const Sample& s) override;
  void on_phase_end(const Simulation& sim, const Sample& s) override;
  // Writes a checkpoint every output.checkpoint_every_s; when a signal asked the run to stop,
  // writes one and throws RunStopped. On several ranks, a signal on any rank stops every rank,
  // agreed once every kSignalPollSteps steps, each with its checkpoint.
  void on_resumable(const Simulation& sim) override;
  // Writes the final run.json (and, for a finished run with checkpoints, a last checkpoint);
  // `error` empty for a finished run. On several ranks every rank calls it (an error every rank
  // agreed on: step/guards.hpp's), or failed_alone on one rank.
  void finish(const Simulation& sim, const std::string& error = "");
  // On a rank of several, an error this rank alone met: run.json says so (on the first rank) and
  // nothing is asked of the other ranks, which the caller then ends.
  void failed_alone(const Simulation& sim, const std::string& error);
  static constexpr long kSignalPollSteps = 64;
  // The run was stopped by a signal at the checkpoint on_resumable wrote: run.json says so.
  void stopped(const Simulation& sim, const RunStopped& why);
  const std::string& dir() const { return dir_; }

 private:
  nlohmann::json summary(const Simulation& sim, const std::string& status) const;
  // The outputs' part of a checkpoint: the files' extent, then the record.
  void save_state(StateWriter& out) const;
  std::string checkpoint(const Simulation& sim);  // writes one; returns its path
  void write_run_json(const Simulation& sim, const std::string& status, const nlohmann::json& extra = {});
  // A snapshot of sample s, unless one of that time is on disk already.
  void snapshot_unless_written(const Simulation& sim, const Sample& s);
  void print_new_warnings(const Simulation& sim);  // on stderr, even when quiet: they are rare
  // The elements and ghosts of each rank now, for run.json (a gather: every rank calls it).
  void gather_ranks(const Simulation& sim);
  Piece piece() const { return {ranks_.rank(), ranks_.size()}; }
  Communicator ranks_;
  std::string dir_;
  std::unique_ptr<DirectoryLock> lock_;  // before any file of the directory is opened (the first rank's)
  std::unique_ptr<HistoryCsv> history_;  // the first rank's
  std::unique_ptr<PvdSeries> particles_, walls_;
  Progress progress_;
  std::uint32_t scene_checksum_;
  // What run.json is made from besides the simulation: saved in checkpoints with it.
  struct Record {
    Sample last{};
    double void_after_fill = -1;
    double fill_mean_surface_m = 0, void_by_mean_surface = 0;
    std::uint64_t warnings_printed = 0;
    double next_checkpoint_s = 0;
    std::string restarts = "[]";  // run.json's list of the restarts so far (JSON)
    // Wall-clock and CPU time of the processes before this one (up to the checkpoint each continued).
    double earlier_wall_s = 0, earlier_cpu_s = 0;
    template <class Archive>
    void archive(Archive& a) {
      a(last, void_after_fill, fill_mean_surface_m, void_by_mean_surface, warnings_printed, next_checkpoint_s, restarts,
        earlier_wall_s, earlier_cpu_s);
    }
  } record_;
  std::string newest_checkpoint_;  // relative to dir_
  double last_snapshot_s_ = -1;    // the time of the last snapshot written (-1: none yet)
  nlohmann::json ranks_json_;      // run.json's "ranks" of a run on several
};

}  // namespace gsdem
