// A study: a set of runs of scenes with overrides (cases, each swept over lists of values, seeds
// among them), each run an ordinary run directory under the study's; the runs that differ only in
// their seed form a group, which the aggregates average over (study_aggregate.hpp).
//
// A study file (docs/studies.md):
//   name: friction                         # the study's name (default: the file's)
//   scene: ../tiny-squeeze.yaml            # every case's scene, relative to this file
//   set: {output.every_s: 0.05}            # --set overrides for every run
//   sweep: {seed: [1, 2, 3]}               # every combination of these lists, for every case
//   cases:                                 # optional: one case named after the scene by default
//     - {name: mu-0.3, set: {material.friction: 0.3}}
//     - {name: silica, scene: ../squeeze-silica-1017.yaml}
//   threads_per_run: 1
//   ranks_per_run: 1                       # MPI ranks of each run (mpirun -np R gsdem run ...)
//   output: {directory: out/studies/friction}
//   pressures_Pa: [2.0e4, 5.0e4, ...]     # where void fraction is reported (default: a log grid)
//   reference: fine                        # optional: a group every group is measured against
//                                          # (accuracy.csv: study_accuracy.hpp)
//   slurm: {time: "02:00:00", partition: x} # optional: sbatch options of `study plan --slurm`
#pragma once
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

namespace gsdem {

// A study of more runs is a typo (lists multiplied beyond reason): load_study refuses it.
constexpr std::size_t kMaxStudyRuns = 10000;

struct StudyRun {
  std::string group;                   // the case and its swept values but the seed ("mu-0.3")
  std::string label;                   // the run within the study ("mu-0.3/seed-2")
  std::string directory;               // its run directory
  std::string scene_path;              // as given, resolved against the study file's folder
  std::vector<std::string> overrides;  // key=value: the study's set, the case's set, the sweep's values
  int elements = 0;                    // of its scene: what the runner's ETA weighs runs by
};

struct Study {
  std::string source;     // the study file
  std::string name;
  std::string directory;  // where the runs and the aggregates go
  int threads_per_run = 1;
  int ranks_per_run = 1;  // each run on this many MPI ranks (of threads_per_run threads each)
  int cores_per_run() const { return threads_per_run * ranks_per_run; }
  std::vector<double> pressures_Pa;  // plate pressures at which the void fraction is reported
  std::string reference;             // the group the others' accuracy is measured against, or empty
  // sbatch options for each run's array task (study_slurm.hpp): name without "--", value.
  std::vector<std::pair<std::string, std::string>> slurm_options;
  std::vector<StudyRun> runs;
};

// The default grid: 12 plate pressures from 0.02 to 0.98 MPa, evenly spaced in log P.
std::vector<double> default_pressure_grid_Pa();

// Reads and expands a study file; `out_dir` (if not empty) replaces output.directory. Every run's
// scene is loaded with its overrides, so a study that cannot run (an unknown key, an empty sweep, a
// missing scene, a value a scene refuses) stops here, before any run, naming the key.
Study load_study(const std::string& path, const std::string& out_dir = "");

}  // namespace gsdem
