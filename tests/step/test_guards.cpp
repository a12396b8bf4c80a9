// The guards stop a run that has gone wrong with a message naming the element, instead of letting
// NaNs or escaped elements run on.
#include <catch2/catch.hpp>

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
  Simulation sim(s, std::move(p));
  try {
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
  CHECK_NOTHROW(check_state(p, f, plate, 0, 0));
  p.pos[3 * 1 + 2] = std::numeric_limits<double>::quiet_NaN();
  CHECK_THROWS_WITH(check_state(p, f, plate, 42, 1e-3), Contains("step 42") && Contains("element 1") && Contains("position is not finite"));
  p.pos[3 * 1 + 2] = 0.01;
  p.vel[0] = std::numeric_limits<double>::infinity();
  CHECK_THROWS_WITH(check_state(p, f, plate, 0, 0), Contains("element 0") && Contains("velocity is not finite"));
  p.vel[0] = 0;
  p.pos[2] = -0.01;
  CHECK_THROWS_WITH(check_state(p, f, plate, 0, 0), Contains("below the bottom"));
  p.pos[2] = 0.01;
  p.pos[3] = f.radius_m + 0.01;
  CHECK_THROWS_WITH(check_state(p, f, plate, 0, 0), Contains("side wall"));
  p.pos[3] = 0.01;
  plate.present = true;
  plate.z_m = 0.005;
  CHECK_THROWS_WITH(check_state(p, f, plate, 0, 0), Contains("above the squeeze plate"));
  plate.z_m = 0.02;
  CHECK_NOTHROW(check_state(p, f, plate, 0, 0));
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
