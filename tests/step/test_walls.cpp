// Walls: a resting sphere carries m g; the cylinder pushes back along the radius; the plate
// presses down and its load is what the servo and the history read.
#include <catch2/catch.hpp>

#include "step/simulation.hpp"
#include "support.hpp"

using namespace gsdem;
using V = Eigen::Vector3d;

TEST_CASE("a sphere resting on the bottom carries m g", "[walls]") {
  const Scene s = test::scene_from(test::base_scene("hcss, damping, gravity"));
  Particles p;
  test::place(p, s, 1, V(0.003, -0.002, s.classes[1].diameter_m / 2 + 1e-4));
  Simulation sim(s, p);
  for (int k = 0; k < 40000; ++k) sim.step();  // ~0.1 s: settled
  const double mg = sim.particles().mass[0] * s.gravity_m_per_s2;
  CHECK(sim.loads().bottom_N == Approx(mg).epsilon(1e-6));
  CHECK(sim.particles().v(0).norm() < 1e-6);
  // Its overlap is the shell's static deflection m g / k_s.
  const double k_s = s.classes[1].shell_stiffness_N_per_m;
  CHECK(s.classes[1].diameter_m / 2 - sim.particles().x(0).z() == Approx(mg / k_s).epsilon(1e-4));
  CHECK(sim.sample(PhaseType::kFill).bottom_pressure_Pa == Approx(mg / (M_PI * 0.025 * 0.025)).epsilon(1e-6));
}

TEST_CASE("a sphere pushed against the cylinder is pushed back along the radius", "[walls]") {
  const Scene s = test::scene_from(test::base_scene("hcss"));
  const double R = s.classes[2].diameter_m / 2, overlap = 5e-5;
  const double rho = 0.025 - R + overlap;
  const V dir = V(3, 4, 0).normalized();
  Particles p;
  test::place(p, s, 2, rho * dir + V(0, 0, 0.05));
  Simulation sim(s, p);
  const V f(sim.particles().force.data());
  CHECK(f.normalized().dot(-dir) == Approx(1.0).epsilon(1e-12));
  CHECK(f.norm() == Approx(s.classes[2].shell_stiffness_N_per_m * overlap).epsilon(1e-9));
  CHECK(sim.loads().side_N == Approx(f.norm()).epsilon(1e-12));
}

TEST_CASE("the plate presses down on a sphere under it; its load is the reaction", "[walls]") {
  const Scene s = test::scene_from(test::base_scene("hcss"));
  const double R = s.classes[2].diameter_m / 2;
  Particles p;
  test::place(p, s, 2, V(0, 0, 0.05));
  Simulation sim(s, p);
  sim.plate().present = true;
  sim.plate().z_m = 0.05 + R - 1e-4;
  sim.step();
  CHECK(sim.loads().plate_N == Approx(s.classes[2].shell_stiffness_N_per_m * 1e-4).epsilon(1e-6));
  CHECK(sim.particles().force[2] == Approx(-sim.loads().plate_N));
}

TEST_CASE("a sphere sliding on the bottom carries mu F_n until it rolls at 5/7 of its speed", "[walls][hard]") {
  // Classical mechanics of a sphere launched without spin on a floor with Coulomb friction mu:
  // while it slides, friction mu m g decelerates it (v = v0 - mu g t) and spins it up; it rolls
  // from t = 2 v0 / (7 mu g) on, at v = 5/7 v0 with omega R = v (no rolling resistance here).
  const Scene s = test::scene_from(test::base_scene("hcss, damping, friction, gravity"));
  const double mu = s.wall_material.friction, g = s.gravity_m_per_s2, v0 = 0.5;
  Particles p;
  const double R = s.classes[1].diameter_m / 2;
  test::place(p, s, 1, V(-0.015, 0, R - 1e-5));
  Simulation sim(s, p);
  for (int k = 0; k < 40000; ++k) sim.step();  // settled on the bottom
  sim.particles().v(0) = V(v0, 0, 0);
  const double t0 = sim.time_s(), t_roll = 2 * v0 / (7 * mu * g);
  bool checked_sliding = false;
  while (sim.time_s() - t0 < 1.6 * t_roll) {
    sim.step();
    const double t = sim.time_s() - t0;
    if (!checked_sliding && t >= 0.5 * t_roll) {
      // Sliding: the deceleration is mu g (the spring's start-up transient is a few microseconds).
      CHECK(sim.particles().v(0).x() == Approx(v0 - mu * g * t).epsilon(2e-3));
      CHECK(sim.particles().w(0).y() * R == Approx(2.5 * mu * g * t).epsilon(5e-3));
      checked_sliding = true;
    }
  }
  CHECK(checked_sliding);
  CHECK(sim.particles().v(0).x() == Approx(5.0 / 7.0 * v0).epsilon(5e-3));
  CHECK(sim.particles().w(0).y() * R == Approx(sim.particles().v(0).x()).epsilon(5e-3));
}

TEST_CASE("a box flask's walls: bottom, four sides, plate (its footprint: tests/scene/test_flask.cpp)", "[walls]") {
  Flask box;
  box.shape = FlaskShape::kBox;
  box.width_m = 0.1;
  box.depth_m = 0.06;
  const WallTable t = flask_walls(box);
  REQUIRE(t.size() == 6);  // bottom, four sides, plate
  CHECK(t.walls[0].role == WallRole::kBottom);
  for (int w = 1; w <= 4; ++w) CHECK(t.walls[w].role == WallRole::kSide);
  CHECK(t.plate == 5);
  // Each side's plane: the gap of the centre from it.
  const V x(0.03, -0.02, 0.05);
  CHECK(plane_gap_m(t.walls[1], x) == Approx(0.08));  // x = -0.05
  CHECK(plane_gap_m(t.walls[2], x) == Approx(0.02));  // x = +0.05
  CHECK(plane_gap_m(t.walls[3], x) == Approx(0.01));  // y = -0.03
  CHECK(plane_gap_m(t.walls[4], x) == Approx(0.05));  // y = +0.03
  Flask cylinder;
  CHECK(flask_walls(cylinder).size() == 3);
}

TEST_CASE("a sphere pushed against a box flask's side is pushed back along its normal", "[walls]") {
  const Scene s = test::scene_from(test::base_scene("hcss", "flask: {shape: box, width_m: 0.1, depth_m: 0.06}\n"));
  const double R = s.classes[2].diameter_m / 2, overlap = 5e-5;
  Particles p;
  test::place(p, s, 2, V(0.05 - R + overlap, 0.01, 0.05));
  Simulation sim(s, p);
  const V f(sim.particles().force.data());
  CHECK(f.normalized().dot(V(-1, 0, 0)) == Approx(1.0).epsilon(1e-12));
  CHECK(f.norm() == Approx(s.classes[2].shell_stiffness_N_per_m * overlap).epsilon(1e-9));
  CHECK(sim.loads().side_N == Approx(f.norm()).epsilon(1e-12));
  // The side pressure is over the box's perimeter up to the bed's top.
  const Sample smp = sim.sample(PhaseType::kFill);
  CHECK(smp.side_pressure_Pa == Approx(f.norm() / (0.32 * (0.05 + R))).epsilon(1e-12));
}
