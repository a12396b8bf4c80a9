// A study as a Slurm job array (solver/study/study_slurm.hpp): the batch script's text, the sbatch
// options a study file may add, and the script's tasks run here by hand, one run each, resumable.
#include <catch2/catch.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "study/study.hpp"
#include "study/study_aggregate.hpp"
#include "parallel/communicator.hpp"
#include "study/study_runner.hpp"
#include "study/study_slurm.hpp"
#include "support.hpp"

using namespace gsdem;
using Catch::Matchers::Contains;
namespace fs = std::filesystem;

namespace {
// A study file of tiny-squeeze over `seeds` seeds, with `extra` lines.
std::string write_study(const std::string& name, int seeds, const std::string& extra = "") {
  const std::string path = name + ".yaml";
  std::ofstream f(path);
  f << "name: " << name << "\nscene: " << test::example("tiny-squeeze.yaml") << "\nset: {output.every_s: 0.1}\nsweep: {seed: [";
  for (int s = 1; s <= seeds; ++s) f << (s > 1 ? ", " : "") << s;
  f << "]}\noutput: {directory: " << name << "}\n" << extra;
  return path;
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}
}  // namespace

TEST_CASE("the Slurm script: one array task per run, the study's cores, its sbatch options before any command", "[study]") {
  const Study study = load_study(write_study("slurm_text", 3, "threads_per_run: 2\nslurm: {time: \"00:10:00\", partition: debug}\n"));
  const std::string script = slurm_script(study, "/opt/gsdem/bin/gsdem");
  const std::string dir = fs::absolute("slurm_text").lexically_normal().string();
  const std::string source = fs::absolute("slurm_text.yaml").lexically_normal().string();
  CHECK_THAT(script, Contains("#SBATCH --array=0-2\n") && Contains("#SBATCH --cpus-per-task=2\n") &&
                         Contains("#SBATCH --ntasks=1\n") && Contains("#SBATCH --job-name=gsdem-slurm_text\n") &&
                         Contains("#SBATCH --time=00:10:00\n") && Contains("#SBATCH --partition=debug\n") &&
                         Contains("#SBATCH --output=" + dir + "/slurm-%A_%a.log\n"));
  // Each task's run, named in the study's order.
  CHECK_THAT(script, Contains("#   0  tiny-squeeze/seed-1\n") && Contains("#   2  tiny-squeeze/seed-3\n"));
  CHECK_THAT(script, Contains("exec /opt/gsdem/bin/gsdem study task " + source +
                              " \"${SLURM_ARRAY_TASK_ID:?set by sbatch: the run to run}\" -o " + dir + "\n"));
  // sbatch reads directives up to the first line that is not a comment: all of them come before it.
  const std::vector<std::string> lines = lines_of(script);
  REQUIRE(lines[0] == "#!/bin/bash");
  std::size_t first_command = 0, last_directive = 0;
  for (std::size_t k = 0; k < lines.size(); ++k) {
    if (lines[k].rfind("#SBATCH", 0) == 0) last_directive = k;
    if (!first_command && !lines[k].empty() && lines[k][0] != '#') first_command = k;
  }
  CHECK(last_directive < first_command);
  CHECK(lines[first_command] == "set -eu");
}

TEST_CASE("a study's sbatch options: long names, single values, not those gsdem sets", "[study]") {
  CHECK_THROWS_WITH(load_study(write_study("slurm_bad", 1, "slurm: {array: 0-9}\n")),
                    Contains("slurm.array") && Contains("set by gsdem"));
  CHECK_THROWS_WITH(load_study(write_study("slurm_bad", 1, "slurm: {cpus-per-task: 4}\n")),
                    Contains("slurm.cpus-per-task") && Contains("threads_per_run"));
  CHECK_THROWS_WITH(load_study(write_study("slurm_bad", 1, "slurm: {--time: 1}\n")),
                    Contains("slurm.--time") && Contains("without the dashes"));
  CHECK_THROWS_WITH(load_study(write_study("slurm_bad", 1, "slurm: {mem: [1, 2]}\n")),
                    Contains("slurm.mem") && Contains("single value"));
  CHECK_THROWS_WITH(load_study(write_study("slurm_bad", 1, "slurm: [time]\n")), Contains("slurm") && Contains("mapping"));
}

TEST_CASE("the Slurm script's tasks run here one by one: each its run, a finished one skipped, then collected", "[study][hard]") {
  const std::string gsdem = test::gsdem_program();
  fs::remove_all("slurm_tasks");
  const Study study = load_study(write_study("slurm_tasks", 2));
  const std::string script = write_slurm_script(study, gsdem);
  CHECK(script == "slurm_tasks/slurm.sh");
  CHECK((fs::status(script).permissions() & fs::perms::owner_exec) != fs::perms::none);
  const auto task = [&](const std::string& k) {
    return std::system(("SLURM_ARRAY_TASK_ID=" + k + " bash " + script + " > slurm_tasks_" + k + ".out 2>&1").c_str());
  };
  const auto output = [](const std::string& k) {
    std::ifstream in("slurm_tasks_" + k + ".out");
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  };
  REQUIRE(task("0") == 0);
  CHECK_THAT(output("0"), Contains("1 runs, 0 finished earlier, 1 to run") && Contains("tiny-squeeze/seed-1 finished"));
  CHECK_FALSE(fs::exists(study.runs[1].directory + "/run.json"));  // task 0 ran run 0 only
  REQUIRE(task("1") == 0);
  const std::vector<RunResult> runs = collect_study(study);
  REQUIRE(runs.size() == 2);
  CHECK(runs[0].status == "finished");
  CHECK(runs[1].status == "finished");
  // Submitted again: a finished run is not run again.
  const auto written = fs::last_write_time(study.runs[0].directory + "/history.csv");
  REQUIRE(task("0") == 0);
  CHECK_THAT(output("0"), Contains("1 finished earlier, 0 to run"));
  CHECK(fs::last_write_time(study.runs[0].directory + "/history.csv") == written);
  // A task the study has no run for, and the script outside sbatch.
  CHECK(task("2") != 0);
  CHECK_THAT(output("2"), Contains("no run '2'") && Contains("runs are 0 to 1"));
  CHECK(std::system(("bash " + script + " > slurm_tasks_none.out 2>&1").c_str()) != 0);
}

TEST_CASE("a study's runs on several ranks: mpirun -np R for each, R tasks of T cores in the Slurm script", "[study]") {
  const std::string path = write_study("slurm_ranks", 2, "threads_per_run: 2\nranks_per_run: 3\n");
  if (!built_with_mpi()) {
    CHECK_THROWS_WITH(load_study(path), Contains("ranks_per_run") && Contains("without MPI"));
    return;
  }
  const Study study = load_study(path);
  CHECK(study.ranks_per_run == 3);
  const std::string script = slurm_script(study, "/opt/gsdem/bin/gsdem");
  CHECK_THAT(script, Contains("#SBATCH --ntasks=3\n") && Contains("#SBATCH --cpus-per-task=2\n"));
  const std::vector<std::string> cmd = run_command(study.runs[0], study.threads_per_run, "gsdem", false, study.ranks_per_run);
  REQUIRE(cmd.size() > 5);
  CHECK(std::vector<std::string>(cmd.begin(), cmd.begin() + 5) == std::vector<std::string>{"mpirun", "-np", "3", "gsdem", "run"});
  CHECK_THAT(shell_line(cmd), Contains("--threads 2"));
  CHECK_THROWS_WITH(load_study(write_study("slurm_ranks_bad", 1, "ranks_per_run: 0\n")), Contains("ranks_per_run"));
}
