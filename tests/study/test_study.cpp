// The study file: cases x sweeps expanded into runs with their overrides, directories and groups;
// a study that cannot run is refused before any run, naming the key.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>

#include "study/study.hpp"
#include "support.hpp"

using namespace gsdem;
using Catch::Matchers::Contains;

namespace {
// A study file in the test's folder, its scene tiny-squeeze by absolute path.
std::string study_file(const std::string& name, const std::string& body) {
  const std::string path = name + ".yaml";
  std::ofstream(path) << "scene: " << test::example("tiny-squeeze.yaml") << "\n" << body;
  return path;
}
}  // namespace

TEST_CASE("cases x sweeps: one run each, the seed averaged over within a group", "[study]") {
  const Study s = load_study(study_file("sweeps", "set: {output.every_s: 0.1}\n"
                                                   "sweep: {material.friction: [0.3, 0.7], seed: [1, 2, 3]}\n"
                                                   "cases:\n  - {name: a}\n  - {name: b, set: {walls.friction: 0.2}}\n"
                                                   "output: {directory: out/sweeps}\n"));
  REQUIRE(s.runs.size() == 12);  // 2 cases x 2 frictions x 3 seeds
  CHECK(s.name == "sweeps");
  const StudyRun& r = s.runs[4];  // case a, friction 0.7, seed 2 (the last sweep varies fastest)
  CHECK(r.group == "a_material.friction-0.7");
  CHECK(r.label == "a_material.friction-0.7/seed-2");
  CHECK(r.directory == "out/sweeps/a_material.friction-0.7/seed-2");
  CHECK(r.overrides == std::vector<std::string>{"output.every_s=0.1", "material.friction=0.7", "seed=2"});
  CHECK(s.runs[7].overrides[1] == "walls.friction=0.2");  // the case's set after the study's
  CHECK(s.pressures_Pa.front() == 2e4);
  CHECK(s.pressures_Pa.back() == 0.98e6);
  CHECK(s.pressures_Pa.size() == 12);
  CHECK(s.pressures_Pa[1] / s.pressures_Pa[0] == Approx(s.pressures_Pa[11] / s.pressures_Pa[10]));  // a log grid
  // -o replaces output.directory.
  CHECK(load_study("sweeps.yaml", "elsewhere").runs[0].directory == "elsewhere/a_material.friction-0.3/seed-1");
}

TEST_CASE("without cases, one case named after the scene; list values pass as flow YAML", "[study]") {
  const Study s = load_study(study_file("plain", "sweep: {effects: [[hcss, damping, gravity], [hcss, gravity]]}\n"));
  REQUIRE(s.runs.size() == 2);
  CHECK(s.runs[0].overrides == std::vector<std::string>{"effects=[hcss, damping, gravity]"});
  CHECK(s.runs[1].label == "tiny-squeeze_effects-_hcss__gravity_");
  CHECK(s.directory == "out/studies/plain");
}

TEST_CASE("a study that cannot run stops before any run, naming the key", "[study]") {
  CHECK_THROWS_WITH(load_study(study_file("bad1", "sweeep: {seed: [1]}\n")),
                    Contains("study 'bad1.yaml' line 2: sweeep: unknown key"));
  CHECK_THROWS_WITH(load_study(study_file("bad2", "sweep:\n  seed: []\n")), Contains("line 3: sweep.seed: must be a non-empty list"));
  CHECK_THROWS_WITH(load_study(study_file("bad3", "cases:\n  - {name: x, scene: no_such.yaml}\n")),
                    Contains("run x cannot start") && Contains("no_such.yaml': cannot open file"));
  CHECK_THROWS_WITH(load_study(study_file("bad4", "sweep: {materia.friction: [0.3]}\n")),
                    Contains("cannot start") && Contains("(--set): materia: unknown key"));
  CHECK_THROWS_WITH(load_study(study_file("bad5", "sweep: {material.friction: [-1]}\n")),
                    Contains("material.friction") && Contains("must not be negative"));
  CHECK_THROWS_WITH(load_study(study_file("bad6", "cases:\n  - {name: a}\n  - {name: a}\n")), Contains("cases.1.name: 'a' names two cases"));
  CHECK_THROWS_WITH(load_study(study_file("bad7", "cases:\n  - {name: a/b}\n")), Contains("cases.0.name") && Contains("directory"));
  CHECK_THROWS_WITH(load_study(study_file("bad8", "pressures_Pa: [1e5, 5e4]\n")), Contains("pressures_Pa: must increase"));
  CHECK_THROWS_WITH(load_study("no_such_study.yaml"), Contains("study 'no_such_study.yaml': cannot open file"));
}

TEST_CASE("a study whose runs would share a directory, leave the study's or be beyond count is refused", "[study]") {
  // A value given twice, or two values that name one directory ('1' and 1; a/b and a_b).
  CHECK_THROWS_WITH(load_study(study_file("dup1", "sweep: {seed: [1, 1]}\n")),
                    Contains("sweep") && Contains("share the directory") && Contains("seed-1"));
  CHECK_THROWS_WITH(load_study(study_file("dup2", "sweep: {seed: [1, '1']}\n")), Contains("share the directory"));
  CHECK_THROWS_WITH(load_study(study_file("dup3", "sweep: {name: [a/b, a_b]}\n")), Contains("share the directory"));
  CHECK_THROWS_WITH(load_study(study_file("dup4", "sweep: {seed: [1], seed: [2]}\n")),
                    Contains("sweep.seed") && Contains("given twice"));
  // A case named for no directory of its own, or for the study's parent.
  for (const char* name : {"..", "."})
    CHECK_THROWS_WITH(load_study(study_file("dots", std::string("cases:\n  - {name: '") + name + "'}\n")),
                      Contains("cases.0.name") && Contains("not dots alone"));
  // 1000 x 1000 runs, and seven lists of 1000 (10^21: past a 64-bit count), refused before any
  // scene is loaded.
  std::string thousand = "[";
  for (int k = 0; k < 1000; ++k) thousand += (k ? ", " : "") + std::to_string(k + 1);
  thousand += "]";
  CHECK_THROWS_WITH(load_study(study_file("huge", "sweep: {seed: " + thousand + ", material.friction: " + thousand + "}\n")),
                    Contains("sweep") && Contains("more than the 10000 runs"));
  std::string seven = "sweep: {";
  for (const char* key : {"seed", "a", "b", "c", "d", "e", "f"}) seven += std::string(key) + ": " + thousand + ", ";
  seven += "}\n";
  CHECK_THROWS_WITH(load_study(study_file("overflow", seven)), Contains("more than the 10000 runs"));
  // A study file that is a directory, or megabytes.
  std::filesystem::create_directories("study_dir.yaml");
  CHECK_THROWS_WITH(load_study("study_dir.yaml"), Contains("study 'study_dir.yaml': is a directory"));
  std::ofstream("study_big.yaml") << "scene: x\n#" << std::string(2 << 20, 'x') << "\n";
  CHECK_THROWS_WITH(load_study("study_big.yaml"), Contains("study 'study_big.yaml'") && Contains("more than the 1 MB"));
}
