// A study as a Slurm job array (gsdem study plan --slurm): one array task per run. Task K runs
// `gsdem study task STUDY.yaml K`, the study's run K as `gsdem study` runs it (skipped when it has
// finished, continued from its checkpoint when it was stopped or killed), so submitting the script
// again after a time limit or a node failure runs only what is left; `gsdem study collect`
// aggregates what the tasks ran (docs/studies.md, "On a cluster").
#pragma once
#include <string>

#include "study/study.hpp"

namespace gsdem {

// Whether a value can stand in an #SBATCH line: sbatch reads those without a shell, so a value
// there can hold no spaces or quotes.
bool fits_sbatch_line(const std::string& value);

// The batch script's text; `gsdem` is the program the tasks run (this one, as installed or built).
std::string slurm_script(const Study& study, const std::string& gsdem);
// Writes it to the study's directory as slurm.sh (whole or not at all) and returns its path.
std::string write_slurm_script(const Study& study, const std::string& gsdem);

}  // namespace gsdem
