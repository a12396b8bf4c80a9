// run.json pieces: the scene as JSON, a failed run's status.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>

#include "output/run_directory.hpp"
#include "support.hpp"

using namespace gsdem;

TEST_CASE("YAML scalars become JSON numbers, booleans and strings", "[run_directory]") {
  const nlohmann::json j = yaml_to_json(YAML::Load("{a: 1, b: 2.5e-3, c: true, d: [x, 3], e: '650'}"));
  CHECK(j["a"] == 1);
  CHECK(j["b"] == 2.5e-3);
  CHECK(j["c"] == true);
  CHECK(j["d"][0] == "x");
  CHECK(j["d"][1] == 3);
  CHECK(j["e"] == 650);  // a quoted number is still a number once in JSON
}

TEST_CASE("a failed run says so in run.json, with the error", "[run_directory]") {
  const Scene s = test::scene_from(test::base_scene("hcss"));
  Simulation sim(s);
  const std::string dir = "test_run_directory_failed";
  std::filesystem::remove_all(dir);
  RunDirectory out(dir, sim, true);
  out.finish(sim, "something broke");
  std::ifstream in(std::filesystem::path(dir) / "run.json");
  const nlohmann::json j = nlohmann::json::parse(in);
  CHECK(j["status"] == "failed");
  CHECK(j["error"] == "something broke");
  CHECK(j["elements"].size() == 4);
}
