// The output contract (docs/output.md) read back through VTK, history.csv and run.json included.
#include <catch2/catch.hpp>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkPointData.h>
#include <vtkXMLPolyDataReader.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>

#include "output/output_vtk.hpp"
#include "output/run_directory.hpp"
#include "support.hpp"

using namespace gsdem;
namespace fs = std::filesystem;
using V = Eigen::Vector3d;

TEST_CASE("a run directory holds the contract's files with the contract's arrays", "[output]") {
  Scene s = test::scene_from(test::base_scene("hcss, damping, friction, cohesion, gravity",
      "phases: [{type: fill, min_time_s: 0.004, max_time_s: 0.004}, {type: squeeze, max_time_s: 0.002}]\n"
      "output: {every_s: 0.002, history_every_s: 0.001}\n"));
  const std::string dir = "test_output_run";
  fs::remove_all(dir);
  Simulation sim(s);
  {
    RunDirectory out(dir, sim, true, true);
    sim.run(out);
    out.finish(sim);
  }
  for (const char* f : {"particles.pvd", "walls.pvd", "history.csv", "run.json", "scene.yaml"}) CHECK(fs::exists(fs::path(dir) / f));
  CHECK(fs::exists(fs::path(dir) / "particles" / "particles_000003.vtp"));  // t = 0, 2, 4, 6 ms

  auto reader = vtkSmartPointer<vtkXMLPolyDataReader>::New();
  reader->SetFileName((fs::path(dir) / "particles" / "particles_000003.vtp").c_str());
  reader->Update();
  vtkPolyData* pd = reader->GetOutput();
  REQUIRE(pd->GetNumberOfPoints() == 942);
  CHECK(pd->GetNumberOfVerts() == 942);
  struct A {
    const char* name;
    int components;
    int type;
  };
  for (const A a : {A{"id", 1, VTK_LONG_LONG}, A{"class", 1, VTK_INT}, A{"radius", 1, VTK_DOUBLE}, A{"core_radius", 1, VTK_DOUBLE},
                    A{"velocity", 3, VTK_DOUBLE}, A{"angular_velocity", 3, VTK_DOUBLE}, A{"force", 3, VTK_DOUBLE},
                    A{"coordination", 1, VTK_INT}, A{"layer", 1, VTK_INT}, A{"initial_position", 3, VTK_DOUBLE}}) {
    INFO(a.name);
    vtkDataArray* arr = pd->GetPointData()->GetArray(a.name);
    REQUIRE(arr);
    CHECK(arr->GetNumberOfComponents() == a.components);
    CHECK((arr->GetDataType() == a.type || (a.type == VTK_LONG_LONG && arr->GetDataType() == VTK_LONG)));
  }
  // Ids are a permutation of 0..N-1; layers were assigned at the end of the fill: 5 equal counts.
  vtkDataArray* ids = pd->GetPointData()->GetArray("id");
  std::vector<int> seen(942, 0), per_layer(5, 0);
  for (vtkIdType i = 0; i < 942; ++i) ++seen.at(static_cast<int>(ids->GetTuple1(i)));
  CHECK(std::count(seen.begin(), seen.end(), 1) == 942);
  vtkDataArray* layer = pd->GetPointData()->GetArray("layer");
  for (vtkIdType i = 0; i < 942; ++i) ++per_layer.at(static_cast<int>(layer->GetTuple1(i)));
  for (int c : per_layer) CHECK(std::abs(c - 942 / 5) <= 1);
  CHECK(pd->GetFieldData()->GetArray("TimeValue")->GetTuple1(0) == Approx(0.006).margin(1e-5));

  std::ifstream pvd(fs::path(dir) / "particles.pvd");
  const std::string text((std::istreambuf_iterator<char>(pvd)), std::istreambuf_iterator<char>());
  CHECK(text.find("file=\"particles/particles_000003.vtp\"") != std::string::npos);
  CHECK(text.find("timestep=\"0.006") != std::string::npos);

  std::ifstream h(fs::path(dir) / "history.csv");
  std::string header, row;
  std::getline(h, header);
  CHECK(header == "time_s,phase,plate_z_m,plate_pressure_Pa,side_pressure_Pa,bottom_pressure_Pa,void_fraction,"
                  "kinetic_energy_J,contacts,mean_coordination,max_overlap_over_shell,max_core_interpenetration,max_speed_m_per_s,max_core_in_wall,dt_s,"
                  "plate_speed_m_per_s,rammed_height_m");
  int rows = 0;
  while (std::getline(h, row)) ++rows;
  CHECK(rows == 7);  // t = 0 .. 6 ms every 1 ms

  std::ifstream js(fs::path(dir) / "run.json");
  const nlohmann::json j = nlohmann::json::parse(js);
  CHECK(j["status"] == "finished");
  CHECK(j["element_count"] == 942);
  CHECK(j["steps"].get<long>() == sim.steps());
  CHECK(j["dt_s"].get<double>() == sim.time_step().dt_s);
  CHECK(j["elements"].size() == 4);
  CHECK(j["scene"]["material"]["friction"] == 0.5);
  CHECK(j["outputs"]["particles"] == "particles.pvd");
  CHECK(j["phases"][1]["type"] == "squeeze");
}

TEST_CASE("a whole file is written where a file can be, and refused with the reason elsewhere", "[output]") {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / "gsdem_test_atomic";
  fs::remove_all(dir);
  fs::create_directories(dir / "sub");
  write_file_atomically((dir / "a.yaml").string(), "x: 1\n");
  std::ifstream in(dir / "a.yaml");
  CHECK(std::string(std::istreambuf_iterator<char>(in), {}) == "x: 1\n");
  CHECK(file_target_problem((dir / "a.yaml").string()).empty());  // it may be replaced
  CHECK(file_target_problem((dir / "new.yaml").string()).empty());
  CHECK(file_target_problem((dir / "sub").string()) == (dir / "sub").string() + " is a directory: name a file in it");
  CHECK(file_target_problem("/") == "/ is a directory: name a file in it");
  CHECK(file_target_problem((dir / "sub/").string()).find("is a directory") != std::string::npos);
  CHECK(file_target_problem((dir / "none" / "a.yaml").string()) ==
        (dir / "none" / "a.yaml").string() + ": no folder " + (dir / "none").string() + " to write it in");
  // Nothing is written beside a refused target (a '.sub.tmp' was left before).
  CHECK_THROWS_WITH(write_file_atomically((dir / "sub").string(), "x"), Catch::Contains("is a directory"));
  CHECK(std::distance(fs::directory_iterator(dir), fs::directory_iterator()) == 2);
  fs::remove_all(dir);
}

TEST_CASE("walls data updated in place equals walls data made anew", "[output]") {
  Scene s = test::scene_from(test::base_scene("hcss, gravity", "phases: [{type: fill, max_time_s: 0.001}]\n"));
  Simulation sim(s);
  const auto same = [](vtkPolyData* a, vtkPolyData* b) {
    REQUIRE(a->GetNumberOfPoints() == b->GetNumberOfPoints());
    for (vtkIdType i = 0; i < a->GetNumberOfPoints(); ++i)
      for (int c = 0; c < 3; ++c) CHECK(a->GetPoint(i)[c] == b->GetPoint(i)[c]);
    for (const char* f : {"TimeValue", "step", "plate_z_m", "plate_pressure_Pa", "void_fraction", "side_pressure_Pa", "bottom_pressure_Pa"})
      CHECK(vtkDataArray::SafeDownCast(a->GetFieldData()->GetAbstractArray(f))->GetTuple1(0) ==
            vtkDataArray::SafeDownCast(b->GetFieldData()->GetAbstractArray(f))->GetTuple1(0));
  };
  auto kept = walls_polydata(sim, sim.sample(PhaseType::kFill));
  sim.plate().present = true;  // the plate came: the shape changed, it must be made anew
  sim.plate().z_m = 0.17;  // at the top: no element is above it (the guards would stop the run)
  CHECK_FALSE(update_walls_polydata(kept, sim, sim.sample(PhaseType::kSqueeze)));
  kept = walls_polydata(sim, sim.sample(PhaseType::kSqueeze));
  for (int k = 0; k < 20; ++k) sim.step();
  sim.plate().z_m = 0.169;  // it moved
  const Sample now = sim.sample(PhaseType::kSqueeze);
  REQUIRE(update_walls_polydata(kept, sim, now));
  same(kept, walls_polydata(sim, now));
  CHECK(kept->GetPoint(2 * 72)[2] == Approx(0.169).epsilon(1e-6));  // points are floats
}

TEST_CASE("particles data updated in place equals particles data made anew", "[output]") {
  Scene s = test::scene_from(test::base_scene("hcss, damping, friction, cohesion, gravity",
                                              "phases: [{type: fill, max_time_s: 0.004}]\n"));
  Simulation sim(s);
  auto kept = particles_polydata(sim, sim.sample(PhaseType::kFill));
  const std::vector<std::int64_t> order = sim.particles().id;
  for (int k = 0; k < 400; ++k) sim.step();  // falling: neighbour lists rebuilt, storage re-ordered
  REQUIRE(sim.particles().id != order);  // (what the kept arrays must follow)
  const Sample now = sim.sample(PhaseType::kFill);
  REQUIRE(update_particles_polydata(kept, sim, now));
  auto fresh = particles_polydata(sim, now);
  const auto values = [](vtkDataArray* a) {
    std::vector<double> v(a->GetNumberOfValues());
    for (vtkIdType i = 0; i < a->GetNumberOfTuples(); ++i)
      for (int c = 0; c < a->GetNumberOfComponents(); ++c)
        v[i * a->GetNumberOfComponents() + c] = a->GetComponent(i, c);
    return v;
  };
  CHECK(values(kept->GetPoints()->GetData()) == values(fresh->GetPoints()->GetData()));
  vtkPointData* a = kept->GetPointData();
  REQUIRE(a->GetNumberOfArrays() == fresh->GetPointData()->GetNumberOfArrays());
  for (int k = 0; k < a->GetNumberOfArrays(); ++k) {
    INFO(a->GetArrayName(k));
    CHECK(values(a->GetArray(k)) == values(fresh->GetPointData()->GetArray(a->GetArrayName(k))));
  }
  for (const char* f : {"TimeValue", "step", "plate_z_m", "void_fraction"})
    CHECK(kept->GetFieldData()->GetArray(f)->GetTuple1(0) ==
          fresh->GetFieldData()->GetArray(f)->GetTuple1(0));
  CHECK(kept->GetFieldData()->GetArray("step")->GetTuple1(0) == 400);
}

TEST_CASE("a continued .pvd series lists the checkpoint's snapshots again and drops later ones", "[output]") {
  const std::string dir = "test_pvd_continued";
  fs::remove_all(dir);
  const Scene s = test::scene_from(test::base_scene("hcss"));
  const Simulation sim(s);
  const auto data = walls_polydata(sim, sim.sample(PhaseType::kFill));
  PvdSeries::Entries at_checkpoint;
  {
    PvdSeries series(dir, "walls");
    for (int k = 0; k < 4; ++k) {
      series.write(data, 0.01 * k);
      if (k == 1) at_checkpoint = series.entries();
    }
    series.sync_new();
  }
  PvdSeries continued(dir, "walls", "zlib", at_checkpoint);
  CHECK(continued.count() == 2);
  CHECK(fs::exists(fs::path(dir) / "walls" / "walls_000001.vtp"));
  CHECK_FALSE(fs::exists(fs::path(dir) / "walls" / "walls_000002.vtp"));
  continued.write(data, 0.015);
  CHECK(fs::exists(fs::path(dir) / "walls" / "walls_000002.vtp"));
  std::ifstream in(fs::path(dir) / "walls.pvd");
  const std::string pvd((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  CHECK(pvd.find("timestep=\"0.015\"") != std::string::npos);
  CHECK(pvd.find("timestep=\"0.02\"") == std::string::npos);
  // A snapshot the checkpoint lists but the disk does not hold: refused, named.
  fs::remove(fs::path(dir) / "walls" / "walls_000000.vtp");
  CHECK_THROWS_WITH(PvdSeries(dir, "walls", "zlib", at_checkpoint),
                    Catch::Contains("walls_000000.vtp") && Catch::Contains("missing"));
}

TEST_CASE("snapshots compressed with zlib, lz4 or none read back the same arrays", "[output]") {
  const Scene s = test::scene_from(test::base_scene("hcss, gravity"));
  const Simulation sim(s);
  const auto data = particles_polydata(sim, sim.sample(PhaseType::kFill));
  std::map<std::string, std::uintmax_t> bytes;
  for (const char* compression : {"zlib", "lz4", "none"}) {
    const std::string dir = std::string("test_pvd_") + compression;
    fs::remove_all(dir);
    PvdSeries(dir, "particles", compression).write(data, 0.0);
    const std::string file = dir + "/particles/particles_000000.vtp";
    bytes[compression] = fs::file_size(file);
    auto reader = vtkSmartPointer<vtkXMLPolyDataReader>::New();
    reader->SetFileName(file.c_str());
    reader->Update();
    vtkPolyData* back = reader->GetOutput();
    REQUIRE(back->GetNumberOfPoints() == static_cast<vtkIdType>(sim.particles().size()));
    vtkDataArray* radius = back->GetPointData()->GetArray("radius");
    REQUIRE(radius);
    for (vtkIdType i = 0; i < back->GetNumberOfPoints(); ++i) REQUIRE(radius->GetTuple1(i) == sim.particles().radius[i]);
    for (int k = 0; k < 3; ++k) CHECK(back->GetPoint(7)[k] == sim.particles().pos[3 * 7 + k]);
  }
  INFO("zlib " << bytes["zlib"] << ", lz4 " << bytes["lz4"] << ", none " << bytes["none"] << " bytes");
  CHECK(bytes["zlib"] < bytes["lz4"]);
  CHECK(bytes["lz4"] < bytes["none"]);
  CHECK_THROWS_WITH(PvdSeries("test_pvd_bad", "particles", "gzip"), Catch::Contains("zlib, lz4 or none"));
}

TEST_CASE("the step pattern squeezed, coarse: no element inside it, and it carries the sand's load", "[output][hard]") {
  // examples/pattern-step.yaml with 300 elements (the same solid: larger ones) and a fast plate.
  const Scene s = load_scene(test::example("pattern-step.yaml"),
                             {"sand.elements=300", "phases.0.min_time_s=0.2", "phases.0.kinetic_energy_per_element_J=1e-6",
                              "phases.1.speed_m_per_s=0.2", "phases.2.max_time_s=0.01"});
  Simulation sim(s);
  RunObserver none;
  sim.run(none);
  REQUIRE(sim.target_reached());
  // The step's solid: |y| < 20 mm and (|x| < 35 mm below 12 mm, or |x| < 17.5 mm below 24 mm).
  const auto inside_step = [](const V& x) {
    return std::abs(x.y()) < 0.02 && ((std::abs(x.x()) < 0.035 && x.z() < 0.012) || (std::abs(x.x()) < 0.0175 && x.z() < 0.024));
  };
  for (std::size_t i = 0; i < sim.particles().size(); ++i) CHECK_FALSE(inside_step(sim.particles().x(i)));
  // The pattern carries part of the plate's load; its top faces are touched.
  const V f = sim.mesh_forces_N().at(0);
  CHECK(-f.z() > 0.05 * sim.loads().plate_N);  // pushed down
  std::vector<double> load_N;
  std::vector<int> contacts;
  sim.triangle_loads(load_N, contacts);
  double top_load = 0;
  int top_contacts = 0;
  const std::vector<MeshTriangle>& tris = sim.meshes()[0].triangles();
  for (std::size_t t = 0; t < tris.size(); ++t)
    if (tris[t].normal.z() > 0.99) top_load += load_N[tris[t].id], top_contacts += contacts[tris[t].id];
  CHECK(top_contacts > 0);
  CHECK(top_load > 0);
  // The walls' output paints it: cell data pressure_Pa and contacts on the pattern's triangles.
  const auto pd = walls_polydata(sim, sim.sample(PhaseType::kHold));
  auto* wall = pd->GetCellData()->GetArray("wall");
  auto* pressure = pd->GetCellData()->GetArray("pressure_Pa");
  REQUIRE(wall);
  REQUIRE(pressure);
  int pattern_cells = 0;
  double painted = 0;
  for (vtkIdType c = 0; c < pd->GetNumberOfCells(); ++c)
    if (wall->GetTuple1(c) == 3) ++pattern_cells, painted += pressure->GetTuple1(c) > 0;
  CHECK(pattern_cells == static_cast<int>(tris.size()));
  CHECK(painted >= 4);
}
