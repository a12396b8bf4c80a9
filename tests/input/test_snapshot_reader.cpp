// Starting from a saved packing: a snapshot read back is the state that was written (ids, classes,
// positions, velocities, spins, layers, initial positions), from a .vtp, a .pvd or a run directory,
// and from the pieces a run on several ranks writes (in id order); a snapshot of another element
// table is refused with a message that says why.
#include <catch2/catch.hpp>
#include <vtkCellArray.h>
#include <vtkFieldData.h>
#include <vtkPointData.h>
#include <vtkPoints.h>

#include <filesystem>
#include <fstream>
#include <memory>

#include "output/output_vtk.hpp"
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
// The elements begin..end of a snapshot's polydata, with all their point data and its field data:
// the piece one rank of several would write.
vtkSmartPointer<vtkPolyData> piece_of(vtkPolyData* pd, vtkIdType begin, vtkIdType end) {
  auto out = vtkSmartPointer<vtkPolyData>::New();
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetDataTypeToDouble();
  auto verts = vtkSmartPointer<vtkCellArray>::New();
  out->GetPointData()->CopyAllocate(pd->GetPointData(), end - begin);
  for (vtkIdType i = begin; i < end; ++i) {
    const vtkIdType k = points->InsertNextPoint(pd->GetPoint(i));
    out->GetPointData()->CopyData(pd->GetPointData(), i, k);
    verts->InsertNextCell(1, &k);
  }
  out->SetPoints(points);
  out->SetVerts(verts);
  out->GetFieldData()->ShallowCopy(pd->GetFieldData());
  return out;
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

TEST_CASE("a snapshot in pieces, as several ranks write it, reads back as the whole packing in id order",
          "[snapshot]") {
  const std::string dir = "test_snapshot_pieces";
  const auto fill = filled(dir + "_fill");
  const Simulation& sim = *fill;
  const Particles& a = sim.particles();
  const vtkSmartPointer<vtkPolyData> whole = particles_polydata(sim, sim.sample(PhaseType::kFill));
  // Three ranks, each its third of the elements; the first rank writes the index and the .pvd.
  fs::remove_all(dir);
  const vtkIdType n = whole->GetNumberOfPoints(), cut[4] = {0, n / 3, n / 2, n};
  for (int r = 0; r < 3; ++r) {
    PvdSeries series(dir, "particles", "zlib", Piece{r, 3});
    series.write(piece_of(whole, cut[r], cut[r + 1]), 0.003);
    CHECK(fs::exists(fs::path(dir) / "particles" / ("particles_000000_" + std::to_string(r) + ".vtp")));
  }
  CHECK(snapshot_file(dir) == (fs::path(dir) / "particles" / "particles_000000.pvtp").string());
  const Particles b = read_particles_snapshot(dir, sim.scene().classes, sim.scene().material.density_kg_per_m3);
  REQUIRE(b.size() == a.size());
  CHECK(std::is_sorted(b.id.begin(), b.id.end()));
  for (std::size_t k = 0; k < b.size(); ++k) {
    const std::size_t i = std::find(a.id.begin(), a.id.end(), b.id[k]) - a.id.begin();
    REQUIRE(i < a.size());
    CHECK(b.cls[k] == a.cls[i]);
    CHECK(b.layer[k] == a.layer[i]);
    CHECK(b.x(k) == a.x(i));
    CHECK(b.v(k) == a.v(i));
  }
  // A piece missing, or damaged beyond what VTK's parser survives: refused naming it.
  const fs::path piece = fs::path(dir) / "particles" / "particles_000000_1.vtp";
  fs::rename(piece, piece.string() + ".away");
  CHECK_THROWS_WITH(read_particles_snapshot(dir, sim.scene().classes, 2185),
                    Catch::Contains("particles_000000_1.vtp: no such piece"));
  std::string deep = "<VTKFile>";
  for (int k = 0; k < 100000; ++k) deep += "<a>";
  std::ofstream(piece) << deep;
  CHECK_THROWS_WITH(read_particles_snapshot(dir, sim.scene().classes, 2185),
                    Catch::Contains("particles_000000_1.vtp: XML elements nested more than 64 deep"));
}
