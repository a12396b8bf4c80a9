// The guards stop a run that has gone wrong with a message naming the element, instead of letting
// NaNs or escaped elements run on.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

#include "step/guards.hpp"
#include "step/simulation.hpp"
#include "support.hpp"

using namespace gsdem;
using V = Eigen::Vector3d;
using Catch::Matchers::Contains;

namespace {
Particles two_elements(const Scene& s, const V& a, const V& b) {
  Particles p;
  test::place(p, s, 2, a);
  test::place(p, s, 2, b);
  return p;
}

// Steps until the guards stop the run (or 1000 steps pass); returns the message, or "".
std::string run_until_stopped(const Scene& s, Particles p) {
  try {
    Simulation sim(s, std::move(p));
    for (int k = 0; k < 1000; ++k) sim.step();
  } catch (const StateError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST_CASE("check_state names the element and what is wrong with it", "[guards]") {
  const Scene s = test::scene_from(test::base_scene("hcss"));
  const Flask f = s.flask;
  Plate plate;
  Particles p = two_elements(s, V(0, 0, 0.01), V(0.01, 0, 0.01));
  const double dt = 1e-6, travel = 1e-4;  // 100 m/s at most
  CHECK_NOTHROW(check_state(p, f, plate, 0, 0, dt, travel));
  p.pos[3 * 1 + 2] = std::numeric_limits<double>::quiet_NaN();
  CHECK_THROWS_WITH(check_state(p, f, plate, 42, 1e-3, dt, travel), Contains("step 42") && Contains("element 1") && Contains("position is not finite"));
  p.pos[3 * 1 + 2] = 0.01;
  p.vel[0] = std::numeric_limits<double>::infinity();
  CHECK_THROWS_WITH(check_state(p, f, plate, 0, 0, dt, travel), Contains("element 0") && Contains("velocity is not finite"));
  p.vel[0] = 0;
  p.pos[2] = -0.01;
  CHECK_THROWS_WITH(check_state(p, f, plate, 0, 0, dt, travel), Contains("below the bottom"));
  p.pos[2] = 0.01;
  p.pos[3] = f.radius_m + 0.01;
  CHECK_THROWS_WITH(check_state(p, f, plate, 0, 0, dt, travel), Contains("side wall"));
  p.pos[3] = 0.01;
  plate.present = true;
  plate.z_m = 0.005;
  CHECK_THROWS_WITH(check_state(p, f, plate, 0, 0, dt, travel), Contains("above the squeeze plate"));
  plate.z_m = 0.02;
  CHECK_NOTHROW(check_state(p, f, plate, 0, 0, dt, travel));
  plate.present = false;
  p.pos[5] = f.height_m + 0.01;
  CHECK_THROWS_WITH(check_state(p, f, plate, 0, 0, dt, travel), Contains("element 1") && Contains("over its top"));
  p.pos[5] = 0.01;
  p.vel[4] = 99;
  CHECK_NOTHROW(check_state(p, f, plate, 0, 0, dt, travel));
  p.vel[4] = -101;
  CHECK_THROWS_WITH(check_state(p, f, plate, 0, 0, dt, travel),
                    Contains("element 1") && Contains("moves 0.000101 m per step") && Contains("cannot resolve"));
}

TEST_CASE("the speed limit is the stated fraction of the thinnest shell per step", "[guards]") {
  const Scene s = test::scene_from(test::base_scene("hcss"));
  Particles p;
  test::place(p, s, 0, V(0, 0, 0.01));
  test::place(p, s, 3, V(0.01, 0, 0.01));
  const double thinnest = s.classes[3].shell_m;
  CHECK(max_travel_per_step_m(p, s.guards) == Approx(0.5 * thinnest).epsilon(1e-12));
  GuardLimits strict;
  strict.max_shell_per_step = 0.1;
  CHECK(max_travel_per_step_m(p, strict) == Approx(0.1 * thinnest).epsilon(1e-12));
}

TEST_CASE("an element shot faster than the time step resolves stops the run by name", "[guards][hard]") {
  // #650's thinnest shell is 0.2 mm: the limit is 0.1 mm per step (29 m/s at this scene's fixed dt).
  const Scene s = test::scene_from(test::base_scene("hcss, damping", "time_step: {adaptive: false}\n"));
  Particles slow = two_elements(s, V(0, 0, 0.01), V(0.01, 0, 0.01)), fast = slow;
  const Simulation probe(s, slow);
  const double v_limit = max_travel_per_step_m(probe.particles(), s.guards) / probe.time_step().dt_s;
  slow.vel[3] = -0.9 * v_limit;
  fast.vel[3] = -1.1 * v_limit;
  CHECK(run_until_stopped(s, slow).empty());
  CHECK_THAT(run_until_stopped(s, fast), Contains("element 1") && Contains("cannot resolve"));
  // The adaptive step shortens for it instead (to half the limit per step), down to a tenth of the
  // cores' step: 5 times the fixed step's limit runs, 20 times is stopped.
  const Scene adaptive = test::scene_from(test::base_scene("hcss, damping", "time_step: {adaptive: true}\n"));
  fast.vel[3] = -5 * v_limit;
  CHECK(run_until_stopped(adaptive, fast).empty());
  fast.vel[3] = -20 * v_limit;
  CHECK_THAT(run_until_stopped(adaptive, fast), Contains("element 1") && Contains("cannot resolve"));
}

TEST_CASE("coincident centres stop the run with a message, never a NaN state run on", "[guards][hard]") {
  const Scene s = test::scene_from(test::base_scene("hcss, damping, friction, cohesion, gravity"));
  const std::string m = run_until_stopped(s, two_elements(s, V(0, 0, 0.01), V(0, 0, 0.01)));
  CHECK_THAT(m, Contains("not finite"));
}

TEST_CASE("gravity of 1e20 m/s^2 throws the elements through the bottom: stopped by name", "[guards][hard]") {
  const Scene s = test::scene_from(test::base_scene("hcss, damping, gravity", "gravity_m_per_s2: 1.0e20\n"));
  const std::string m = run_until_stopped(s, two_elements(s, V(0, 0, 0.01), V(0.01, 0, 0.01)));
  CHECK_THAT(m, Contains("below the bottom") || Contains("not finite"));
}

TEST_CASE("a sound run is not stopped", "[guards]") {
  const Scene s = test::scene_from(test::base_scene("hcss, damping, friction, cohesion, gravity"));
  CHECK(run_until_stopped(s, two_elements(s, V(0, 0, 0.003), V(0.006, 0, 0.003))).empty());
}

TEST_CASE("cores pressed through each other stop the run, or warn once and run on, as the scene says", "[guards][hard]") {
  // tiny-squeeze's cores overlap by 0.05 of the smaller core radius, each other's or a wall's, at
  // about 0.3 MPa (0.15 at the 0.98 MPa it reaches): a limit of 0.05 must stop it there.
  struct Rows : RunObserver {
    double deepest = 0, last_pressure_Pa = 0;
    void on_sample(const Simulation&, const Sample& s) override {
      deepest = std::max({deepest, s.max_core_interpenetration, s.max_core_in_wall});
      last_pressure_Pa = s.plate_pressure_Pa;
    }
  };
  const std::string tight = "guards.max_core_interpenetration=0.05";
  {
    Simulation sim(load_scene(test::example("tiny-squeeze.yaml"), {tight}));
    Rows rows;
    CHECK_THROWS_WITH(sim.run(rows), (Contains("cores pass through each other") || Contains("a core passes into a wall")) &&
                                         Contains("0.05"));
    CHECK(rows.deepest > 0.05);
    CHECK(rows.deepest < 0.06);  // stopped at the first sample past the limit
    CHECK(rows.last_pressure_Pa < 0.98e6);
  }
  {
    Simulation sim(load_scene(test::example("tiny-squeeze.yaml"), {tight, "guards.on_core_interpenetration=warn"}));
    Rows rows;
    sim.run(rows);
    CHECK(sim.target_reached());
    REQUIRE(sim.warnings().size() == 1);
    CHECK_THAT(sim.warnings()[0], (Contains("cores pass through each other") || Contains("a core passes into a wall")) &&
                                      Contains("0.05"));
    CHECK(rows.deepest > 0.1);
  }
  {
    // The default limit holds tiny-squeeze to 0.98 MPa.
    Simulation sim(load_scene(test::example("tiny-squeeze.yaml")));
    Rows rows;
    sim.run(rows);
    CHECK(sim.target_reached());
    CHECK(sim.warnings().empty());
    CHECK(rows.deepest < sim.scene().guards.max_core_interpenetration);
  }
}

TEST_CASE("a core pressed into a wall: measured against each wall, and stopped or warned like two cores", "[guards]") {
  const Scene s = test::scene_from(test::base_scene("hcss, damping"));
  const double R = s.classes[2].diameter_m / 2, rc = s.classes[2].core_diameter_m / 2;
  Plate plate;
  {
    // Each wall in turn: the centre 0.5 rc from the bottom, 0.3 rc from the side, 0.9 rc from the plate.
    Particles p;
    test::place(p, s, 2, V(0, 0, 0.5 * rc));
    test::place(p, s, 2, V(s.flask.radius_m - 0.3 * rc, 0, 0.05));
    test::place(p, s, 2, V(0, 0, 0.1));
    plate.present = true;
    plate.z_m = 0.1 + 0.9 * rc;
    WallTable walls = flask_walls(s.flask);
    const auto deepest = [&] {
      walls.follow(plate);
      return deepest_core_in_wall(p, walls);
    };
    WallCoreDepth d = deepest();
    CHECK(d.depth == Approx(0.7));
    CHECK(d.element == 1);
    CHECK(d.wall == WallRole::kSide);
    p.pos[3 * 1] = 0;  // off the side: the bottom's 0.5 is the deepest
    d = deepest();
    CHECK(d.depth == Approx(0.5));
    CHECK(d.wall == WallRole::kBottom);
    plate.z_m = 0.1 + 0.2 * rc;
    d = deepest();
    CHECK(d.depth == Approx(0.8));
    CHECK(d.wall == WallRole::kPlate);
    // A shell pressed flat against a wall, the core just touching it: 0.
    p.pos[2] = rc;
    plate.present = false;
    CHECK(deepest().depth == Approx(0).margin(1e-12));
    REQUIRE(R > rc);
  }
  struct Rows : RunObserver {
    double deepest = 0;
    void on_sample(const Simulation&, const Sample& s) override { deepest = std::max(deepest, s.max_core_in_wall); }
  };
  for (const char* policy : {"stop", "warn"}) {
    // An element placed with its core 0.7 of its radius inside the bottom (the bottom throws it out
    // at some 50 m/s: 0.5 ms of it).
    const Scene deep = test::scene_from(test::base_scene(
        "hcss, damping", std::string("guards: {on_core_interpenetration: ") + policy +
                             "}\nphases: [{type: fill, max_time_s: 0.0005}]\n"));
    Particles p;
    test::place(p, deep, 2, V(0, 0, 0.3 * rc));
    Simulation sim(deep, p);
    Rows rows;
    INFO(policy);
    if (std::string(policy) == "stop") {
      CHECK_THROWS_WITH(sim.run(rows), Contains("a core passes into a wall") && Contains("the bottom") &&
                                           Contains("element 0") && Contains("0.7 of its radius"));
    } else {
      sim.run(rows);
      REQUIRE(sim.warnings().size() == 1);
      CHECK_THAT(sim.warnings()[0], Contains("the bottom"));
    }
    CHECK(rows.deepest == Approx(0.7));
  }
}
