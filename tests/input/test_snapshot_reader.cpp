// Starting from a saved packing: a snapshot read back is the state that was written (ids, classes,
// positions, velocities, spins, layers, initial positions), from a .vtp, a .pvd or a run directory;
// a snapshot of another element table is refused with a message that says why.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <memory>

#include "output/run_directory.hpp"
#include "input/snapshot_reader.hpp"
#include "support.hpp"

using namespace gsdem;
namespace fs = std::filesystem;

namespace {
// A short fill of 942 elements written to `dir` (one per test case: ctest runs them side by side) (snapshots at 0, 2 and 3 ms: the fill's end).
std::unique_ptr<Simulation> filled(const std::string& dir) {
  const Scene s = test::scene_from(test::base_scene("hcss, damping, friction, cohesion, gravity",
      "phases: [{type: fill, min_time_s: 0.003, max_time_s: 0.003}]\n"
      "output: {every_s: 0.002, history_every_s: 0.001, layers: 5}\n"));
  auto sim = std::make_unique<Simulation>(s);
  fs::remove_all(dir);
  RunDirectory out(dir, *sim, true, true);
  sim->run(out);
  out.finish(*sim);
  return sim;
}
}  // namespace

TEST_CASE("a snapshot read back is the state written at the end of the fill", "[snapshot]") {
  const std::string dir = "test_snapshot_fill";
  const auto fill = filled(dir);
  const Simulation& sim = *fill;
  const Particles& a = sim.particles();
  CHECK(snapshot_file(dir) == (fs::path(dir) / "particles" / "particles_000002.vtp").string());  // the phase's end
  CHECK(snapshot_file(dir + "/particles.pvd") == snapshot_file(dir));
  for (const std::string& path : {dir, dir + "/particles.pvd", snapshot_file(dir)}) {
    const Particles b = read_particles_snapshot(path, sim.scene().classes, sim.scene().material.density_kg_per_m3);
    REQUIRE(b.size() == a.size());
    CHECK(b.id == a.id);
    CHECK(b.cls == a.cls);
    CHECK(b.layer == a.layer);
    CHECK(*std::min_element(b.layer.begin(), b.layer.end()) == 0);  // layers assigned at the fill's end
    CHECK(b.pos == a.pos);  // binary appended doubles: exact
    CHECK(b.vel == a.vel);
    CHECK(b.omega == a.omega);
    CHECK(b.initial_pos == a.initial_pos);
    CHECK(b.mass == a.mass);
  }
}

TEST_CASE("a run starts from a saved packing and goes on from it", "[snapshot]") {
  const std::string dir = "test_snapshot_fill_2";
  const auto fill = filled(dir);
  const Scene s = test::scene_from(test::base_scene("hcss, damping, friction, cohesion, gravity",
      "insertion: {from: " + fs::absolute(dir).string() + "}\n"
      "phases: [{type: squeeze, max_time_s: 0.001}]\n"));
  // The core starts from no file: such a scene's packing is read here, by start_packing.
  CHECK_THROWS_WITH(Simulation(s), Catch::Contains("start_packing"));
  Simulation sim(s, start_packing(s));
  // The same elements at the same places (the run re-sorts them in space: compare by id).
  const auto by_id = [](const Particles& p) {
    std::vector<double> x(p.pos.size());
    for (std::size_t i = 0; i < p.size(); ++i)
      for (int c = 0; c < 3; ++c) x[3 * p.id[i] + c] = p.pos[3 * i + c];
    return x;
  };
  CHECK(by_id(sim.particles()) == by_id(fill->particles()));
  CHECK(sim.time_s() == 0);
  ObserverList none;
  sim.run(none);
  CHECK(sim.phases_done().front().type == PhaseType::kSqueeze);
  CHECK(sim.plate().present);
}

TEST_CASE("a snapshot of another element table, or no snapshot, is refused", "[snapshot]") {
  const std::string dir = "test_snapshot_fill_3";
  filled(dir);
  const Scene other = test::scene_from("sand: {preset: \"650\", elements: 3181}\neffects: [hcss]\nphases: [{type: fill, max_time_s: 0.01}]\n");
  CHECK_THROWS_WITH(read_particles_snapshot(dir, other.classes, 2185), Catch::Contains("radius") && Catch::Contains("same sand and element count"));
  CHECK_THROWS_WITH(read_particles_snapshot("no_such_run", other.classes, 2185), Catch::Contains("no_such_run"));
  std::ofstream("test_snapshot_empty.pvd") << "<VTKFile type=\"Collection\"><Collection></Collection></VTKFile>\n";
  CHECK_THROWS_WITH(read_particles_snapshot("test_snapshot_empty.pvd", other.classes, 2185), Catch::Contains("without any DataSet"));
  // In a scene: the key is named, and a squeeze may come first only with a packing to start from.
  CHECK_THROWS_WITH(test::scene_from(test::base_scene("hcss", "insertion: {from: no_such_run}\n")), Catch::Contains("insertion.from"));
  CHECK_THROWS_WITH(test::scene_from(test::base_scene("hcss", "phases: [{type: squeeze, max_time_s: 0.01}]\n")),
                    Catch::Contains("insertion.from"));
}
