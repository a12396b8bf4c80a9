// The scene file: defaults, overrides, the resolved echo. (Malformed scenes: fixtures/bad_scenes,
// run through the gsdem program by check_bad_scene.sh.)
#include <catch2/catch.hpp>

#include <filesystem>

#include "scene/effects.hpp"
#include "support.hpp"

using namespace gsdem;

TEST_CASE("defaults: the paper's flask, #650 Table 2, an adaptive t_c / 10", "[scene]") {
  const Scene s = test::scene_from(test::base_scene("hcss, damping, friction, cohesion, gravity"));
  CHECK(s.flask.radius_m == 0.025);
  CHECK(s.flask.height_m == 0.170);
  CHECK(s.table == "paper");
  CHECK(total_count(s.classes) == 942);
  CHECK(s.dt_fraction == 0.1);
  CHECK(s.dt_adaptive);
  CHECK(s.material.density_kg_per_m3 == 2185);
  CHECK(s.effects == (kHcss | kDamping | kFriction | kCohesion | kGravity));
}

TEST_CASE("overrides (--set) change any key, lists by index, and is validated like the file", "[scene]") {
  YAML::Node root = YAML::Load(test::base_scene("hcss, damping",
                                               "phases: [{type: fill}, {type: squeeze, target_pressure_Pa: 5.0e5}]\n"));
  apply_override(root, "seed=3");
  apply_override(root, "material.restitution=0.7");
  apply_override(root, "phases.1.target_pressure_Pa=2e5");
  apply_override(root, "sand.elements=500");
  const Scene s = parse_scene(root, "test");
  CHECK(s.seed == 3);
  CHECK(s.material.restitution == 0.7);
  CHECK(s.phases[1].target_pressure_Pa == 2e5);
  CHECK(s.table == "identified");  // the paper has no 500-element table
  CHECK(total_count(s.classes) == 500);
  apply_override(root, "material.restitution=7");
  // The value came from --set, not from a line of the file (its own parse would say line 1).
  CHECK_THROWS_WITH(parse_scene(root, "test"), Catch::Contains("material.restitution") && Catch::Contains("(--set)") &&
                                                   !Catch::Contains("line"));
  apply_override(root, "material.restitution=0.5");
  apply_override(root, "effects=[hcss, rolling]");
  CHECK_THROWS_WITH(parse_scene(root, "test"), Catch::Contains("(--set): effects") && Catch::Contains("needs 'friction'"));
  apply_override(root, "effects=[hcss]");
  apply_override(root, "flask=5");
  CHECK_THROWS_WITH(parse_scene(root, "test"), Catch::Contains("(--set): flask") && Catch::Contains("must be a mapping"));
  CHECK_THROWS_WITH(apply_override(root, "flask.radius_m=0.03"),
                    Catch::Contains("--set flask.radius_m: 'flask' is a value (5), not a section"));
  CHECK_THROWS_WITH(apply_override(root, "phases.9.speed_m_per_s=1"), Catch::Contains("past the end"));
  CHECK_THROWS_WITH(apply_override(root, "novalue"), Catch::Contains("key=value"));
}

TEST_CASE("the resolved scene echoes every default and parses back to the same scene", "[scene]") {
  const Scene s = test::scene_from(test::base_scene("hcss, damping, friction"));
  const Scene again = parse_scene(s.resolved_yaml, "echo");
  CHECK(again.material.friction == s.material.friction);
  CHECK(again.effects == s.effects);
  CHECK(again.phases.size() == s.phases.size());
  CHECK(again.phases[0].kinetic_energy_per_element_J == s.phases[0].kinetic_energy_per_element_J);
  CHECK(s.resolved_yaml["time_step"]["fraction_of_contact_time"].as<double>() == 0.1);
  CHECK(s.resolved_yaml["time_step"]["adaptive"].as<bool>());
  // A fixed dt_s is not adaptive, and says so.
  CHECK_FALSE(test::scene_from(test::base_scene("hcss", "time_step: {dt_s: 2.0e-6}\n")).resolved_yaml["time_step"]["adaptive"].as<bool>());
  CHECK(s.resolved_yaml["walls"]["friction"].as<double>() == 0.3);
}

TEST_CASE("the echo of every example scene is a fixed point: it parses back to itself", "[scene][surface_file]") {
  // The echo is what the readers recorded as they read; read again it must record the same, or a
  // run's scene.yaml would not be the run it describes.
  for (const auto& entry : std::filesystem::directory_iterator(test::source_file("examples"))) {
    if (entry.path().extension() != ".yaml") continue;
    INFO(entry.path().string());
    const Scene s = load_scene(entry.path().string());
    const Scene again = parse_scene(s.resolved_yaml, "echo");
    CHECK(test::canonical_yaml(again.resolved_yaml) == test::canonical_yaml(s.resolved_yaml));
    CHECK(total_count(again.classes) == total_count(s.classes));
    CHECK(again.phases.size() == s.phases.size());
  }
}

TEST_CASE("relative paths: beside the scene file when written in it, in the current directory on the command line",
          "[scene]") {
  namespace fs = std::filesystem;
  const fs::path here = fs::current_path();
  const std::string scene_file = test::source_file("examples/tiny-squeeze.yaml");
  const fs::path examples = fs::absolute(scene_file).parent_path().lexically_normal();
  // Not written: out/NAME in the current directory.
  CHECK(load_scene(scene_file).output_dir == (here / "out" / "tiny-squeeze").string());
  // Written in the file: beside it.
  YAML::Node root = load_yaml_file(scene_file, "scene");
  root["output"]["directory"] = "runs/a";
  CHECK(parse_scene(root, scene_file).output_dir == (examples / "runs" / "a").string());
  // Given with --set (or -o): in the current directory, whatever the file says.
  CHECK(load_scene(scene_file, {"output.directory=runs/b"}).output_dir == (here / "runs" / "b").string());
  CHECK(path_relative_to("insertion.from=bed/run.json", "/data") == "insertion.from=/data/bed/run.json");
  CHECK(path_relative_to("insertion.from=/abs/run.json", "/data") == "insertion.from=/abs/run.json");
  CHECK(path_relative_to("material.friction=0.3", "/data") == "material.friction=0.3");  // not a path
  // The echo names the directory absolutely: read back from a run directory, it is the same one.
  const Scene s = load_scene(scene_file, {"output.directory=runs/b"});
  CHECK(parse_scene(s.resolved_yaml, "/elsewhere/scene.yaml").output_dir == s.output_dir);
}

TEST_CASE("material.cohesion_law: the bridge by default, sjkr with its own key, each refusing the other's", "[scene]") {
  using Catch::Contains;
  const auto scene = [](const std::string& material) {
    return test::scene_from(test::base_scene("hcss, damping, friction, cohesion", "material: " + material + "\n"));
  };
  const Scene bridge = scene("{cohesion_strength_N_per_m: 160}");
  CHECK(bridge.material.cohesion_law == CohesionLaw::kBridge);
  CHECK(bridge.effects == (kHcss | kDamping | kFriction | kCohesion));
  CHECK(bridge.resolved_yaml["material"]["cohesion_law"].as<std::string>() == "bridge");
  const Scene sjkr = scene("{cohesion_law: sjkr, cohesion_energy_density_J_per_m3: 2.0e5}");
  CHECK(sjkr.material.cohesion_law == CohesionLaw::kSjkr);
  CHECK(sjkr.effects == (kHcss | kDamping | kFriction | kCohesion | kSjkr));
  CHECK(cohesion_strength(sjkr.material) == 2.0e5);
  CHECK(sjkr.resolved_yaml["material"]["cohesion_energy_density_J_per_m3"].as<double>() == 2.0e5);
  CHECK_FALSE(sjkr.resolved_yaml["material"]["cohesion_strength_N_per_m"]);
  // The echo reads back to the same scene.
  CHECK(test::scene_from(YAML::Dump(sjkr.resolved_yaml)).effects == sjkr.effects);
  CHECK_THROWS_WITH(scene("{cohesion_law: jkr}"), Contains("material.cohesion_law") && Contains("bridge or sjkr"));
  CHECK_THROWS_WITH(scene("{cohesion_law: sjkr, cohesion_strength_N_per_m: 160}"),
                    Contains("material.cohesion_strength_N_per_m") && Contains("belongs to the cohesion law 'bridge'"));
  CHECK_THROWS_WITH(scene("{cohesion_energy_density_J_per_m3: 2.0e5}"),
                    Contains("material.cohesion_energy_density_J_per_m3") && Contains("'sjkr'"));
  CHECK_THROWS_WITH(scene("{cohesion_law: sjkr}"),
                    Contains("material.cohesion_energy_density_J_per_m3") && Contains("must be positive"));
  // Stronger than the shells: 2 pi k R_eff >= k_shell would pull every contact into the cores.
  CHECK_THROWS_WITH(scene("{cohesion_law: sjkr, cohesion_energy_density_J_per_m3: 1.0e12}"),
                    Contains("material.cohesion_energy_density_J_per_m3") && Contains("give less than"));
}
