// A tiny study run end to end through `gsdem run` processes: its aggregates against the runs' own
// history.csv, a second pass that runs nothing, a failing run that does not stop the others, and
// `study plan`'s commands giving the same run directories.
#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "output/run_directory.hpp"
#include "study/study_aggregate.hpp"
#include "study/study_runner.hpp"
#include "support.hpp"

using namespace gsdem;
using Catch::Matchers::Contains;
using Catch::Matchers::StartsWith;
namespace fs = std::filesystem;

namespace {
std::string text_of(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}
}  // namespace

TEST_CASE("a command line a shell reads back", "[study]") {
  CHECK(shell_line({"gsdem", "run", "a b.yaml", "--set", "effects=[hcss, damping]", "it's"}) ==
        "gsdem run 'a b.yaml' --set 'effects=[hcss, damping]' 'it'\\''s'");
  StudyRun r{"g", "g/seed-1", "out/x/g/seed-1", "s.yaml", {"seed=1"}};
  CHECK(run_command(r, 2, "gsdem") ==
        std::vector<std::string>{"gsdem", "run", "s.yaml", "--set", "seed=1", "-o", "out/x/g/seed-1", "--overwrite", "--quiet", "--threads", "2"});
}

TEST_CASE("a tiny study: runs, aggregates, resumes, reports a failed run, plans", "[study][hard]") {
  const std::string gsdem = test::gsdem_program();
  fs::remove_all("tiny_study");
  {
    std::ofstream f("tiny_study.yaml");
    f << "name: tiny\nscene: " << test::example("tiny-squeeze.yaml") << "\nset: {output.every_s: 0.1}\n"
      << "sweep: {seed: [1, 2]}\ncases:\n  - {name: a}\n"
      // Cores may overlap by 0.01 of their radius at most: tiny-squeeze passes that at ~0.1 MPa.
      << "  - {name: stopped, set: {guards.max_core_interpenetration: 0.01}}\n"
      << "output: {directory: tiny_study}\nreference: a\n";
  }
  const Study study = load_study("tiny_study.yaml");
  REQUIRE(study.runs.size() == 4);
  std::ostringstream progress;
  StudyOutcome first = run_study(study, 2, gsdem, progress);
  INFO(progress.str());
  CHECK(first.ran == 2);
  REQUIRE(first.failed.size() == 2);  // both seeds of the stopped case, the others ran on
  CHECK(first.failed[0].first.rfind("stopped/seed-", 0) == 0);
  CHECK_THAT(first.failed[0].second, Contains("guards.max_core_interpenetration = 0.01"));
  CHECK_THAT(progress.str(), Contains("[4/4]") && Contains("2 failed"));

  const std::vector<RunResult> runs = collect_study(study);
  const std::vector<std::string> names = metric_names(study.pressures_Pa);
  REQUIRE(runs[0].status == "finished");
  CHECK(runs[2].status == "failed");
  // The aggregates against the runs' own files: void at each grid pressure from history.csv
  // (the first squeeze row at or above it and the one before, interpolated here by hand).
  for (int k = 0; k < 2; ++k) {
    std::ifstream h(fs::path(study.runs[k].directory) / "history.csv");
    std::string line;
    std::getline(h, line);
    REQUIRE(line.rfind("time_s,phase,plate_z_m,plate_pressure_Pa,side_pressure_Pa,bottom_pressure_Pa,void_fraction", 0) == 0);
    std::vector<std::array<double, 2>> squeeze;  // pressure, void
    double fill_top = 0;
    while (std::getline(h, line)) {
      std::stringstream row(line);
      std::string f[7];
      for (auto& x : f) std::getline(row, x, ',');
      if (f[1] == "fill") fill_top = std::stod(f[2]);
      if (f[1] == "squeeze") squeeze.push_back({std::stod(f[3]), std::stod(f[6])});
    }
    for (std::size_t g = 0; g < study.pressures_Pa.size(); ++g) {
      const double p = study.pressures_Pa[g];
      std::size_t i = 0;
      while (i < squeeze.size() && squeeze[i][0] < p) ++i;
      REQUIRE(i > 0);
      // Past the last row: the squeeze ended between rows, on its filtered pressure at the target.
      const double expect = i == squeeze.size() ? squeeze.back()[1]
                                                : squeeze[i - 1][1] + (p - squeeze[i - 1][0]) / (squeeze[i][0] - squeeze[i - 1][0]) *
                                                                          (squeeze[i][1] - squeeze[i - 1][1]);
      CHECK(runs[k].values[g].second == Approx(expect).epsilon(1e-12));
    }
    CHECK(runs[k].values[study.pressures_Pa.size() + 2].second == fill_top);  // fill_height_m
  }
  // groups.csv: the mean of the two seeds, their sample standard deviation.
  const std::vector<GroupResult> groups = group_results(runs, names.size());
  const std::size_t final_void = study.pressures_Pa.size() + 1;
  const double v1 = runs[0].values[final_void].second, v2 = runs[1].values[final_void].second;
  CHECK(groups[0].runs == 2);
  CHECK(groups[0].mean[final_void] == Approx((v1 + v2) / 2));
  CHECK(groups[0].sd[final_void] == Approx(std::fabs(v1 - v2) / std::sqrt(2.0)));
  CHECK(groups[1].runs == 0);
  CHECK_THAT(text_of("tiny_study/groups.csv"), Contains("a,2,"));
  CHECK_THAT(text_of("tiny_study/runs.csv"), Contains("stopped,stopped/seed-1,failed"));
  // accuracy.csv: the reference against itself, no error and within its own spread; a group
  // without a finished run, no figures.
  CHECK_THAT(text_of("tiny_study/accuracy.csv"), StartsWith("group,runs,curve_rms,curve_noise,fill_void_difference"));
  CHECK_THAT(text_of("tiny_study/accuracy.csv"), Contains("\na,2,0,") && Contains(",yes,yes\n") && Contains("\nstopped,0,,"));

  // Resumed: the finished runs are not run again (their history.csv untouched), the failed ones are.
  const auto written = fs::last_write_time(fs::path(study.runs[0].directory) / "history.csv");
  std::ostringstream again;
  const StudyOutcome second = run_study(study, 2, gsdem, again);
  CHECK(second.done_before == 2);
  CHECK(second.ran == 0);
  CHECK(second.failed.size() == 2);
  CHECK(fs::last_write_time(fs::path(study.runs[0].directory) / "history.csv") == written);

  // A run stopped while it ran (run.json says so; its checkpoints are there): continued from its
  // newest checkpoint, not run again, and the same run.
  const fs::path stopped_json = fs::path(study.runs[1].directory) / "run.json";
  {
    nlohmann::json j = nlohmann::json::parse(text_of(stopped_json));
    j["status"] = "stopped";
    std::ofstream(stopped_json) << j.dump(2);
  }
  CHECK(continuable(study.runs[1]));
  CHECK_FALSE(continuable(study.runs[0]));  // finished
  CHECK_FALSE(continuable(study.runs[2]));  // failed: run again
  const std::string history_before = text_of(fs::path(study.runs[1].directory) / "history.csv");
  std::ostringstream third;
  const StudyOutcome after_stop = run_study(study, 2, gsdem, third);
  CHECK(after_stop.done_before == 1);
  CHECK(after_stop.ran == 1);
  CHECK_THAT(third.str(), Contains("(1 continued from their checkpoints)") && Contains("a/seed-2 (continued) finished"));
  CHECK(text_of(fs::path(study.runs[1].directory) / "history.csv") == history_before);
  CHECK(read_run_json(study.runs[1].directory)["restarts"].size() == 1);
  CHECK(finished_with_same_scene(study.runs[1]));
  std::vector<std::string> continued{"gsdem", "run", study.runs[1].scene_path};
  for (const std::string& o : study.runs[1].overrides) continued.insert(continued.end(), {"--set", o});
  continued.insert(continued.end(), {"--restart", study.runs[1].directory, "--quiet", "--threads", "2"});
  CHECK(run_command(study.runs[1], 2, "gsdem", true) == continued);

  // A planned command gives the same run directory and the same run (same threads: bit for bit).
  const std::string before = text_of(fs::path(study.runs[1].directory) / "history.csv");
  REQUIRE(std::system((shell_line(run_command(study.runs[1], study.threads_per_run, gsdem)) + " > plan.log 2>&1").c_str()) == 0);
  CHECK(text_of(fs::path(study.runs[1].directory) / "history.csv") == before);
  CHECK(finished_with_same_scene(study.runs[1]));
}
