// What a study's runs give, read back from their run directories (run.json, history.csv): per run
// the quantities the paper reports, per group (the runs that differ only in their seed) their mean
// and standard deviation. Written to the study's directory as runs.csv, groups.csv and study.json.
#pragma once
#include <string>
#include <utility>
#include <vector>

#include "study/study.hpp"

namespace gsdem {

// One history.csv row, the columns the aggregates use.
struct HistoryPoint {
  std::string phase;
  double plate_z_m, plate_pressure_Pa, void_fraction;
};
std::vector<HistoryPoint> read_history(const std::string& csv_path);

// The void fraction where the squeeze first reaches plate pressure p_Pa, interpolated linearly in
// pressure between the two history rows around it. The squeeze ends where its filtered plate
// pressure reaches the target (`target_reached_Pa`; NaN if it did not), which can lie between two
// rows: a pressure up to that target not reached by a row takes the squeeze's last row. NaN if
// the squeeze never reaches p_Pa.
double void_at_pressure(const std::vector<HistoryPoint>& history, double p_Pa, double target_reached_Pa);

struct RunResult {
  std::string group, label, status;  // status: finished, failed, running, missing
  std::string error;
  std::vector<std::pair<std::string, double>> values;  // in metric_names() order; NaN where not known
};

// The quantities of a run, in their column order: the void fraction at each grid pressure, then fill
// void, final void, fill height, final height, compactability, P_bottom/P_sq, P_side/P_sq, mean
// coordination, wall and CPU time, steps.
std::vector<std::string> metric_names(const std::vector<double>& pressures_Pa);

RunResult read_run(const StudyRun& run, const std::vector<double>& pressures_Pa);

// The mean and the sample standard deviation (over n - 1) of some runs' values: NaN where there
// are too few (no value: both; one value: the sd).
struct MeanSd {
  double mean, sd;
};
MeanSd mean_and_sd(const std::vector<double>& values);

struct GroupResult {
  std::string group;
  int runs = 0;                   // finished runs averaged
  std::vector<double> mean, sd;  // per metric; sd over runs - 1 (NaN for a single run)
};
std::vector<GroupResult> group_results(const std::vector<RunResult>& runs, std::size_t metrics);

// Reads every run of the study and writes runs.csv, groups.csv and study.json into its directory.
// Returns the runs read.
std::vector<RunResult> collect_study(const Study& study);

}  // namespace gsdem
