// What a run is expected to take (step/run_estimate.hpp): the phases' simulated times from the
// bed's heights, their steps at the adaptive step's typical values, and a measured step cost.
#include "step/run_estimate.hpp"

#include <cmath>

#include "step/diagnostics.hpp"
#include "support.hpp"

using namespace gsdem;


namespace {

// A fill from the insertion, a squeeze at 0.05 m/s to 0.98 MPa, a hold: the paper's phases.
Scene paper_phases(const std::string& time_step = "") {
  return test::scene_from(test::base_scene(
      "hcss, damping, friction, cohesion, gravity",
      "flask: {radius_m: 0.025, height_m: 0.17}\ninsertion: {height_m: 0.17}\n" + time_step +
          "phases:\n  - {type: fill, min_time_s: 0.1, max_time_s: 0.6}\n"
          "  - {type: squeeze, speed_m_per_s: 0.05, target_pressure_Pa: 0.98e6, start_gap_m: 0.001, max_time_s: 1.5}\n"
          "  - {type: hold, max_time_s: 0.05}\n"));
}

}  // namespace

TEST_CASE("the squeezed bed's void fraction: 0.60 filled, 0.29 at 0.98 MPa, straight between (Fig. 6)") {
  CHECK(squeezed_void_fraction(0) == Approx(0.60));
  CHECK(squeezed_void_fraction(0.98e6) == Approx(0.29));
  CHECK(squeezed_void_fraction(0.49e6) == Approx(0.445));
  CHECK(squeezed_void_fraction(1e9) == Approx(0.15));  // no bed squeezed solid
}

TEST_CASE("the phases' times from the bed's heights: the fall onto the filled bed, the plate's travel") {
  const Scene s = paper_phases("time_step: {dt_s: 5.0e-6}\n");
  const TimeStepInfo dt = resolve_time_step(s, build_contact_table(s.classes, s.material, s.wall_material, s.effects));
  const double area = M_PI * 0.025 * 0.025, solid = total_volume_m3(s.classes);
  const double filled = solid / 0.40 / area, squeezed = solid / 0.71 / area;  // bed heights (m)
  const std::vector<PhaseEstimate> e = expected_phases(s, dt, 0.17);
  REQUIRE(e.size() == 3);
  // Twice the free fall from the insertion's top (0.17 m) onto the filled bed.
  CHECK(e[0].duration_s == Approx(2 * std::sqrt(2 * (0.17 - filled) / 9.81)));
  // From 1 mm above the filled bed down to the squeezed bed's top, at 0.05 m/s.
  CHECK(e[1].duration_s == Approx((filled + 0.001 - squeezed) / 0.05));
  CHECK(e[2].duration_s == 0.05);
  // A fixed step: every phase at it.
  for (const PhaseEstimate& p : e) CHECK(p.dt_s == 5.0e-6);
  CHECK(expected_steps(e) == Approx((e[0].duration_s + e[1].duration_s + 0.05) / 5.0e-6));
  // From a packing at the top of the flask, the fall is longer; from one already at the filled
  // height, the fill lasts its min_time_s.
  CHECK(expected_phases(s, dt, 0.30)[0].duration_s > e[0].duration_s);
  CHECK(expected_phases(s, dt, filled)[0].duration_s == 0.1);
}

TEST_CASE("the adaptive step's typical values: its longest falling, its shortest holding, between them squeezing") {
  const Scene s = paper_phases();
  const TimeStepInfo dt = resolve_time_step(s, build_contact_table(s.classes, s.material, s.wall_material, s.effects));
  REQUIRE(dt.adaptive);
  const std::vector<PhaseEstimate> e = expected_phases(s, dt, 0.17);
  CHECK(e[0].dt_s == dt.max_dt_s);
  CHECK(e[1].dt_s == Approx(std::sqrt(dt.dt_s * dt.max_dt_s)));
  CHECK(e[2].dt_s == dt.dt_s);
  // What is left: half the squeeze and the hold; past the squeeze's expected time, the hold alone.
  CHECK(remaining_steps(e, 1, e[1].duration_s / 2) == Approx(e[1].steps() / 2 + e[2].steps()));
  CHECK(remaining_steps(e, 1, 10.0) == Approx(e[2].steps()));
  CHECK(remaining_steps(e, 3, 0.0) == 0);
}

TEST_CASE("the paper's squeeze is expected to take the steps its run takes, within 10 %") {
  // examples/squeeze-650.yaml runs 138083 steps on this project's machine (2 threads): the fill
  // settles at 0.25 s, the squeeze reaches 0.98 MPa at 1.019 s.
  const Scene s = load_scene(test::example("squeeze-650.yaml"));
  const TimeStepInfo dt = resolve_time_step(s, build_contact_table(s.classes, s.material, s.wall_material, s.effects));
  const std::vector<PhaseEstimate> e = expected_phases(s, dt, bed_top_m(initial_packing(s)));
  CHECK(e[0].duration_s + e[1].duration_s == Approx(1.019).epsilon(0.1));
  CHECK(expected_steps(e) == Approx(138083).epsilon(0.1));
}

TEST_CASE("a step's cost is measured over at least 20 steps of the scene's start") {
  const Scene s = load_scene(test::example("tiny-squeeze.yaml"));
  const StepCost c = measure_step_cost(s, initial_packing(s), 0.0);
  CHECK(c.steps >= 20);
  CHECK(c.threads >= 1);
  // Between a nanosecond and a millisecond per element-step on any machine.
  CHECK(c.element_step_s > 1e-9);
  CHECK(c.element_step_s < 1e-3);
}

TEST_CASE("a run's memory: some hundreds of bytes per element, as bench/scale.md measured (about 540)") {
  const Scene small = load_scene(test::example("squeeze-650.yaml"));
  const Scene large = load_scene(test::example("squeeze-650.yaml"), {"sand.elements=9420"});
  const double per_element = (expected_memory_bytes(large) - expected_memory_bytes(small)) / (9420 - 942);
  CHECK(per_element > 310);
  CHECK(per_element < 1240);
  // Without friction's and cohesion's springs, less.
  const Scene bare = load_scene(test::example("squeeze-650.yaml"), {"effects=[hcss, gravity]"});
  CHECK(expected_memory_bytes(bare) < expected_memory_bytes(small));
}
