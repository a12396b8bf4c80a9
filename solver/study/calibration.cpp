#include "study/calibration.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>
#include <stdexcept>

#include <nlohmann/json.hpp>
#include <yaml-cpp/yaml.h>

#include "output/output_vtk.hpp"
#include "output/run_directory.hpp"
#include "scene/effects.hpp"
#include "scene/scene.hpp"
#include "scene/yaml_reader.hpp"
#include "study/study_aggregate.hpp"
#include "study/study_runner.hpp"

namespace gsdem {

namespace {

// Three significant digits: the strengths tried are values a scene would carry, and the same
// search finds the same run directories again (a calibration is resumable).
double round3(double x) {
  char b[32];
  std::snprintf(b, sizeof b, "%.3g", x);
  return std::stod(b);
}

std::string num(double x) {
  char b[32];
  std::snprintf(b, sizeof b, "%.4g", x);
  return b;
}

void say(std::ostream& progress, const CalibrationPoint& p, const CohesionLawInfo& law) {
  char line[128];
  std::snprintf(line, sizeof line, "  cohesion %s %s: fill void %.4f +- %.4f (", num(p.strength).c_str(),
                law.strength_unit, p.mean, p.sd);
  progress << line;
  for (std::size_t k = 0; k < p.fill_voids.size(); ++k) {
    std::snprintf(line, sizeof line, "%s%.3f", k ? " " : "", p.fill_voids[k]);
    progress << line;
  }
  progress << (p.seeds.empty() ? "" : "; " + seeds_text(p.seeds)) << ")" << std::endl;
}

}  // namespace

std::string strength_key(const Scene& scene) {
  return std::string("material.") + cohesion_law_info(scene.material.cohesion_law).strength_key;
}

std::string seeds_text(const std::vector<int>& seeds) {
  bool from_one = true;
  for (std::size_t k = 0; k < seeds.size(); ++k) from_one = from_one && seeds[k] == static_cast<int>(k + 1);
  if (from_one && seeds.size() > 1) return "seeds 1-" + std::to_string(seeds.size());
  std::string t = seeds.size() == 1 ? "seed " : "seeds ";
  for (std::size_t k = 0; k < seeds.size(); ++k) t += (k ? ", " : "") + std::to_string(seeds[k]);
  return t;
}

Calibration search_strength(const std::function<CalibrationPoint(double)>& evaluate, double start,
                            const CalibrationTarget& target, const CohesionLawInfo& law, std::ostream& progress) {
  const std::string unit = std::string(" ") + law.strength_unit;
  Calibration c;
  c.strength_key = std::string("material.") + law.strength_key;
  auto tried = [&](double s) -> const CalibrationPoint& {
    s = round3(s);
    for (const CalibrationPoint& p : c.points)
      if (p.strength == s) return p;
    CalibrationPoint p = evaluate(s);
    p.strength = s;
    say(progress, p, law);
    c.points.push_back(p);
    if (c.points.size() == 1 || std::abs(p.mean - target.fill_void) < std::abs(c.best.mean - target.fill_void))
      c.best = p;
    c.converged = std::abs(c.best.mean - target.fill_void) <= target.tolerance;
    return c.points.back();
  };
  // Bracket: [lo, hi] in log strength with the miss f = mean - target of opposite signs.
  double lo = std::log(round3(start)), f_lo = tried(start).mean - target.fill_void;
  if (c.converged) return c;
  const double step = f_lo < 0 ? std::log(2.0) : -std::log(2.0);
  double hi = lo, f_hi = f_lo;
  for (int k = 0; k < 6 && f_hi * f_lo > 0 && static_cast<int>(c.points.size()) < target.max_evaluations; ++k) {
    lo = hi;
    f_lo = f_hi;
    hi += step;
    f_hi = tried(std::exp(hi)).mean - target.fill_void;
    if (c.converged) return c;
  }
  if (f_hi * f_lo > 0 && static_cast<int>(c.points.size()) >= target.max_evaluations) return c;  // out of tries
  if (f_hi * f_lo > 0) {
    const CalibrationPoint &first = c.points.front(), &last = c.points.back();
    throw std::runtime_error("the fill void fraction goes from " + num(first.mean) + " at a cohesion of " +
                             num(first.strength) + unit + " to " + num(last.mean) + " at " +
                             num(last.strength) + unit + ": cohesion alone does not reach " +
                             num(target.fill_void) + " (see docs/calibration.md)");
  }
  // Regula falsi, Illinois: the end kept twice in a row has its miss halved.
  int kept = 0;
  while (static_cast<int>(c.points.size()) < target.max_evaluations) {
    const double x = (lo * f_hi - hi * f_lo) / (f_hi - f_lo);
    const std::size_t before = c.points.size();
    const double f = tried(std::exp(x)).mean - target.fill_void;
    if (c.converged || c.points.size() == before) break;  // converged, or rounding repeats a strength
    if (f * f_hi > 0) {
      hi = x, f_hi = f;
      if (kept == -1) f_lo /= 2;
      kept = -1;
    } else {
      lo = x, f_lo = f;
      if (kept == 1) f_hi /= 2;
      kept = 1;
    }
  }
  return c;
}

Study fill_runs(const Scene& scene, const std::vector<std::string>& overrides, double strength_value, int seeds,
                const std::string& dir) {
  const std::string& scene_path = scene.source;
  if (!(scene.effects & kCohesion))
    throw std::invalid_argument(scene_path + ": effects: the scene has no cohesion to calibrate (add 'cohesion')");
  if (scene.phases.empty() || scene.phases.front().type != PhaseType::kFill)
    throw std::invalid_argument(scene_path + ": phases: the calibration runs the scene's fill, its first phase, "
                                "and this scene does not start with one");
  YAML::Emitter fill;
  fill << YAML::Flow << YAML::BeginSeq << scene.resolved_yaml["phases"][0] << YAML::EndSeq;
  Study study;
  study.source = scene_path;
  study.name = "calibration of " + scene.name;
  study.directory = dir;
  const std::string strength = num(strength_value);
  for (int seed = 1; seed <= seeds; ++seed) {
    StudyRun run;
    run.group = "strength-" + strength;
    run.label = run.group + "/seed-" + std::to_string(seed);
    run.directory = (std::filesystem::path(dir) / run.label).string();
    run.scene_path = scene_path;
    run.overrides = overrides;
    for (const std::string& o : {"phases=" + std::string(fill.c_str()), std::string("output.particles=false"),
                                 std::string("output.walls=false"),
                                 strength_key(scene) + "=" + strength, "seed=" + std::to_string(seed)})
      run.overrides.push_back(o);
    run.elements = total_count(scene.classes);
    study.runs.push_back(run);
  }
  return study;
}

Calibration calibrate_cohesion(const std::string& scene_path, const std::vector<std::string>& overrides,
                               const CalibrationTarget& target, const std::string& dir, int jobs,
                               const std::string& gsdem, std::ostream& progress) {
  const Scene scene = load_scene(scene_path, overrides);
  const CohesionLawInfo& law = cohesion_law_info(scene.material.cohesion_law);
  double start = cohesion_strength(scene.material);
  if (!(start > 0)) start = law.law == CohesionLaw::kSjkr ? 1e4 : 100;
  fill_runs(scene, overrides, start, target.seeds, dir);  // the scene's own errors, before any run
  progress << "calibrating the cohesion of " << scene.name << " to a fill void fraction of " << target.fill_void
           << " +- " << target.tolerance << " (the mean of seeds 1-" << target.seeds << "), runs in " << dir
           << std::endl;
  nlohmann::json record = {{"scene", scene_path},
                           {"overrides", overrides},
                           {"target_fill_void", target.fill_void},
                           {"tolerance", target.tolerance},
                           {"seeds", target.seeds},
                           {"tried", nlohmann::json::array()}};
  const std::string record_path = (std::filesystem::path(dir) / "calibration.json").string();
  std::ostringstream runs_log;  // the runner's line per run: the search says what matters
  auto evaluate = [&](double strength) {
    const Study study = fill_runs(scene, overrides, strength, target.seeds, dir);
    const StudyOutcome outcome = run_study(study, jobs, gsdem, runs_log);
    for (const auto& [label, error] : outcome.failed) progress << "  failed: " << label << ": " << error << std::endl;
    CalibrationPoint p;
    for (std::size_t k = 0; k < study.runs.size(); ++k) {
      const nlohmann::json j = read_run_json(study.runs[k].directory);
      // No run.json at all: the run stopped before it began (the scene refused; its log says why).
      if (!j.is_object() || j.value("status", "") != "finished" || !j.contains("void_fraction_after_fill")) continue;
      p.seeds.push_back(static_cast<int>(k + 1));
      p.fill_voids.push_back(j["void_fraction_after_fill"]);
    }
    if (p.fill_voids.empty())
      throw std::runtime_error("no fill finished at a cohesion of " + num(strength) + " " + law.strength_unit +
                               " (the runs' logs: " +
                               dir + "/strength-" + num(strength) + "/seed-*.log)");
    const MeanSd s = mean_and_sd(p.fill_voids);
    p.mean = s.mean;
    p.sd = p.fill_voids.size() > 1 ? s.sd : 0.0;  // one seed: no spread to report
    record["tried"].push_back({{law.strength_key, round3(strength)},
                               {"seeds", p.seeds},
                               {"fill_voids", p.fill_voids},
                               {"mean", p.mean},
                               {"sd", p.sd}});
    write_file_atomically(record_path, record.dump(2) + "\n");
    return p;
  };
  const Calibration c = search_strength(evaluate, start, target, law, progress);
  record[law.strength_key] = c.best.strength;
  record["fill_void_mean"] = c.best.mean;
  record["fill_void_sd"] = c.best.sd;
  record["residual"] = c.best.mean - target.fill_void;
  record["converged"] = c.converged;
  write_file_atomically(record_path, record.dump(2) + "\n");
  return c;
}

void write_calibrated_scene(const std::string& scene_path, const std::vector<std::string>& overrides,
                            const Calibration& c, const CalibrationTarget& target, const std::string& path) {
  YAML::Node root = load_yaml_file(scene_path, "scene");
  for (const auto& o : overrides) apply_override(root, o);
  apply_override(root, c.strength_key + "=" + num(c.best.strength));
  YAML::Emitter out;
  out << root;
  std::ostringstream text;
  text << "# " << scene_path << " with " << c.strength_key << " calibrated by gsdem calibrate: fill void\n"
       << "# fraction " << num(c.best.mean) << " +- " << num(c.best.sd) << " over " << seeds_text(c.best.seeds)
       << " (target " << num(target.fill_void) << " +- " << num(target.tolerance) << ")\n"
       << out.c_str() << "\n";
  write_file_atomically(path, text.str());
}

}  // namespace gsdem
