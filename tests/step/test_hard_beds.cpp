// Hard beds: whole runs far from the paper's calibrated case that must stay numerically stable.
// Each run is a small bed (examples/tiny-squeeze.yaml, 300 elements, or a 10:1 sand) that must end
// where it should with every element finite and inside the flask, its kinetic energy bounded by the
// energy put in (gravity, the plate, the cohesive bridges), and its own physics.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

#include "step/guards.hpp"
#include "step/simulation.hpp"
#include "support.hpp"

using namespace gsdem;
using Catch::Matchers::Contains;

namespace {

// Watches a run: the samples, and at each one the energy balance. No energy can come from
// nowhere: kinetic <= (potential lost) + (work of the plate on the bed) + (what the cohesive bridges
// can release: each of the contacts pulled by at most the strongest bridge over its rupture gap and
// its deepest overlap). The plate's work is summed from the samples (P A dz), hence 10 % slack.
struct Watch : RunObserver {
  std::vector<Sample> samples;
  double potential0_J = -1, plate_work_J = 0, worst_energy_ratio = 0;
  double pull_N = 0, gap_m = 0, shells_m = 0;

  explicit Watch(const Simulation& sim) {
    for (const PairParams& p : sim.contact_table().pair) {
      pull_N = std::max(pull_N, p.cohesion.strength);
      gap_m = std::max(gap_m, p.cohesion.range_m);
      shells_m = std::max(shells_m, p.hcss.both_flat_m);
    }
  }
  static double potential_J(const Simulation& sim) {
    const Particles& p = sim.particles();
    double e = 0;
    for (std::size_t i = 0; i < p.size(); ++i) e += p.mass[i] * sim.scene().gravity_m_per_s2 * p.pos[3 * i + 2];
    return e;
  }
  void on_sample(const Simulation& sim, const Sample& s) override {
    if (potential0_J < 0) potential0_J = potential_J(sim);
    if (!samples.empty() && sim.plate().present && samples.back().phase != PhaseType::kFill) {
      const double area = M_PI * sim.scene().flask.radius_m * sim.scene().flask.radius_m;
      plate_work_J += 0.5 * (s.plate_pressure_Pa + samples.back().plate_pressure_Pa) * area *
                      (samples.back().plate_z_m - s.plate_z_m);
    }
    const double cohesion_J = s.contacts * pull_N * (gap_m + s.max_overlap_over_shell * shells_m);
    const double budget_J = 1.1 * std::max(0.0, potential0_J - potential_J(sim) + plate_work_J) + cohesion_J + 1e-9;
    worst_energy_ratio = std::max(worst_energy_ratio, s.kinetic_energy_J / budget_J);
    samples.push_back(s);
  }
  const Sample& last() const { return samples.back(); }
  // The last sample of a phase type.
  const Sample& end_of(PhaseType t) const {
    for (auto it = samples.rbegin(); it != samples.rend(); ++it)
      if (it->phase == t) return *it;
    FAIL("no sample of that phase");
    return samples.back();
  }
};

// tiny-squeeze with overrides, run to its end; checks what every hard run must satisfy.
struct HardRun {
  Simulation sim;
  Watch watch;
  // walls_m: how far an element may be pressed into a wall, as a fraction of its radius (half, for
  // a bed whose elements keep their cores).
  explicit HardRun(const std::vector<std::string>& overrides, const std::string& scene = test::example("tiny-squeeze.yaml"),
                   double walls_m = 0.5)
      : sim(load_scene(scene, overrides)), watch(sim) {
    sim.run(watch);
    test::require_inside_and_finite(sim, walls_m);
    CHECK(watch.worst_energy_ratio < 1);
    for (const Sample& s : watch.samples) {
      REQUIRE(std::isfinite(s.plate_pressure_Pa));
      REQUIRE(std::isfinite(s.void_fraction));
    }
  }
};

// 9 elements of 20 mm among 291 of 2 mm (tests/fixtures/sands/ten_to_one.csv).
std::string ten_to_one_scene() { return test::source_file("tests/fixtures/ten_to_one.yaml"); }

}  // namespace

TEST_CASE("a 10:1 bed squeezes to 0.98 MPa, or its crushed small cores stop it by name", "[hard][beds]") {
  // A 2 mm element caught between a 20 mm one and the bottom carries the large one's share of the
  // plate load, some 300 N at 0.98 MPa, on a core of k_c = 1.6e5 N/m: where the fill puts one there,
  // its core ends up about half inside the large one's (or the bottom) and the core guard stops the
  // run, naming the small element; where it does not, the bed reaches 0.98 MPa. Which of the two happens depends on the
  // trajectory (seen both ways with different round-off): either is a clean end.
  {
    Simulation sim(load_scene(ten_to_one_scene()));
    Watch watch(sim);
    try {
      sim.run(watch);
      CHECK(sim.target_reached());
      CHECK(watch.last().max_core_interpenetration < sim.scene().guards.max_core_interpenetration);
    } catch (const StateError& e) {
      CHECK_THAT(e.what(), (Contains("cores pass through each other") && Contains("class 1") && Contains("class 0")) ||
                               (Contains("a core passes into a wall") && Contains("class 1")));
    }
    test::require_inside_and_finite(sim, 1.0);
    CHECK(watch.worst_energy_ratio < 1);
  }
  // Told to warn, the bed always reaches 0.98 MPa and holds it; crushed small elements may be
  // pressed into the walls by most of their radius.
  HardRun r({"guards.on_core_interpenetration=warn"}, ten_to_one_scene(), 1.0);
  REQUIRE(r.sim.target_reached());
  CHECK(r.sim.warnings().size() <= 1);
  CHECK(r.watch.end_of(PhaseType::kHold).plate_pressure_Pa == Approx(0.98e6).epsilon(0.05));
}

TEST_CASE("a silica bed (sizes 4:1) is squeezed to 0.98 MPa", "[hard][beds]") {
  HardRun r({"sand.preset=silica", "material.density_kg_per_m3=2650"});
  REQUIRE(r.sim.target_reached());
  CHECK(r.watch.last().void_fraction < r.watch.end_of(PhaseType::kFill).void_fraction - 0.15);
}

TEST_CASE("cohesion ten times the calibrated value: the bed still squeezes", "[hard][beds]") {
  HardRun weak({}), strong({"material.cohesion_strength_N_per_m=1600"});
  REQUIRE(strong.sim.target_reached());
  // Stronger bridges hold a looser fill (the paper's reason for the cohesion, docs/calibration.md).
  CHECK(strong.watch.end_of(PhaseType::kFill).void_fraction > weak.watch.end_of(PhaseType::kFill).void_fraction);
}

TEST_CASE("friction 0 and 1: both squeeze, the frictionless bed packs denser", "[hard][beds]") {
  // Elements may be pressed into the walls by up to 3/4 of their radius: with friction 1 an element
  // wedged where the plate meets the side wall has been seen with its core 0.57 of its radius
  // inside the plate near 0.9 MPa, beyond the core guard's 0.5 on some trajectories (2 threads'
  // round-off, not 1): linear springs cannot hold that corner, so that bed's guard warns.
  HardRun none({"material.friction=0", "walls.friction=0"}, test::example("tiny-squeeze.yaml"), 0.75),
      full({"material.friction=1", "walls.friction=1", "guards.on_core_interpenetration=warn"},
           test::example("tiny-squeeze.yaml"), 0.75);
  REQUIRE(none.sim.target_reached());
  REQUIRE(full.sim.target_reached());
  CHECK(none.watch.end_of(PhaseType::kFill).void_fraction < full.watch.end_of(PhaseType::kFill).void_fraction);
  // With friction 1 the side wall carries more of the plate's load: less reaches the bottom.
  CHECK(full.watch.end_of(PhaseType::kSqueeze).bottom_pressure_Pa < none.watch.end_of(PhaseType::kSqueeze).bottom_pressure_Pa);
}

TEST_CASE("restitution 0.95 runs; 0.05 is refused with the dash-pot's limit", "[hard][beds]") {
  HardRun bouncy({"material.restitution=0.95", "walls.restitution=0.95"});
  REQUIRE(bouncy.sim.target_reached());
  CHECK_THROWS_WITH(load_scene(test::example("tiny-squeeze.yaml"), {"material.restitution=0.05"}),
                    Contains("material.restitution") && Contains("0.1354"));
}

TEST_CASE("the plate at ten times and a tenth of the paper's speed", "[hard][beds]") {
  // 0.5 m/s all the way; and 0.005 m/s over the last part (0.8 to 0.98 MPa), which is quasi-static:
  // the bed it leaves is as dense as a 0.2 m/s squeeze's, to within the rattle of 300 elements.
  HardRun fast({"phases.1.speed_m_per_s=0.5"});
  REQUIRE(fast.sim.target_reached());
  HardRun reference({});
  HardRun slow({"phases=[{type: fill, min_time_s: 0.15, max_time_s: 0.3, kinetic_energy_per_element_J: 1.0e-6},"
                " {type: squeeze, speed_m_per_s: 0.2, target_pressure_Pa: 0.8e6, max_time_s: 0.5},"
                " {type: squeeze, speed_m_per_s: 0.005, target_pressure_Pa: 0.98e6, max_time_s: 0.6}]"});
  REQUIRE(slow.sim.target_reached());
  CHECK(slow.watch.last().void_fraction == Approx(reference.watch.end_of(PhaseType::kSqueeze).void_fraction).margin(0.01));
  // Quasi-static: the slow squeeze's pressure never overshoots the target by more than 2 %.
  for (const Sample& s : slow.watch.samples) CHECK(s.plate_pressure_Pa < 1.02 * 0.98e6);
}

TEST_CASE("a one-second hold at 0.98 MPa: pressure within 2 %, the plate and the bed settle", "[hard][beds]") {
  HardRun r({"phases.2.max_time_s=1.0"});
  std::vector<Sample> hold;
  for (const Sample& s : r.watch.samples)
    if (s.phase == PhaseType::kHold) hold.push_back(s);
  REQUIRE(hold.size() > 900);
  // After the first 0.1 s of settling: the servo holds the target within 2 %.
  const double t0 = hold.front().time_s;
  double z_at_half = 0, energy_early = 0, energy_late = 0;
  for (const Sample& s : hold) {
    const double t = s.time_s - t0;
    if (t < 0.1) continue;
    CHECK(std::abs(s.plate_pressure_Pa / 0.98e6 - 1) < 0.02);
    if (t < 0.5) z_at_half = s.plate_z_m;
    if (t < 0.2) energy_early = std::max(energy_early, s.kinetic_energy_J);
    if (t > 0.9) energy_late = std::max(energy_late, s.kinetic_energy_J);
  }
  // The plate creeps less than 1 % of an element (30 um) over the second half, and the bed's
  // kinetic energy at the end is below its level early in the hold.
  CHECK(std::abs(hold.back().plate_z_m - z_at_half) < 3e-5);
  CHECK(energy_late <= energy_early);
}

TEST_CASE("a settled bed left for two seconds does not creep", "[hard][beds]") {
  HardRun r({"phases=[{type: fill, min_time_s: 2.2, max_time_s: 2.2}]"});
  // From 0.2 s on (the bed has landed) to 2.2 s: the bed top moves less than 20 um.
  double top_at_landing = -1;
  for (const Sample& s : r.watch.samples)
    if (top_at_landing < 0 && s.time_s >= 0.2) top_at_landing = s.plate_z_m;
  CHECK(std::abs(r.watch.last().plate_z_m - top_at_landing) < 2e-5);
  CHECK(r.watch.last().kinetic_energy_J / r.sim.particles().size() < 1e-9);
}
