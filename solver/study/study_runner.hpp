// Runs a study's runs as separate `gsdem run` processes, a few at a time, skipping those whose run
// directory already holds a finished run of the same resolved scene and continuing those that were
// stopped or killed from their checkpoint (a study is resumable, within a run too), and going on
// past a failed run (it is reported, with its error, at the end).
#pragma once
#include <ostream>
#include <string>
#include <vector>

#include "study/study.hpp"

namespace gsdem {

// The command line of one run: gsdem run SCENE --set ... -o DIR --overwrite --quiet --threads N,
// or with `restart` gsdem run SCENE --set ... --restart DIR --quiet --threads N; on several ranks
// after mpirun -np RANKS.
std::vector<std::string> run_command(const StudyRun& run, int threads, const std::string& gsdem, bool restart = false,
                                     int ranks = 1);
// The same as one line a shell reads back (arguments quoted where needed).
std::string shell_line(const std::vector<std::string>& argv);

// Whether run.run's directory holds a finished run (run.json) of exactly the scene this run
// resolves to.
bool finished_with_same_scene(const StudyRun& run);
// Whether it holds a run of that scene that was stopped (Ctrl-C, SIGTERM) or killed while running,
// with a checkpoint to continue from.
bool continuable(const StudyRun& run);

struct StudyOutcome {
  int done_before = 0, ran = 0;
  std::vector<std::pair<std::string, std::string>> failed;  // run label, its error
};

// Runs what is left of the study, up to `jobs` at once, printing a line per run and the ETA to
// `progress`. Each run's own output goes to a log beside its directory (DIR.log).
StudyOutcome run_study(const Study& study, int jobs, const std::string& gsdem, std::ostream& progress);

}  // namespace gsdem
