// The cohesion calibration: the search against a known curve of fill void against strength, the
// fill runs it makes of a scene, and a real calibration of the tiny squeeze's fill.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "scene/scene.hpp"
#include "study/calibration.hpp"
#include "support.hpp"

using namespace gsdem;
using Catch::Matchers::Contains;
namespace fs = std::filesystem;

namespace {
// A saturating curve like the measured one (docs/calibration.md): 0.49 without cohesion, 0.61 at
// most; 0.60 at s = 100 ln 12 = 248.5 N/m.
CalibrationPoint curve(double s) {
  CalibrationPoint p;
  p.mean = 0.49 + 0.12 * (1 - std::exp(-s / 100));
  p.fill_voids = {p.mean};
  return p;
}
const CohesionLawInfo& bridge = cohesion_law_info(CohesionLaw::kBridge);
}  // namespace

TEST_CASE("the search brackets the target from either side and closes in on it", "[study]") {
  std::ostringstream progress;
  CalibrationTarget t;
  t.tolerance = 1e-4;
  int runs = 0;
  auto counted = [&](double s) { ++runs; return curve(s); };
  Calibration up = search_strength(counted, 160, t, bridge, progress);  // 0.586 at 160: doubles first
  CHECK(up.strength_key == "material.cohesion_strength_N_per_m");
  CHECK(up.converged);
  CHECK(std::abs(up.best.mean - 0.60) <= 1e-4);
  CHECK(up.best.strength == Approx(100 * std::log(12.0)).epsilon(0.01));
  CHECK(up.points[1].strength == 320);
  CHECK(runs == static_cast<int>(up.points.size()));
  CHECK(runs <= t.max_evaluations);
  CHECK_THAT(progress.str(), Contains("cohesion 160 N/m: fill void 0.5858"));

  t.fill_void = 0.55;  // at 100 ln 2 = 69.3 N/m: halves from 2000
  Calibration down = search_strength(curve, 2000, t, bridge, progress);
  CHECK(down.converged);
  CHECK(down.best.strength == Approx(100 * std::log(2.0)).epsilon(0.01));
  CHECK(down.points[1].strength == 1000);
}

TEST_CASE("a target cohesion cannot reach is an error that says how far it got", "[study]") {
  std::ostringstream progress;
  CalibrationTarget t;
  t.fill_void = 0.65;
  CHECK_THROWS_WITH(search_strength(curve, 160, t, bridge, progress),
                    Contains("goes from 0.5858 at a cohesion of 160 N/m to 0.61 at 1.02e+04 N/m") &&
                        Contains("does not reach 0.65"));
}

TEST_CASE("a tolerance no strength meets: the search stops at its budget with the closest point", "[study]") {
  std::ostringstream progress;
  CalibrationTarget t;
  t.tolerance = 1e-9;  // never met by three-digit strengths
  t.max_evaluations = 6;
  const Calibration c = search_strength(curve, 160, t, bridge, progress);
  CHECK_FALSE(c.converged);
  CHECK(c.points.size() <= 6);
  for (const CalibrationPoint& p : c.points) CHECK(std::abs(c.best.mean - 0.6) <= std::abs(p.mean - 0.6));
  // The bracketing counts against the budget too: two tries from far below stop unbracketed.
  t.max_evaluations = 2;
  t.tolerance = 0.005;
  const Calibration short_of = search_strength(curve, 1, t, bridge, progress);
  CHECK(short_of.points.size() == 2);
  CHECK_FALSE(short_of.converged);
}

TEST_CASE("seeds named as they finished", "[study]") {
  CHECK(seeds_text({1, 2, 3}) == "seeds 1-3");
  CHECK(seeds_text({1, 3}) == "seeds 1, 3");
  CHECK(seeds_text({2}) == "seed 2");
}

TEST_CASE("the fill runs: the scene's fill alone, no snapshots, one run per seed", "[study]") {
  const std::vector<std::string> set{"sand.elements=200"};
  const Study s = fill_runs(load_scene(test::example("tiny-squeeze.yaml"), set), set, 250, 2, "cal");
  REQUIRE(s.runs.size() == 2);
  CHECK(s.runs[1].directory == "cal/strength-250/seed-2");
  const Scene run = load_scene(s.runs[1].scene_path, s.runs[1].overrides);
  CHECK(run.seed == 2);
  CHECK(total_count(run.classes) == 200);
  CHECK(run.material.cohesion_strength_N_per_m == 250);
  REQUIRE(run.phases.size() == 1);
  CHECK(run.phases[0].type == PhaseType::kFill);
  CHECK(run.phases[0].min_time_s == 0.15);  // the scene's own fill
  CHECK_FALSE(run.write_particles);
  const std::vector<std::string> no_cohesion{"effects=[hcss, damping, gravity]"};
  CHECK_THROWS_WITH(fill_runs(load_scene(test::example("tiny-squeeze.yaml"), no_cohesion), no_cohesion, 250, 2, "cal"),
                    Contains("effects") && Contains("no cohesion"));
  // A scene that does not start with a fill is refused by the scene reader already.
  CHECK_THROWS_WITH(load_scene(test::example("tiny-squeeze.yaml"), {"phases=[{type: squeeze}]"}),
                    Contains("phases") && Contains("fill"));
}

TEST_CASE("the fill runs of a scene with the sjkr cohesion vary its own key, the energy density", "[study]") {
  const std::vector<std::string> set{
      "sand.elements=200",
      "material={restitution: 0.5, friction: 0.5, cohesion_law: sjkr, cohesion_energy_density_J_per_m3: 1.0e5}"};
  const Scene scene = load_scene(test::example("tiny-squeeze.yaml"), set);
  CHECK(strength_key(scene) == "material.cohesion_energy_density_J_per_m3");
  const Study s = fill_runs(scene, set, 3.2e5, 2, "cal");
  REQUIRE(s.runs.size() == 2);
  const Scene run = load_scene(s.runs[0].scene_path, s.runs[0].overrides);
  CHECK(run.material.cohesion_law == CohesionLaw::kSjkr);
  CHECK(run.material.cohesion_energy_density_J_per_m3 == 3.2e5);
  CHECK(strength_key(load_scene(test::example("tiny-squeeze.yaml"))) == "material.cohesion_strength_N_per_m");
}

TEST_CASE("a strength the scene refuses stops the calibration with the runs' reason", "[study]") {
  // sjkr's energy density has a ceiling (2.3e6 J/m^3 for #650: above it the pull would take the
  // elements into their cores), and the fill stays near 0.48 below it: doubling from 1.5e6 to
  // reach 0.60 asks for 3e6, which every run refuses.
  fs::remove_all("calibrate_refused");
  CalibrationTarget t;
  t.seeds = 2;
  std::ostringstream progress;
  const std::vector<std::string> set{
      "sand.elements=150",
      "material={restitution: 0.5, friction: 0.5, cohesion_law: sjkr, cohesion_energy_density_J_per_m3: 1.5e6}"};
  CHECK_THROWS_WITH(calibrate_cohesion(test::example("tiny-squeeze.yaml"), set, t, "calibrate_refused", 2,
                                       test::gsdem_program(), progress),
                    Contains("no fill finished at a cohesion of 3e+06 J/m^3"));
  CHECK_THAT(progress.str(), Contains("cohesion 1.5e+06 J/m^3: fill void") && Contains("failed:") &&
                                 Contains("give less than"));
}

TEST_CASE("calibrating the tiny squeeze's fill: runs, calibration.json, the calibrated scene", "[study][hard]") {
  fs::remove_all("calibrate_tiny");
  CalibrationTarget t;
  t.fill_void = 0.625;  // 0.606 at the scene's 160 N/m: the search has to move
  t.tolerance = 0.005;
  t.seeds = 2;
  std::ostringstream progress;
  const std::vector<std::string> set{"sand.elements=150"};
  const Calibration c = calibrate_cohesion(test::example("tiny-squeeze.yaml"), set, t, "calibrate_tiny", 2,
                                           test::gsdem_program(), progress);
  INFO(progress.str());
  REQUIRE(c.converged);
  CHECK(std::abs(c.best.mean - 0.625) <= 0.005);
  CHECK(c.points.size() >= 2);
  CHECK(c.best.fill_voids.size() == 2);
  // The mean it reports is the runs' own.
  double mean = 0;
  for (int seed : {1, 2}) {
    std::ifstream in("calibrate_tiny/strength-" + [&] {
      std::ostringstream s;
      s << c.best.strength;
      return s.str();
    }() + "/seed-" + std::to_string(seed) + "/run.json");
    REQUIRE(in);
    mean += nlohmann::json::parse(in)["void_fraction_after_fill"].get<double>() / 2;
  }
  CHECK(c.best.mean == Approx(mean).epsilon(1e-12));
  std::ifstream cal("calibrate_tiny/calibration.json");
  const nlohmann::json j = nlohmann::json::parse(cal);
  CHECK(j["cohesion_strength_N_per_m"].get<double>() == c.best.strength);
  CHECK(j["tried"].size() == c.points.size());
  CHECK(j["tried"][0]["seeds"] == nlohmann::json::array({1, 2}));
  // A second calibration runs nothing again: every strength it tries has finished runs.
  const fs::path first_run = "calibrate_tiny/strength-" + std::to_string(static_cast<int>(c.points[0].strength)) +
                             "/seed-1/run.json";
  REQUIRE(fs::exists(first_run));
  const auto written = fs::last_write_time(first_run);
  std::ostringstream again;
  const Calibration c2 = calibrate_cohesion(test::example("tiny-squeeze.yaml"), set, t, "calibrate_tiny", 2,
                                            test::gsdem_program(), again);
  CHECK(c2.best.strength == c.best.strength);
  CHECK(c2.best.mean == c.best.mean);
  CHECK(fs::last_write_time(first_run) == written);
  // The calibrated scene loads, with the strength and the overrides in it.
  write_calibrated_scene(test::example("tiny-squeeze.yaml"), set, c, t, "calibrate_tiny/calibrated.yaml");
  const Scene s = load_scene("calibrate_tiny/calibrated.yaml");
  CHECK(s.material.cohesion_strength_N_per_m == Approx(c.best.strength).epsilon(1e-3));
  CHECK(total_count(s.classes) == 150);
  CHECK(s.phases.size() == 3);
}
