// The scene's sand section (solver/scene/scene_sand.cpp): the element table a scene resolves to,
// the stiffness per diameter from another count's table, and what the echo keeps of it.
#include <catch2/catch.hpp>

#include <filesystem>

#include "support.hpp"

using namespace gsdem;

TEST_CASE("auto takes the paper's table where it prints one, and the echo says which it took", "[scene]") {
  YAML::Node root = YAML::Load(test::base_scene("hcss, damping"));
  Scene s = parse_scene(root, "test");
  CHECK(s.table == "paper");
  CHECK(s.resolved_yaml["sand"]["table"].as<std::string>() == "paper");
  CHECK_FALSE(s.resolved_yaml["sand"]["core_ratio"]);  // a paper table has its own element law
  apply_override(root, "sand.elements=1000");
  s = parse_scene(root, "test");
  CHECK(s.resolved_yaml["sand"]["table"].as<std::string>() == "identified");
  // Identified: the echo names the element law it used, #650's (Table 2: d_c = 0.888 d_e).
  CHECK(s.resolved_yaml["sand"]["core_ratio"].as<double>() == 0.888);
  CHECK(s.resolved_yaml["sand"]["shell_to_core_stiffness"].as<double>() == 0.20);
}

TEST_CASE("a sieve-file sand: its file found beside the scene, its solid volume, and an echo that reads back",
          "[scene]") {
  YAML::Node root = YAML::Load(test::base_scene("hcss, damping"));
  root["sand"] = YAML::Load("{sieve_file: ten_to_one.csv, elements: 50, solid_volume_m3: 1.0e-5}");
  const Scene s = parse_scene(root, test::source_file("tests/fixtures/sands/scene.yaml"));
  CHECK(s.sand == "custom");
  // Found beside the scene file, and made absolute (the echo goes to a run directory elsewhere).
  CHECK(s.sieve_file ==
        std::filesystem::absolute(test::source_file("tests/fixtures/sands/ten_to_one.csv")).lexically_normal().string());
  REQUIRE(s.classes.size() == 2);
  CHECK(s.classes[0].diameter_m / s.classes[1].diameter_m == Approx(10).epsilon(1e-12));  // 1.0 / 0.1 mm
  // The echo has the file (its full path), the solid volume and no preset: read back, the same.
  CHECK_FALSE(s.resolved_yaml["sand"]["preset"]);
  CHECK(s.resolved_yaml["sand"]["solid_volume_m3"].as<double>() == 1.0e-5);
  const Scene again = parse_scene(s.resolved_yaml, "echo");
  CHECK(again.classes[1].count == s.classes[1].count);
  CHECK(test::canonical_yaml(again.resolved_yaml) == test::canonical_yaml(s.resolved_yaml));
}

TEST_CASE("stiffness per diameter from a reference table: Table 4's diameters with Table 2's k/d", "[scene]") {
  // A bed of linear springs has one stress-strain curve at any element size when k grows as d;
  // sand.stiffness_from_elements keeps each class's k/d from the reference table, class by sieve.
  YAML::Node root = YAML::Load(test::base_scene("hcss, damping"));
  apply_override(root, "sand.elements=3181");
  apply_override(root, "sand.stiffness_from_elements=942");
  const Scene s = parse_scene(root, "test");
  REQUIRE(s.table == "paper");
  REQUIRE(s.classes.size() == 4);
  // Table 2's largest class: d_e 10.1 mm, k_c 361135, k_s 72227 N/m; Table 4's: d_e 6.76 mm.
  CHECK(s.classes[0].diameter_m == 6.76e-3);
  CHECK(s.classes[0].core_stiffness_N_per_m == Approx(361135 * 6.76 / 10.1).epsilon(1e-12));
  CHECK(s.classes[0].shell_stiffness_N_per_m == Approx(72227 * 6.76 / 10.1).epsilon(1e-12));
  // Table 2's smallest: 3.58 mm, k_s 42931; Table 4's: 2.39 mm.
  CHECK(s.classes[3].shell_stiffness_N_per_m == Approx(42931 * 2.39 / 3.58).epsilon(1e-12));
  // The echo keeps the key, and parses back to the same table.
  const Scene again = parse_scene(s.resolved_yaml, "echo");
  CHECK(again.classes[3].shell_stiffness_N_per_m == s.classes[3].shell_stiffness_N_per_m);
  // Against the reference count itself it changes nothing.
  apply_override(root, "sand.elements=942");
  const Scene same = parse_scene(root, "test");
  CHECK(same.classes[1].shell_stiffness_N_per_m == 60718);
  // A reference too small to keep every class (10 elements drop the 0.300 mm sieve's) is refused.
  apply_override(root, "sand.stiffness_from_elements=10");
  CHECK_THROWS_WITH(parse_scene(root, "test"), Catch::Contains("sand.stiffness_from_elements") &&
                                                   Catch::Contains("no class from the 0.3 mm sieve"));
  apply_override(root, "sand.stiffness_from_elements=0");
  CHECK_THROWS_WITH(parse_scene(root, "test"), Catch::Contains("sand.stiffness_from_elements") &&
                                                   Catch::Contains("at least 1"));
}

TEST_CASE("the paper's #650 names the preset; an unquoted # in YAML is explained", "[scene]") {
  YAML::Node root = YAML::Load(test::base_scene("hcss, damping"));
  root["sand"]["preset"] = "#650";
  const Scene s = parse_scene(root, "test");
  CHECK(s.sand == "650");
  CHECK(s.table == "paper");  // Table 2 found under its plain name
  CHECK(s.resolved_yaml["sand"]["preset"].as<std::string>() == "650");
  const YAML::Node commented = YAML::Load("sand:\n  preset: #650\n  elements: 942\neffects: [hcss]\nphases: [{type: fill}]\n");
  CHECK_THROWS_WITH(parse_scene(commented, "test"), Catch::Contains("sand.preset") && Catch::Contains("starts a comment") &&
                                                        Catch::Contains("\"#650\""));
}
