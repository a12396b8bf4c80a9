#include "study/study_runner.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>

#include <nlohmann/json.hpp>

#include "output/checkpoint.hpp"
#include "output/progress.hpp"
#include "output/run_directory.hpp"
#include "scene/scene.hpp"

extern char** environ;

namespace gsdem {

namespace fs = std::filesystem;

std::vector<std::string> run_command(const StudyRun& run, int threads, const std::string& gsdem, bool restart,
                                     int ranks) {
  std::vector<std::string> argv;
  if (ranks > 1) argv = {"mpirun", "-np", std::to_string(ranks)};
  argv.insert(argv.end(), {gsdem, "run", run.scene_path});
  for (const auto& o : run.overrides) {
    argv.push_back("--set");
    argv.push_back(o);
  }
  // Only unfinished runs are run (again): a failed run's files are replaced, a stopped one continued.
  if (restart) argv.insert(argv.end(), {"--restart", run.directory});
  else argv.insert(argv.end(), {"-o", run.directory, "--overwrite"});
  argv.insert(argv.end(), {"--quiet", "--threads", std::to_string(threads)});
  return argv;
}

std::string shell_line(const std::vector<std::string>& argv) {
  std::string line;
  for (const auto& a : argv) {
    const bool plain = !a.empty() && a.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                                         "0123456789_-+=./,:@%") == std::string::npos;
    std::string quoted = "'";
    for (char c : a) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
    line += (line.empty() ? "" : " ") + (plain ? a : quoted + "'");
  }
  return line;
}

namespace {
// Why a run failed: run.json's error, else the last line of its log, else its exit status.
std::string failure_of(const StudyRun& run, int status) {
  const nlohmann::json j = read_run_json(run.directory);
  if (j.contains("error")) return j["error"].get<std::string>();
  std::ifstream log(run.directory + ".log");
  std::string line, last;
  while (std::getline(log, line))
    if (!line.empty()) last = line;
  if (!last.empty()) return last;
  return WIFSIGNALED(status) ? "killed by signal " + std::to_string(WTERMSIG(status))
                             : "exit status " + std::to_string(WEXITSTATUS(status));
}

pid_t spawn(const std::vector<std::string>& argv, const std::string& log) {
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  pid_t pid = -1;
  // Searched on PATH: mpirun, for a run on several ranks (gsdem itself is named by its path).
  const int err = posix_spawnp(&pid, argv[0].c_str(), &actions, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (err != 0) throw std::runtime_error("cannot start " + argv[0] + ": " + std::strerror(err));
  return pid;
}
}  // namespace

namespace {
// Whether run.json's status is one of `statuses` and its scene the one this run resolves to.
bool same_scene_with_status(const StudyRun& run, std::initializer_list<const char*> statuses) {
  const nlohmann::json j = read_run_json(run.directory);
  if (!j.contains("status") || !j.contains("scene")) return false;
  if (std::none_of(statuses.begin(), statuses.end(), [&](const char* s) { return j["status"] == s; })) return false;
  Scene s = load_scene(run.scene_path, run.overrides);
  set_output_directory(s, run.directory);
  return j["scene"] == yaml_to_json(s.resolved_yaml);
}
}  // namespace

bool finished_with_same_scene(const StudyRun& run) { return same_scene_with_status(run, {"finished"}); }

bool continuable(const StudyRun& run) {
  // "running": killed while it ran (run.json was not rewritten).
  return has_checkpoint(run.directory) && same_scene_with_status(run, {"stopped", "running"});
}

StudyOutcome run_study(const Study& study, int jobs, const std::string& gsdem, std::ostream& progress) {
  StudyOutcome out;
  std::vector<const StudyRun*> todo;
  std::set<const StudyRun*> to_continue;
  for (const StudyRun& r : study.runs) {
    if (finished_with_same_scene(r)) {
      ++out.done_before;
      continue;
    }
    todo.push_back(&r);
    if (continuable(r)) to_continue.insert(&r);
  }
  jobs = std::max(1, std::min<int>(jobs, static_cast<int>(todo.size())));
  progress << "study " << study.name << ": " << study.runs.size() << " runs, " << out.done_before
           << " finished earlier, " << todo.size() << " to run (" << to_continue.size()
           << " continued from their checkpoints), " << jobs << " at a time ("
           << (study.ranks_per_run > 1 ? std::to_string(study.ranks_per_run) + " ranks x " : "") << study.threads_per_run
           << " thread" << (study.threads_per_run > 1 ? "s" : "") << " each), in "
           << study.directory << std::endl;
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  std::map<pid_t, std::pair<const StudyRun*, Clock::time_point>> running;
  std::size_t next = 0, ended = 0;
  // The ETA weighs the runs left by their element counts (a run's cost grows with them): seconds
  // per element of the runs ended so far, times the elements left, over the jobs.
  double run_seconds = 0, elements_ended = 0, elements_left = 0;
  for (const StudyRun* r : todo) elements_left += std::max(1, r->elements);
  while (next < todo.size() || !running.empty()) {
    while (next < todo.size() && static_cast<int>(running.size()) < jobs) {
      const StudyRun& r = *todo[next++];
      fs::create_directories(fs::path(r.directory).parent_path());
      const bool restart = to_continue.count(&r) > 0;
      running[spawn(run_command(r, study.threads_per_run, gsdem, restart, study.ranks_per_run), r.directory + ".log")] = {
          &r, Clock::now()};
    }
    int status = 0;
    const pid_t pid = waitpid(-1, &status, 0);
    if (pid < 0) {
      if (errno == EINTR) continue;
      throw std::runtime_error(std::string("waiting for the study's runs: ") + std::strerror(errno));
    }
    const auto it = running.find(pid);
    if (it == running.end()) continue;
    const StudyRun& r = *it->second.first;
    const double took = std::chrono::duration<double>(Clock::now() - it->second.second).count();
    running.erase(it);
    ++ended;
    run_seconds += took;
    elements_ended += std::max(1, r.elements);
    elements_left -= std::max(1, r.elements);
    const bool ok = WIFEXITED(status) && WEXITSTATUS(status) == 0;
    progress << "  [" << ended << "/" << todo.size() << "] " << r.label << (to_continue.count(&r) ? " (continued)" : "")
             << (ok ? " finished" : " FAILED") << " in "
             << human_duration(took);
    if (ok) {
      ++out.ran;
      const nlohmann::json j = read_run_json(r.directory);
      if (j.contains("final")) progress << ", final void fraction " << j["final"].value("void_fraction", NAN);
    } else {
      out.failed.emplace_back(r.label, failure_of(r, status));
      progress << ": " << out.failed.back().second;
    }
    const std::size_t left = todo.size() - ended;
    if (left > 0) progress << "; about " << human_duration(run_seconds / elements_ended * elements_left / jobs) << " left";
    progress << std::endl;
  }
  progress << "study " << study.name << ": " << out.ran << " ran, " << out.failed.size() << " failed, "
           << out.done_before << " finished earlier, " << human_duration(std::chrono::duration<double>(Clock::now() - start).count())
           << std::endl;
  for (const auto& [label, error] : out.failed) progress << "  failed: " << label << ": " << error << std::endl;
  return out;
}

}  // namespace gsdem
