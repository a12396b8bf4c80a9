// Runs a study's runs as separate `gsdem run` processes, a few at a time, skipping those whose run
// directory already holds a finished run of the same resolved scene (a study is resumable), and
// going on past a failed run (it is reported, with its error, at the end).
#pragma once
#include <ostream>
#include <string>
#include <vector>

#include "study/study.hpp"

namespace gsdem {

// The command line of one run: gsdem run SCENE --set ... -o DIR --quiet --threads N.
std::vector<std::string> run_command(const StudyRun& run, int threads, const std::string& gsdem);
// The same as one line a shell reads back (arguments quoted where needed).
std::string shell_line(const std::vector<std::string>& argv);

// Whether run.run's directory holds a finished run (run.json) of exactly the scene this run
// resolves to.
bool finished_with_same_scene(const StudyRun& run);

struct StudyOutcome {
  int done_before = 0, ran = 0;
  std::vector<std::pair<std::string, std::string>> failed;  // run label, its error
};

// Runs what is left of the study, up to `jobs` at once, printing a line per run and the ETA to
// `progress`. Each run's own output goes to a log beside its directory (DIR.log).
StudyOutcome run_study(const Study& study, int jobs, const std::string& gsdem, std::ostream& progress);

}  // namespace gsdem
