// The progress line on the terminal during a run: phase, simulated time, plate pressure, void
// fraction, speed and an estimate of the remaining wall time. At most once a second.
#pragma once
#include <chrono>
#include <string>
#include <vector>

#include "step/run_estimate.hpp"

namespace gsdem {

// A wall time as a person says it: 7.96 s, 4.2 min, 3.1 h, 2.5 days (gsdem run's and check's
// lines, a study's progress).
std::string human_duration(double s);

class Simulation;
struct Sample;

class Progress {
 public:
  explicit Progress(bool quiet) : quiet_(quiet), start_(std::chrono::steady_clock::now()) {}
  void update(const Simulation& sim, const Sample& s);
  void finish(const Simulation& sim);
  double elapsed_s() const;

 private:
  bool quiet_;
  std::chrono::steady_clock::time_point start_, last_{};
  bool printed_ = false;
  std::vector<PhaseEstimate> expected_;  // from the first update on
  long first_step_ = 0;                  // the steps before this process's first update
};

}  // namespace gsdem
