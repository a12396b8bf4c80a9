// The scene's patterns: a surface file placed in the flask (scaled, moved), fixed, carried by the
// plate or moving; refused when it pokes out of the flask or is open where sand would get in; and
// the example step pattern squeezed, coarse.
#include <catch2/catch.hpp>

#include "output/output_vtk.hpp"
#include "scene/scene.hpp"
#include "step/simulation.hpp"
#include "support.hpp"

#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkPolyData.h>

using namespace gsdem;
using V = Eigen::Vector3d;

namespace {
std::string box_scene(const std::string& patterns, const std::string& more = "") {
  return test::base_scene("hcss", "flask: {shape: box, width_m: 0.1, depth_m: 0.06}\npatterns: " + patterns + "\n" + more);
}
const std::string kStep = test::example("patterns/step.stl");
}  // namespace

TEST_CASE("a pattern is read, scaled and moved into the flask", "[scene_patterns]") {
  const Scene s = test::scene_from(box_scene("[{file: " + kStep + ", scale: 0.001, translate_m: [0.005, 0, 0]}]"));
  REQUIRE(s.patterns.size() == 1);
  const Pattern& p = s.patterns[0];
  CHECK(p.name == "step");
  CHECK(p.motion == Pattern::Motion::kFixed);
  Eigen::Vector3d lo = V::Constant(1), hi = -lo;
  for (const V& x : p.mesh.vertices) lo = lo.cwiseMin(x), hi = hi.cwiseMax(x);
  CHECK((lo - V(-0.030, -0.020, 0)).norm() < 1e-12);
  CHECK((hi - V(0.040, 0.020, 0.024)).norm() < 1e-12);
  CHECK(p.volume_m3 == Approx(50400e-9).epsilon(1e-12));
  CHECK(insertion_floor_m(s) == Approx(0.024));
}

TEST_CASE("a pattern that pokes out of the flask, is open off it, or moves without a velocity is refused by key", "[scene_patterns]") {
  CHECK_THROWS_WITH(test::scene_from(box_scene("[{file: " + kStep + "}]")),  // in mm, read as m: 70 m long
                    Catch::Contains("patterns.0.file") && Catch::Contains("intersects the flask"));
  // Lifted off the bottom it is still closed (its base is a face): a pattern in mid-air.
  CHECK_NOTHROW(test::scene_from(box_scene("[{file: " + kStep + ", scale: 0.001, translate_m: [0, 0, 0.01]}]")));
  CHECK_THROWS_WITH(test::scene_from(box_scene("[{file: " + kStep + ", scale: 0.001, motion: velocity}]")),
                    Catch::Contains("patterns.0.motion") && Catch::Contains("velocity_m_per_s"));
  CHECK_THROWS_WITH(test::scene_from(box_scene("[{file: " + kStep + ", scale: 0.001, motion: sideways}]")),
                    Catch::Contains("patterns.0.motion"));
  // On the plate it hangs below the plate's face (z <= 0 in its frame).
  CHECK_THROWS_WITH(test::scene_from(box_scene("[{file: " + kStep + ", scale: 0.001, motion: plate}]")),
                    Catch::Contains("below the plate's face"));
  const Scene hanging = test::scene_from(box_scene("[{file: " + kStep + ", scale: 0.001, translate_m: [0, 0, -0.024], motion: plate}]"));
  CHECK(hanging.patterns[0].motion == Pattern::Motion::kWithPlate);
  CHECK(insertion_floor_m(hanging) == 0);
  CHECK_THROWS_WITH(test::scene_from(box_scene("[{file: " + kStep + ", scale: 0.001}]", "insertion: {height_m: 0.02}\n")),
                    Catch::Contains("insertion.height_m") && Catch::Contains("above the patterns' top"));
}

TEST_CASE("the step pattern squeezed, coarse: no element inside it, and it carries the sand's load", "[scene_patterns][hard]") {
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
    if (tris[t].normal.z() > 0.99) top_load += load_N[t], top_contacts += contacts[t];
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
