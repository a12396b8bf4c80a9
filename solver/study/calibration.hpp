// Calibration of the bentonite cohesion (docs/calibration.md): the cohesion strength that gives a
// scene's free-fall fill a target void fraction (the paper: "around 0.6 before squeeze molding"),
// found over runs of the fill alone, several seeds per strength, run as a study (resumable).
#pragma once
#include <functional>
#include <ostream>
#include <string>
#include <vector>

#include "scene/scene.hpp"
#include "study/study.hpp"

namespace gsdem {

struct CalibrationTarget {
  double fill_void = 0.60;
  double tolerance = 0.005;  // on the mean over the seeds
  int seeds = 3;
  int max_evaluations = 10;  // strengths tried, each with every seed
};

struct CalibrationPoint {
  double strength = 0;             // in the cohesion law's unit (scene/material.hpp)
  std::vector<int> seeds;          // the seeds whose fill finished
  std::vector<double> fill_voids;  // one per finished seed
  double mean = 0, sd = 0;         // over them (sd: sample standard deviation)
};

// "seeds 1-3", or "seeds 1, 3" when one failed.
std::string seeds_text(const std::vector<int>& seeds);

struct Calibration {
  std::vector<CalibrationPoint> points;  // in the order tried
  CalibrationPoint best;                 // the one closest to the target
  bool converged = false;                // |best.mean - target| <= tolerance
  std::string strength_key;              // the scene key searched, "material.cohesion_strength_N_per_m" for the bridge
};

// The search on any `evaluate`, at most target.max_evaluations strengths. The fill void grows with
// the strength and saturates, so the target is bracketed by doubling or halving from
// `start` (at most 6 times: a target beyond the reach of cohesion is an error that says how
// far it got), then closed in on by regula falsi in log(strength) (the Illinois variant, which
// keeps both ends moving).
Calibration search_strength(const std::function<CalibrationPoint(double)>& evaluate, double start,
                            const CalibrationTarget& target, const CohesionLawInfo& law, std::ostream& progress);

// The scene's cohesion law's strength key, "material.cohesion_strength_N_per_m" for the bridge.
std::string strength_key(const Scene& scene);

// The fill runs of one strength: seeds 1..N of the scene (loaded from scene_path with the
// overrides) with only its first phase (a fill), no snapshots, as a study whose runs are
// DIR/strength-S/seed-K. Throws when the scene has no cohesion or does not start with a fill.
Study fill_runs(const Scene& scene, const std::vector<std::string>& overrides, double strength, int seeds,
                const std::string& dir);

// The whole calibration: the runs (`jobs` at once, `gsdem` the program), the search, and
// DIR/calibration.json, rewritten after every strength tried (so it holds them all also when the
// search stops with an error: no cohesion, no fill, a target that cannot be bracketed).
Calibration calibrate_cohesion(const std::string& scene_path, const std::vector<std::string>& overrides,
                               const CalibrationTarget& target, const std::string& dir, int jobs,
                               const std::string& gsdem, std::ostream& progress);

// The scene file with the overrides and the calibrated strength applied, written to `path`
// (atomically, a comment on top saying where the value came from).
void write_calibrated_scene(const std::string& scene_path, const std::vector<std::string>& overrides,
                            const Calibration& c, const CalibrationTarget& target, const std::string& path);

}  // namespace gsdem
