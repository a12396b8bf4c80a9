// Each phase type's part in a run (step/phases.cpp): what it does at its start, before each step
// and at its end, and the condition that ends it early, on a bed of two elements.
#include <catch2/catch.hpp>

#include "step/diagnostics.hpp"
#include "step/phases.hpp"
#include "support.hpp"

using namespace gsdem;

namespace {
struct Bed {
  Scene scene = test::scene_from(test::base_scene("hcss, gravity"));
  Particles particles;
  Plate plate;
  double time_s = 0.3, start_s = 0.1, pressure_Pa = 0;
  Bed() {
    test::place(particles, scene, 2, Eigen::Vector3d(0, 0, 0.01));
    test::place(particles, scene, 0, Eigen::Vector3d(0.01, 0, 0.03));
  }
  PhaseView view(const Phase& p) { return {p, plate, particles, scene, time_s, start_s, pressure_Pa}; }
};
Phase of(PhaseType t) {
  Phase p;
  p.type = t;
  return p;
}
}  // namespace

TEST_CASE("fill: no plate; settled after min_time_s once the energy has risen and fallen below the threshold", "[phases]") {
  Bed b;
  Phase p = of(PhaseType::kFill);
  p.min_time_s = 0.15;
  p.kinetic_energy_per_element_J = 1e-7;
  b.plate.present = true;
  PhaseView v = b.view(p);
  const PhaseKind& fill = phase_kind(PhaseType::kFill);
  fill.start(v);
  CHECK_FALSE(b.plate.present);
  const PhaseSample calm{5e-8, 1e-6}, moving{2e-7, 1e-6}, never_fell{5e-8, 8e-8};
  CHECK(std::string(fill.ended(v, &calm)) == "settled");
  CHECK(fill.ended(v, &moving) == nullptr);
  CHECK(fill.ended(v, &never_fell) == nullptr);  // inserted at rest: not settled yet
  CHECK(fill.ended(v, nullptr) == nullptr);       // only a sample can tell
  b.time_s = 0.2;                                 // 0.1 s into the phase, before min_time_s
  CHECK(fill.ended(v, &calm) == nullptr);
  // Its end gives the elements their layers by height.
  fill.end(v);
  CHECK(b.particles.layer[0] < b.particles.layer[1]);
}

TEST_CASE("squeeze: the plate start_gap_m above the bed, moving down, until the target pressure", "[phases]") {
  Bed b;
  Phase p = of(PhaseType::kSqueeze);
  p.start_gap_m = 1e-3;
  p.speed_m_per_s = 0.05;
  p.target_pressure_Pa = 0.98e6;
  PhaseView v = b.view(p);
  const PhaseKind& squeeze = phase_kind(PhaseType::kSqueeze);
  squeeze.start(v);
  REQUIRE(b.plate.present);
  CHECK(b.plate.z_m == Approx(bed_top_m(b.particles) + 1e-3));
  CHECK(b.plate.vz_m_per_s == -0.05);
  b.pressure_Pa = 0.97e6;
  CHECK(squeeze.ended(v, nullptr) == nullptr);
  b.pressure_Pa = 0.98e6;
  CHECK(std::string(squeeze.ended(v, nullptr)) == "target pressure");
  CHECK(squeeze.reaches_target());
  squeeze.end(v);
  CHECK(b.plate.vz_m_per_s == 0);
  // A plate already down stays where it is; one that would start above the flask starts at its top.
  b.plate.z_m = 0.02;
  squeeze.start(v);
  CHECK(b.plate.z_m == 0.02);
  b.plate.present = false;
  p.start_gap_m = 1.0;
  squeeze.start(v);
  CHECK(b.plate.z_m == b.scene.flask.height_m);
}

TEST_CASE("hold: the servo's speed is 4 x the relative pressure error times servo_speed_m_per_s, limited to it", "[phases]") {
  Bed b;
  Phase p = of(PhaseType::kHold);
  p.target_pressure_Pa = 1e6;
  p.servo_speed_m_per_s = 0.05;
  PhaseView v = b.view(p);
  const PhaseKind& hold = phase_kind(PhaseType::kHold);
  b.pressure_Pa = 0.9e6;  // 10 % short: down at 0.4 x 0.05
  hold.before_step(v);
  CHECK(b.plate.vz_m_per_s == Approx(-0.02));
  b.pressure_Pa = 1.05e6;  // 5 % over: up at 0.2 x 0.05
  hold.before_step(v);
  CHECK(b.plate.vz_m_per_s == Approx(0.01));
  b.pressure_Pa = 0;  // far short: the servo's limit
  hold.before_step(v);
  CHECK(b.plate.vz_m_per_s == Approx(-0.05));
  CHECK(hold.ended(v, nullptr) == nullptr);  // a hold ends at its max_time_s
  CHECK_FALSE(hold.reaches_target());
}

TEST_CASE("release: the plate lifted at speed_m_per_s, stopped at the end", "[phases]") {
  Bed b;
  Phase p = of(PhaseType::kRelease);
  p.speed_m_per_s = 0.02;
  PhaseView v = b.view(p);
  const PhaseKind& release = phase_kind(PhaseType::kRelease);
  release.start(v);
  CHECK(b.plate.vz_m_per_s == 0.02);
  release.end(v);
  CHECK(b.plate.vz_m_per_s == 0);
}
