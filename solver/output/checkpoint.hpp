// Checkpoints: the whole state of a run, written as it goes (output.checkpoint_every_s, at the end,
// and when the run is stopped by SIGINT or SIGTERM), from which `gsdem run SCENE --restart DIR`
// continues bit for bit. They are DIR/checkpoints/checkpoint_STEP.gsdc; the two newest are kept.
// A run on R ranks writes one per rank at each step it saves, DIR/checkpoints/rank_K_of_R/.
// Each is written to a temporary file, synced and renamed, so a run killed at any moment leaves the
// previous checkpoint whole.
//
// A file (little-endian, as this machine writes it):
//   "GSDEMCKP" | u32 format version | u32 threads | u64 elements | u32 scene checksum |
//   i64 step | f64 time_s | u64 state bytes | state (step/state_archive.hpp) | u32 CRC-32 (zlib)
//   of every byte before it.
#pragma once
#include <cstdint>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "output/piece.hpp"

namespace gsdem {

struct Scene;

// Raised with the version's layout changes: an older checkpoint is refused, not misread.
// 4: a rank's columns (they move when rebalanced); 5: its ghosts' neighbouring ranks; 6: the
// neighbour list's common shift
constexpr std::uint32_t kCheckpointVersion = 6;

class CheckpointError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A whole checkpoint of another scene than the one given: not a damaged file an older one replaces.
class CheckpointOfAnotherScene : public CheckpointError {
 public:
  using CheckpointError::CheckpointError;
};

struct CheckpointHeader {
  std::uint32_t version = kCheckpointVersion;
  std::uint32_t threads = 0;  // the run's thread count: bit for bit only with the same
  std::uint64_t elements = 0;
  std::uint32_t scene_checksum = 0;
  std::int64_t step = 0;
  double time_s = 0;
};

struct Checkpoint {
  std::string path;
  CheckpointHeader header;
  int ranks = 1;  // the rank count of the run that wrote it (1: a run in one process)
  std::string state;  // the simulation's, then the run directory's (StateWriter bytes)
};

// CRC-32 of the resolved scene, except the keys that do not change what the run computes or writes
// (where it is written, how often it is checkpointed, the Catalyst scripts).
std::uint32_t scene_checksum(const Scene& s);

// Writes a checkpoint into RUN_DIR/checkpoints (this rank's directory there, on several) and removes
// all but the two newest; returns its path. A failure (a full disk) removes the temporary file and
// leaves the earlier checkpoints.
std::string write_checkpoint(const std::string& run_dir, const CheckpointHeader& header, const std::string& state,
                             Piece piece = {});

// Reads one checkpoint; refuses (CheckpointError naming the file) one that is not a gsdem
// checkpoint, of another format version, cut short or damaged (its checksum).
Checkpoint read_checkpoint(const std::string& path);

// The newest checkpoint of RUN_DIR (this rank's, on several) that reads back whole, of a step up to
// `at_most_step`; the damaged ones newer than it are named in `skipped`. Refuses a run without one
// and a checkpoint of another scene.
Checkpoint newest_checkpoint(const std::string& run_dir, std::uint32_t scene_checksum, std::vector<std::string>& skipped,
                             Piece piece = {}, long long at_most_step = -1);

// For each rank count that wrote checkpoints into RUN_DIR (1: a run in one process), the steps that
// every one of its ranks has a checkpoint file of, newest first (whole or not: reading tells).
std::map<int, std::vector<long long>> checkpoint_steps(const std::string& run_dir);

// The checkpoint of `step` that rank piece.rank of a run on piece.count ranks wrote into RUN_DIR,
// read whole and of this scene (refused as newest_checkpoint refuses).
Checkpoint read_checkpoint_of(const std::string& run_dir, Piece piece, long long step, std::uint32_t scene_checksum);

// Whether RUN_DIR holds a checkpoint file (whole or not: newest_checkpoint tells), its own or its
// ranks'.
bool has_checkpoint(const std::string& run_dir);

// Syncs a file written before (the outputs a checkpoint refers to must be on disk before it is).
void sync_file(const std::string& path);

}  // namespace gsdem
