#include "study/study.hpp"

#include <algorithm>

#include <cctype>
#include <cmath>
#include <filesystem>
#include <set>

#include "parallel/communicator.hpp"
#include "scene/scene.hpp"
#include "scene/yaml_reader.hpp"
#include "study/study_slurm.hpp"

namespace gsdem {

namespace fs = std::filesystem;

std::vector<double> default_pressure_grid_Pa() {
  std::vector<double> grid;
  const double lo = 2e4, hi = 0.98e6;
  const int n = 12;
  for (int k = 0; k < n; ++k) grid.push_back(lo * std::pow(hi / lo, k / double(n - 1)));
  grid.back() = hi;  // exact, not 0.98e6 * (1 +- 1e-16)
  return grid;
}

namespace {

// A key is given when its node is neither missing nor null (MapReader::child gives a null node).
bool given(const YAML::Node& n) { return n && !n.IsNull(); }

// A YAML value as the text of a --set assignment (lists and maps in flow style).
std::string as_text(const YAML::Node& v) {
  if (v.IsScalar()) return v.Scalar();
  YAML::Emitter e;
  e << YAML::Flow << v;
  return e.c_str();
}

// "key=value" for every entry of a `set:` mapping, in the file's order.
std::vector<std::string> assignments(MapReader& r, const std::string& name, const std::string& study_file) {
  std::vector<std::string> out;
  const YAML::Node set = r.child(name);
  if (!given(set)) return out;
  if (!set.IsMap()) r.fail(r.key(name), "must be a mapping of scene keys to values (e.g. {material.friction: 0.3})");
  // Paths in the study (insertion.from, sand.sieve_file) are relative to the study file.
  const fs::path here = fs::path(study_file).parent_path();
  for (const auto& kv : set) out.push_back(path_relative_to(kv.first.Scalar() + "=" + as_text(kv.second), here));
  return out;
}

// A value in a directory name: letters, digits, '.', '-' and '_' kept, the rest '_'.
std::string for_path(const std::string& s) {
  std::string out;
  for (char c : s) out += std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '-' || c == '_' ? c : '_';
  return out;
}

struct Sweep {
  std::string key;
  std::vector<std::string> values;
};

struct Case {
  std::string name, scene;
  std::vector<std::string> set;
};

std::vector<double> read_grid(MapReader& top) {
  const YAML::Node grid = top.child("pressures_Pa");
  if (!given(grid)) return default_pressure_grid_Pa();
  if (!grid.IsSequence() || grid.size() == 0) top.fail("pressures_Pa", "must be a non-empty list of pressures (Pa)");
  std::vector<double> out;
  for (const auto& p : grid) {
    double v = 0;
    try {
      v = p.as<double>();
    } catch (const YAML::Exception&) {
      top.fail("pressures_Pa", "'" + as_text(p) + "' is not a pressure (Pa)");
    }
    if (!(v > 0 && std::isfinite(v))) top.fail("pressures_Pa", "must be positive, got " + as_text(p));
    if (!out.empty() && v <= out.back()) top.fail("pressures_Pa", "must increase");
    out.push_back(v);
  }
  return out;
}

std::vector<Sweep> read_sweeps(MapReader& top) {
  std::vector<Sweep> sweeps;
  const YAML::Node sweep = top.child("sweep");
  if (!given(sweep)) return sweeps;
  if (!sweep.IsMap()) top.fail("sweep", "must be a mapping of scene keys to lists of values (e.g. {seed: [1, 2, 3]})");
  for (const auto& kv : sweep) {
    const std::string key = kv.first.Scalar();
    if (!kv.second.IsSequence() || kv.second.size() == 0) top.fail("sweep." + key, "must be a non-empty list of values");
    for (const Sweep& earlier : sweeps)
      if (earlier.key == key) top.fail("sweep." + key, "given twice (a key takes one list of values)");
    Sweep w{key, {}};
    for (const auto& v : kv.second) w.values.push_back(as_text(v));
    sweeps.push_back(w);
  }
  return sweeps;
}

std::vector<Case> read_cases(MapReader& top, const std::string& default_scene, const std::string& source) {
  std::vector<Case> cases;
  const YAML::Node list = top.child("cases");
  if (!given(list)) {
    if (default_scene.empty()) top.fail("scene", "required (or a list of cases, each with its scene)");
    return {{fs::path(default_scene).stem().string(), default_scene, {}}};
  }
  if (!list.IsSequence() || list.size() == 0) top.fail("cases", "must be a non-empty list of {name, scene, set}");
  for (std::size_t k = 0; k < list.size(); ++k) {
    MapReader c(list[k], "cases." + std::to_string(k), source, "study");
    Case one{c.get<std::string>("name", ""), c.get<std::string>("scene", default_scene), assignments(c, "set", source)};
    if (one.name.empty()) c.fail(c.key("name"), "every case needs a name (its directory in the study)");
    if (for_path(one.name) != one.name || one.name.find_first_not_of('.') == std::string::npos)
      c.fail(c.key("name"), "'" + one.name + "': letters, digits, '.', '-' and '_' only, not dots alone (it names a "
                            "directory in the study's)");
    for (const Case& earlier : cases)
      if (earlier.name == one.name) c.fail(c.key("name"), "'" + one.name + "' names two cases");
    if (one.scene.empty()) c.fail(c.key("scene"), "no scene: give one here or at the top of the study");
    c.check_all_used();
    cases.push_back(one);
  }
  return cases;
}

// Combination `index` of the sweeps (the last sweep varying fastest) as a run of case c: its
// overrides, and its group and label (every swept value names the group but the seed).
StudyRun run_of(const Case& c, const std::vector<std::string>& common, const std::vector<Sweep>& sweeps,
                std::size_t index) {
  StudyRun run;
  run.overrides = common;
  run.overrides.insert(run.overrides.end(), c.set.begin(), c.set.end());
  std::vector<std::size_t> pick(sweeps.size());
  for (std::size_t w = sweeps.size(); w-- > 0;) {
    pick[w] = index % sweeps[w].values.size();
    index /= sweeps[w].values.size();
  }
  std::string group = c.name, seed;
  for (std::size_t w = 0; w < sweeps.size(); ++w) {
    const std::string& v = sweeps[w].values[pick[w]];
    run.overrides.push_back(sweeps[w].key + "=" + v);
    if (sweeps[w].key == "seed") seed = "seed-" + for_path(v);
    else group += "_" + for_path(sweeps[w].key) + "-" + for_path(v);
  }
  run.group = group;
  run.label = seed.empty() ? group : group + "/" + seed;
  return run;
}

// sbatch options: names of letters, digits and '-', scalar values; those the script sets from the
// study itself are refused.
std::vector<std::pair<std::string, std::string>> read_slurm_options(MapReader& top) {
  std::vector<std::pair<std::string, std::string>> out;
  const YAML::Node slurm = top.child("slurm");
  if (!given(slurm)) return out;
  if (!slurm.IsMap()) top.fail("slurm", "must be a mapping of sbatch options to values (e.g. {time: \"02:00:00\"})");
  for (const auto& kv : slurm) {
    const std::string option = kv.first.Scalar();
    const std::string key = "slurm." + option;
    if (option.empty() || option[0] == '-' ||
        option.find_first_not_of("abcdefghijklmnopqrstuvwxyz0123456789-") != std::string::npos)
      top.fail(key, "an sbatch option's long name without the dashes (time, partition, account, mem)");
    for (const char* set : {"array", "ntasks", "cpus-per-task", "output"})
      if (option == set)
        top.fail(key, "set by gsdem from the study (one array task per run, of ranks_per_run tasks of threads_per_run "
                      "cores each, logs in the study's directory)");
    if (!kv.second.IsScalar()) top.fail(key, "must be a single value");
    if (!fits_sbatch_line(kv.second.Scalar()))
      top.fail(key, "cannot hold spaces or quotes (an #SBATCH line is not read by a shell)");
    out.emplace_back(option, kv.second.Scalar());
  }
  return out;
}

}  // namespace

Study load_study(const std::string& path, const std::string& out_dir) {
  const YAML::Node root = load_yaml_file(path, "study");
  Study s;
  s.source = path;
  MapReader top(root, "", s.source, "study");
  s.name = top.get<std::string>("name", fs::path(path).stem().string());
  const std::string default_scene = top.get<std::string>("scene", "");
  const std::vector<std::string> common = assignments(top, "set", s.source);
  s.threads_per_run = top.get<int>("threads_per_run", 1);
  if (s.threads_per_run < 1) top.fail("threads_per_run", "must be at least 1");
  s.ranks_per_run = top.get<int>("ranks_per_run", 1);
  if (s.ranks_per_run < 1) top.fail("ranks_per_run", "must be at least 1");
  if (s.ranks_per_run > 1 && !built_with_mpi())
    top.fail("ranks_per_run", "this gsdem is built without MPI: its runs step in one process (ranks_per_run: 1)");
  {
    MapReader out(top.child("output"), "output", s.source, "study");
    // Written in the study, the directory is beside the study file; the default is in the
    // current directory, as -o.
    const auto dir = out.optional<std::string>("directory");
    s.directory = dir ? (fs::path(path).parent_path() / *dir).lexically_normal().string() : "out/studies/" + s.name;
    out.check_all_used();
  }
  if (!out_dir.empty()) s.directory = out_dir;
  s.pressures_Pa = read_grid(top);
  s.reference = top.get<std::string>("reference", "");
  s.slurm_options = read_slurm_options(top);
  const std::vector<Sweep> sweeps = read_sweeps(top);
  const std::vector<Case> cases = read_cases(top, default_scene, s.source);
  top.check_all_used();

  // Scenes are named relative to the study file.
  const fs::path here = fs::path(path).parent_path();
  // Counted before any is made (each run's scene is loaded below): a sweep's product can be
  // beyond reason, or beyond a 64-bit count.
  if (cases.size() > kMaxStudyRuns)
    top.fail("cases", std::to_string(cases.size()) + " cases, more than the " + std::to_string(kMaxStudyRuns) +
                          " runs a study may have");
  std::size_t combinations = 1;
  for (const Sweep& w : sweeps) {
    if (w.values.size() > kMaxStudyRuns / combinations / cases.size())
      top.fail("sweep", "its lists make more than the " + std::to_string(kMaxStudyRuns) +
                            " runs a study may have (cases x the product of the lists' lengths)");
    combinations *= w.values.size();
  }
  std::set<std::string> directories;  // each run its own
  for (const Case& c : cases)
    for (std::size_t index = 0; index < combinations; ++index) {
      StudyRun run = run_of(c, common, sweeps, index);
      run.scene_path = fs::path(c.scene).is_absolute() ? c.scene : (here / c.scene).lexically_normal().string();
      run.directory = (fs::path(s.directory) / run.label).string();
      if (!directories.insert(run.directory).second)
        top.fail("sweep", "two runs would share the directory " + run.directory + " (a value given twice, or two that "
                          "name the same directory)");
      // The run's scene must load: refused here, before any run starts.
      try {
        run.elements = total_count(load_scene(run.scene_path, run.overrides).classes);
      } catch (const std::exception& e) {
        throw SceneError("study '" + s.source + "': run " + run.label + " cannot start: " + e.what());
      }
      s.runs.push_back(run);
    }
  if (!s.reference.empty() && std::none_of(s.runs.begin(), s.runs.end(), [&](const StudyRun& r) { return r.group == s.reference; })) {
    std::string groups;
    for (const StudyRun& r : s.runs)
      if (groups.find("'" + r.group + "'") == std::string::npos) groups += (groups.empty() ? "'" : ", '") + r.group + "'";
    top.fail("reference", "'" + s.reference + "' is not a group of the study (its groups: " + groups + ")");
  }
  return s;
}

}  // namespace gsdem
