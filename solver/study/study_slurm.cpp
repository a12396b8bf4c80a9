#include "study/study_slurm.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "study/study_runner.hpp"

namespace gsdem {

namespace fs = std::filesystem;

bool fits_sbatch_line(const std::string& value) { return value.find_first_of(" \t\n'\"\\") == std::string::npos; }

namespace {
std::string directive(const std::string& value, const std::string& what) {
  if (!fits_sbatch_line(value))
    throw std::invalid_argument("a Slurm script's #SBATCH lines cannot hold spaces or quotes, as " + what + " '" +
                                value + "' does: give the study a directory (-o) and name without them");
  return value;
}
}  // namespace

std::string slurm_script(const Study& study, const std::string& gsdem) {
  const std::string source = fs::absolute(study.source).lexically_normal().string();
  const std::string directory = fs::absolute(study.directory).lexically_normal().string();
  std::ostringstream s;
  s << "#!/bin/bash\n"
    << "# The " << study.runs.size() << " runs of study " << study.name << " (" << source << ") as a Slurm job array,\n"
    << "# one array task per run. A task skips a run that has finished and continues one that was\n"
    << "# stopped or killed from its checkpoint: submit again after a time limit or a failure.\n"
    << "#   submit:    sbatch " << shell_line({directory + "/slurm.sh"}) << "\n"
    << "#   aggregate: " << shell_line({"gsdem", "study", "collect", source, "-o", directory}) << "\n"
    << "#SBATCH --job-name=" << directive("gsdem-" + study.name, "the job's name") << "\n"
    << "#SBATCH --array=0-" << study.runs.size() - 1 << "\n"
    << "#SBATCH --ntasks=" << study.ranks_per_run << "\n"
    << "#SBATCH --cpus-per-task=" << study.threads_per_run << "\n"
    << "#SBATCH --output=" << directive(directory + "/slurm-%A_%a.log", "the log's path") << "\n";
  for (const auto& [option, value] : study.slurm_options) s << "#SBATCH --" << option << "=" << value << "\n";
  s << "# Task K runs the study's run K:\n";
  for (std::size_t k = 0; k < study.runs.size(); ++k) s << "#   " << k << "  " << study.runs[k].label << "\n";
  s << "set -eu\n"
    << "exec " << shell_line({gsdem, "study", "task", source}) << " \"${SLURM_ARRAY_TASK_ID:?set by sbatch: the run to run}\" "
    << shell_line({"-o", directory}) << "\n";
  return s.str();
}

std::string write_slurm_script(const Study& study, const std::string& gsdem) {
  fs::create_directories(study.directory);
  const fs::path path = fs::path(study.directory) / "slurm.sh";
  const fs::path partial = path.string() + ".partial";
  {
    std::ofstream out(partial);
    out << slurm_script(study, gsdem);
    out.close();
    if (!out) throw std::runtime_error("cannot write " + partial.string());
  }
  fs::permissions(partial, fs::perms::owner_exec | fs::perms::group_exec | fs::perms::others_exec, fs::perm_options::add);
  fs::rename(partial, path);
  return path.string();
}

}  // namespace gsdem
