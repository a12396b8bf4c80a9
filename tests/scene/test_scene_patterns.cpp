// The scene's patterns: a surface file placed in the flask (scaled, moved), fixed, carried by the
// plate or moving; refused when it pokes out of the flask or is open where sand would get in. (The
// example step pattern squeezed, coarse: tests/output/test_output_vtk.cpp, which draws its walls.)
#include <catch2/catch.hpp>

#include "scene/scene.hpp"
#include "step/simulation.hpp"
#include "support.hpp"

using namespace gsdem;
using V = Eigen::Vector3d;

namespace {
std::string box_scene(const std::string& patterns, const std::string& more = "") {
  return test::base_scene("hcss", "flask: {shape: box, width_m: 0.1, depth_m: 0.06}\npatterns: " + patterns + "\n" + more);
}
const std::string kStep = test::example("patterns/step.stl");
}  // namespace

TEST_CASE("a pattern is read, scaled and moved into the flask", "[scene_patterns][surface_file]") {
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

TEST_CASE("a pattern that pokes out of the flask, is open off it, or moves without a velocity is refused by key", "[scene_patterns][surface_file]") {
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
  CHECK(carried_depth_m(hanging) == Approx(0.024));  // a plate lowered onto the bed starts this much higher
  CHECK(carried_depth_m(test::scene_from(box_scene("[{file: " + kStep + ", scale: 0.001}]"))) == 0);
  // Moving at its velocity, it must stay in the flask until the phases end (base_scene: a fill of
  // 0.01 s): 2 m/s sideways takes it 20 mm, past the box's wall 10 mm away; 0.5 m/s (5 mm) does not.
  const std::string moving = ", scale: 0.001, translate_m: [0.005, 0, 0.01], motion: velocity, velocity_m_per_s: ";
  CHECK_THROWS_WITH(test::scene_from(box_scene("[{file: " + kStep + moving + "[2.0, 0, 0]}]")),
                    Catch::Contains("patterns.0.velocity_m_per_s") && Catch::Contains("would leave the flask"));
  CHECK_NOTHROW(test::scene_from(box_scene("[{file: " + kStep + moving + "[0.5, 0, 0]}]")));
  CHECK_THROWS_WITH(test::scene_from(box_scene("[{file: " + kStep + ", scale: 0.001}]", "insertion: {height_m: 0.02}\n")),
                    Catch::Contains("insertion.height_m") && Catch::Contains("above the patterns' top"));
}
