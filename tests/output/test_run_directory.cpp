// run.json pieces: the scene as JSON, a failed run's status.
#include <catch2/catch.hpp>
#include <unistd.h>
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
  RunDirectory out(dir, sim, true, true);
  out.finish(sim, "something broke");
  std::ifstream in(std::filesystem::path(dir) / "run.json");
  const nlohmann::json j = nlohmann::json::parse(in);
  CHECK(j["status"] == "failed");
  CHECK(j["error"] == "something broke");
  CHECK(j["elements"].size() == 4);
}

TEST_CASE("a run directory is locked while a run writes it: a second run into it is refused", "[run_directory]") {
  const Scene s = test::scene_from(test::base_scene("hcss"));
  Simulation sim(s);
  const std::string dir = "test_run_directory_locked";
  std::filesystem::remove_all(dir);
  {
    RunDirectory first(dir, sim, true, true);
    // The second would truncate the first's history.csv: refused before it opens a file.
    CHECK_THROWS_WITH(RunDirectory(dir, sim, true, true), Catch::Contains("is in use by another gsdem run") &&
                                                        Catch::Contains("another -o"));
    // Without --overwrite too: the directory holds the running one's files, and is said to be in
    // use (with the pid), not to hold an earlier run.
    CHECK_THROWS_WITH(RunDirectory(dir, sim, true, false),
                      Catch::Contains("is in use by another gsdem run (pid " + std::to_string(::getpid()) + ")"));
    first.finish(sim);
    std::ifstream in(std::filesystem::path(dir) / "history.csv");
    std::string header;
    CHECK(std::getline(in, header));
    CHECK(header.rfind("time_s,phase", 0) == 0);
  }
  // Released with the run: the directory can be written again.
  CHECK_NOTHROW(RunDirectory(dir, sim, true, true));
}

TEST_CASE("the reserve that lets the last run.json be written on a full disk is gone at the end", "[run_directory]") {
  const Scene s = test::scene_from(test::base_scene("hcss"));
  Simulation sim(s);
  const std::string dir = "test_run_directory_reserve";
  std::filesystem::remove_all(dir);
  RunDirectory out(dir, sim, true, true);
  CHECK(std::filesystem::file_size(std::filesystem::path(dir) / ".gsdem.reserve") == 256 * 1024);
  out.finish(sim);
  CHECK_FALSE(std::filesystem::exists(std::filesystem::path(dir) / ".gsdem.reserve"));
}

TEST_CASE("a run into an earlier run's directory is refused unless --overwrite, which clears it first", "[run_directory]") {
  namespace fs = std::filesystem;
  const Scene s = test::scene_from(test::base_scene("hcss"));
  Simulation sim(s);
  const std::string dir = "test_run_directory_overwrite";
  fs::remove_all(dir);
  RunDirectory(dir, sim, true, false).finish(sim);  // a new directory needs no flag
  fs::create_directories(fs::path(dir) / "particles");
  std::ofstream(fs::path(dir) / "particles" / "stale.vtp") << "an earlier run's snapshot";
  CHECK_THROWS_WITH(RunDirectory(dir, sim, true, false),
                    Catch::Contains("holds an earlier run") && Catch::Contains("--overwrite"));
  CHECK(fs::exists(fs::path(dir) / "run.json"));  // refused before anything was touched
  {
    RunDirectory again(dir, sim, true, true);
    again.finish(sim);
  }
  CHECK_FALSE(fs::exists(fs::path(dir) / "particles" / "stale.vtp"));
  CHECK(fs::exists(fs::path(dir) / "run.json"));
}

TEST_CASE("a run never clears a directory that holds no run, even with --overwrite", "[run_directory]") {
  namespace fs = std::filesystem;
  const Scene s = test::scene_from(test::base_scene("hcss"));
  Simulation sim(s);
  const std::string dir = "test_run_directory_not_a_run";
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(fs::path(dir) / "thesis.tex") << "months of work";
  CHECK_THROWS_WITH(RunDirectory(dir, sim, true, true),
                    Catch::Contains("holds no gsdem run") && Catch::Contains("thesis.tex"));
  CHECK(fs::exists(fs::path(dir) / "thesis.tex"));
  fs::remove(fs::path(dir) / "thesis.tex");
  CHECK_NOTHROW(RunDirectory(dir, sim, true, false).finish(sim));  // an empty directory is fine
}
