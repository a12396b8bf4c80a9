// Whole runs: a coarse squeeze behaves as the paper's, stays finite and inside the flask; a switched
// off effect has no storage; thread count changes results only by round-off.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <iterator>
#include <map>
#include <memory>
#include <random>
#include <tuple>
#include <omp.h>

#include "step/guards.hpp"
#include "step/simulation.hpp"
#include "support.hpp"

using namespace gsdem;

namespace {
struct Recorder : RunObserver {
  std::vector<Sample> samples;
  void on_sample(const Simulation&, const Sample& s) override { samples.push_back(s); }
};

// Saves the run's state at its n-th resumable point and stops it there, as a signal would.
struct Stopped {};
struct SaveAndStop : Recorder {
  long at;
  std::string state;
  RunPosition position;
  long seen = 0;
  explicit SaveAndStop(long n) : at(n) {}
  void on_resumable(const Simulation& sim) override {
    if (++seen < at) return;
    StateWriter out;
    sim.save_state(out);
    state = out.bytes();
    position = sim.position();
    throw Stopped{};
  }
};

bool same_sample(const Sample& a, const Sample& b) {
  if (a.time_s != b.time_s || a.step != b.step || a.phase != b.phase) return false;
  const auto qa = sample_quantities(a), qb = sample_quantities(b);
  for (std::size_t k = 0; k < qa.size(); ++k)
    if (std::memcmp(&qa[k].second, &qb[k].second, sizeof(double)) != 0) return false;  // bits, not values
  return true;
}

// A run of `s` stopped at its n-th resumable point, and the rest of it from the state saved there.
struct Continued {
  SaveAndStop first;
  std::unique_ptr<Simulation> rest;
  Recorder after;
  Continued(const Scene& s, long n) : first(n) {
    Simulation run(s);
    REQUIRE_THROWS_AS(run.run(first), Stopped);
    StateReader saved(first.state.data(), first.state.size());
    rest = std::make_unique<Simulation>(s, saved);
    REQUIRE(saved.at_end());
    rest->resume(after);
  }
};

}  // namespace

TEST_CASE("a coarse squeeze: pressure rises to the target, void fraction falls, all stays put", "[run]") {
  const Scene s = load_scene(test::example("tiny-squeeze.yaml"));
  Simulation sim(s);
  Recorder rec;
  sim.run(rec);
  test::require_inside_and_finite(sim);
  REQUIRE(sim.target_reached());
  REQUIRE(sim.phases_done().size() == 3);
  CHECK(sim.phases_done()[1].ended_by == "target pressure");

  double void_after_fill = -1, running_max = 0, first_squeeze_void = -1, last_squeeze_void = -1;
  const double target = s.phases[1].target_pressure_Pa;
  for (const Sample& x : rec.samples) {
    REQUIRE(std::isfinite(x.plate_pressure_Pa));
    REQUIRE(std::isfinite(x.void_fraction));
    if (x.phase == PhaseType::kFill) void_after_fill = x.void_fraction;
    if (x.phase != PhaseType::kSqueeze) continue;
    if (first_squeeze_void < 0) first_squeeze_void = x.void_fraction;
    last_squeeze_void = x.void_fraction;
    // Monotone rise, up to the rattle of single contacts (5% of the target).
    CHECK(x.plate_pressure_Pa >= running_max - 0.05 * target);
    running_max = std::max(running_max, x.plate_pressure_Pa);
  }
  CHECK(void_after_fill > 0.5);  // a loose, cohesive fill (0.6 for the calibrated squeeze of #650)
  CHECK(last_squeeze_void < first_squeeze_void - 0.15);
  const Sample end = sim.sample(PhaseType::kHold);
  CHECK(end.plate_pressure_Pa == Approx(target).epsilon(0.15));  // the servo holds it
  CHECK(end.mean_coordination > 4);
}

TEST_CASE("a switched-off effect has no storage", "[run]") {
  const Scene with = test::scene_from(test::base_scene("hcss, damping, friction, gravity"));
  const Scene without = test::scene_from(test::base_scene("hcss, damping, gravity"));
  const Simulation a(with), b(without);
  CHECK(a.neighbours().size() > 0);
  CHECK(a.contact_table().pair[0].friction == 0.5);
  CHECK(b.contact_table().pair[0].friction == 0);
  CHECK(b.contact_table().pair[0].range_m == 0);  // no cohesion: no reach beyond contact
}

TEST_CASE("thread count changes the trajectory only by round-off", "[run]") {
  // The adaptive step too: its dt is a maximum over the threads' contacts, the same for any count.
  for (const char* adaptive : {"false", "true"}) {
    const Scene s = load_scene(test::example("tiny-squeeze.yaml"), {std::string("time_step.adaptive=") + adaptive});
    auto run = [&](int threads) {
      omp_set_num_threads(threads);
      Simulation sim(s);
      for (int k = 0; k < 3000; ++k) sim.step();
      return std::make_pair(sim.particles(), sim.time_s());
    };
    const int saved = omp_get_max_threads();
    const auto [one, t_one] = run(1);
    const auto [two, t_two] = run(2);
    omp_set_num_threads(saved);
    INFO("adaptive: " << adaptive);
    CHECK(t_one == t_two);
    REQUIRE(one.size() == two.size());
    double worst = 0;
    for (std::size_t i = 0; i < one.size(); ++i) {
      REQUIRE(one.id[i] == two.id[i]);
      worst = std::max(worst, (one.x(i) - two.x(i)).norm());
    }
    CHECK(worst < 1e-12);
  }
}

TEST_CASE("a run restored from its saved state takes the uninterrupted run's steps, bit for bit", "[run]") {
  // Saved in the fill, in the squeeze and in the hold; one thread and two (the shares' split, which
  // orders the force sums, is part of the state).
  const Scene s = load_scene(test::example("tiny-squeeze.yaml"));
  const int threads_before = omp_get_max_threads();
  for (int threads : {1, 2}) {
    omp_set_num_threads(threads);
    Simulation whole(s);
    Recorder all;
    whole.run(all);
    REQUIRE(whole.phases_done().size() == 3);
    for (double share : {0.2, 0.8, 0.995}) {
      INFO(threads << " threads, saved at " << share << " of the steps");
      Simulation first(s);
      SaveAndStop save(static_cast<long>(share * whole.steps()));
      REQUIRE_THROWS_AS(first.run(save), Stopped);
      StateReader saved(save.state.data(), save.state.size());
      Simulation rest(s, saved);
      REQUIRE(saved.at_end());
      CHECK(rest.position().phase == save.position.phase);
      CHECK(rest.steps() == first.steps());
      Recorder after;
      rest.resume(after);

      std::vector<Sample> joined = save.samples;
      joined.insert(joined.end(), after.samples.begin(), after.samples.end());
      REQUIRE(joined.size() == all.samples.size());
      for (std::size_t k = 0; k < joined.size(); ++k) {
        INFO("sample " << k << " at " << all.samples[k].time_s << " s");
        REQUIRE(same_sample(joined[k], all.samples[k]));
      }
      const Particles &a = whole.particles(), &b = rest.particles();
      CHECK(a.id == b.id);
      CHECK(a.pos == b.pos);  // == on doubles: equal bits but for signed zeros
      CHECK(a.vel == b.vel);
      CHECK(a.omega == b.omega);
      CHECK(a.layer == b.layer);
      CHECK(rest.time_s() == whole.time_s());
      CHECK(rest.steps() == whole.steps());
      REQUIRE(rest.phases_done().size() == 3);
      for (int p = 0; p < 3; ++p) {
        CHECK(rest.phases_done()[p].end_s == whole.phases_done()[p].end_s);
        CHECK(rest.phases_done()[p].steps == whole.phases_done()[p].steps);
        CHECK(rest.phases_done()[p].ended_by == whole.phases_done()[p].ended_by);
      }
    }
  }
  omp_set_num_threads(threads_before);
}

TEST_CASE("a run taken up from its saved pieces goes on as the uninterrupted one, to round-off", "[run]") {
  // What a run continued on another rank count does with each old rank's state (here one process's):
  // its elements with their springs by id, the list built anew. Without the springs the friction
  // would restart from zero and the elements part from the uninterrupted run's at once.
  const Scene s = load_scene(test::example("tiny-squeeze.yaml"));
  Simulation run(s);
  SaveAndStop save(9000);  // in the squeeze, every element in contact
  REQUIRE_THROWS_AS(run.run(save), Stopped);
  REQUIRE(save.position.phase == 1);
  const auto restored = [&] {
    StateReader saved(save.state.data(), save.state.size());
    return Simulation(s, saved);
  };
  Simulation uninterrupted = restored();
  std::vector<Simulation> pieces;
  pieces.push_back(restored());
  pieces.push_back(restored());
  // The second piece's elements only: the first gives the clock (a rank beyond the old rank count).
  const std::unique_ptr<Simulation> taken = Simulation::from_pieces(std::move(pieces), 1, nullptr);
  CHECK(taken->steps() == uninterrupted.steps());
  CHECK(taken->time_s() == uninterrupted.time_s());
  CHECK(taken->position().phase == 1);
  CHECK(taken->element_count() == uninterrupted.element_count());
  CHECK(taken->neighbours().springs_by_id(taken->particles()).size() ==
        uninterrupted.neighbours().springs_by_id(uninterrupted.particles()).size());
  double r_min = 1;
  for (const ElementClass& c : s.classes) r_min = std::min(r_min, c.diameter_m / 2);
  for (int k = 0; k < 300; ++k) {
    taken->step();
    uninterrupted.step();
  }
  std::map<std::int64_t, Eigen::Vector3d> at;
  for (std::size_t i = 0; i < uninterrupted.particles().size(); ++i)
    at[uninterrupted.particles().id[i]] = uninterrupted.particles().x(i);
  double worst = 0;
  for (std::size_t i = 0; i < taken->particles().size(); ++i)
    worst = std::max(worst, (taken->particles().x(i) - at.at(taken->particles().id[i])).norm());
  INFO("largest difference after 300 steps: " << worst / r_min << " of the smallest radius");
  CHECK(worst < 1e-9 * r_min);
}

TEST_CASE("a run with a pattern restored mid-squeeze ends as the uninterrupted one, bit for bit", "[run][hard][surface_file]") {
  // The mesh contacts' springs (kept by normal, not by triangle) are part of the state.
  const Scene s = load_scene(test::example("pattern-step.yaml"),
                             {"sand.elements=300", "phases.0.min_time_s=0.2", "phases.0.kinetic_energy_per_element_J=1e-6",
                              "phases.1.speed_m_per_s=0.2", "phases.2.max_time_s=0.01"});
  Simulation whole(s);
  Recorder all;
  whole.run(all);
  const Continued c(s, static_cast<long>(0.7 * whole.steps()));
  CHECK(c.rest->steps() == whole.steps());
  CHECK(c.rest->particles().pos == whole.particles().pos);
  CHECK(c.rest->particles().omega == whole.particles().omega);
  CHECK(c.after.samples.back().plate_pressure_Pa == all.samples.back().plate_pressure_Pa);
}

TEST_CASE("a ram restored between drops ends as the uninterrupted one, bit for bit", "[run]") {
  // The rammer's state (its speed, the drop under way, the heights so far) is part of the state.
  const Scene s = load_scene(test::example("tiny-squeeze.yaml"),
                             {"phases=[{type: fill, min_time_s: 0.15, max_time_s: 0.3, kinetic_energy_per_element_J: 1.0e-6},"
                              " {type: ram, rammer_mass_kg: 0.5, drop_height_m: 0.01, drops: 2, rest_speed_m_per_s: 0.05}]"});
  Simulation whole(s);
  Recorder all;
  whole.run(all);
  REQUIRE(whole.phases_done().back().ended_by == "rammed");
  const std::vector<double>& heights = whole.phases_done().back().record.drop_heights_m;
  REQUIRE(heights.size() == 2);
  CHECK(heights[1] <= heights[0] + 1e-4);  // a second drop packs the bed no looser
  const long fill_steps = whole.phases_done()[0].steps;
  const Continued c(s, fill_steps + (whole.steps() - fill_steps) * 3 / 4);
  CHECK(c.rest->steps() == whole.steps());
  CHECK(c.rest->particles().pos == whole.particles().pos);
  CHECK(c.rest->plate().z_m == whole.plate().z_m);
  CHECK(c.rest->phases_done().back().record.drop_heights_m == heights);
  CHECK(same_sample(c.after.samples.back(), all.samples.back()));
}

TEST_CASE("a restored run keeps the speed limit of its elements: the adaptive step shortens as before", "[run]") {
  // An element at 5 times the speed the cores' step resolves: the adaptive step shortens for it
  // (to half the limit per step). A restored run that lost the limit would take longer steps.
  const Scene s = test::scene_from(test::base_scene("hcss, damping", "time_step: {adaptive: true}\n"));
  Particles p;
  test::place(p, s, 0, Eigen::Vector3d(0, 0, 0.01));
  test::place(p, s, 3, Eigen::Vector3d(0.01, 0, 0.08));
  Simulation probe(s, p);
  p.vel[5] = -5 * max_travel_per_step_m(p, s.guards) / probe.time_step().dt_s;
  Simulation whole(s, p);
  for (int k = 0; k < 20; ++k) whole.step();
  StateWriter out;
  whole.save_state(out);
  StateReader saved(out.bytes().data(), out.bytes().size());
  Simulation rest(s, saved);
  for (int k = 0; k < 50; ++k) {
    whole.step();
    rest.step();
    REQUIRE(rest.dt_s() == whole.dt_s());
  }
  CHECK(whole.dt_s() < 0.5 * whole.time_step().max_dt_s);  // the speed bound is what set it
  CHECK(rest.particles().pos == whole.particles().pos);
}

TEST_CASE("a saved state cut short does not read back; whole, it gives the same state", "[run]") {
  const Scene s = load_scene(test::example("tiny-squeeze.yaml"));
  Simulation sim(s);
  for (int k = 0; k < 10; ++k) sim.step();
  StateWriter out;
  sim.save_state(out);
  const std::string& bytes = out.bytes();
  StateReader cut(bytes.data(), bytes.size() / 2);
  CHECK_THROWS_AS(Simulation(s, cut), StateReadError);
  StateReader whole(bytes.data(), bytes.size());
  Simulation again(s, whole);
  CHECK(whole.at_end());
  CHECK(again.particles().pos == sim.particles().pos);
  CHECK(again.dt_s() == sim.dt_s());
}

TEST_CASE("a saved state altered where its checksum would not see it is refused or runs, never off its arrays", "[run]") {
  // A checkpoint's CRC holds for a state made by hand or by another program: 300 states with one
  // 8-byte word replaced (a count, an index, a class, a value: extremes and random bits) each either
  // do not read back (StateReadError, naming what does not fit), or read back and then step, or
  // stop at a guard (StateError). A crash or a hang fails the test program.
  const Scene s = load_scene(test::example("tiny-squeeze.yaml"));
  Simulation sim(s);
  for (int k = 0; k < 300; ++k) sim.step();  // contacts, springs and a rebuilt list
  StateWriter out;
  sim.save_state(out);
  const std::string& bytes = out.bytes();
  std::mt19937_64 rng(20261223);
  const std::uint64_t words[] = {0, ~0ull, 0x7fffffffull, 0x80000000ull, 0xffffffffull, 300, 301, 1ull << 40,
                                 0x7ff8000000000000ull /* NaN */, 0x7ff0000000000000ull /* inf */};
  int refused = 0, stepped = 0, guarded = 0;
  for (int k = 0; k < 300; ++k) {
    std::string forged = bytes;
    // A third of them in the elements' classes (after the ids: a count and 8 bytes an element).
    const std::size_t n = sim.particles().size(), classes = 8 + 8 * n + 8;
    const std::size_t at = k % 3 == 1 ? std::uniform_int_distribution<std::size_t>(classes, classes + 4 * n - 8)(rng)
                                      : std::uniform_int_distribution<std::size_t>(0, forged.size() - 8)(rng);
    const std::uint64_t w = k % 3 == 0 ? rng() : words[rng() % std::size(words)];
    std::memcpy(&forged[at], &w, 8);
    try {
      StateReader saved(forged.data(), forged.size());
      Simulation rest(s, saved);
      for (int n = 0; n < 20; ++n) rest.step();
      ++stepped;
    } catch (const StateReadError& e) {
      ++refused;
      CHECK_THAT(e.what(), Catch::StartsWith("the saved state"));
    } catch (const StateError&) {
      ++guarded;
    }
  }
  INFO(refused << " refused, " << stepped << " stepped, " << guarded << " stopped by a guard");
  CHECK(refused > 50);  // the classes, counts and indices are found
  CHECK(stepped > 20);  // most values are only values
}

TEST_CASE("the adaptive step squeezes the coarse bed as the fixed one does, in fewer steps", "[run][hard]") {
  // The same fraction (t_c / 20) of the contact time of the stiffest slope in reach: the shells'
  // longer steps while no core is near, the cores' once one is. The squeeze reaches the target and
  // ends near the fixed step's void fraction, its kinetic energy after the fill no higher, the cores
  // no deeper. "Near" is this coarse bed's chaos: over seeds 1-4 its final void is 0.285 +- 0.011
  // (sd) with the fixed step and 0.291 +- 0.004 with the adaptive one (one AVX2 machine; seed 1
  // differs by 0.014 there, by less than 0.01 on another), so two runs of one seed differ by up to
  // about 0.02 by chaos alone. The step's bias is measured over seeds in docs/accuracy.md.
  struct Run : RunObserver {
    double energy_J = 0, core = 0, shortest_dt_s = 1, longest_dt_s = 0;
    double fill_dt_s = 0;  // the longest step of the fill
    void on_sample(const Simulation&, const Sample& s) override {
      if (s.phase != PhaseType::kFill) energy_J = std::max(energy_J, s.kinetic_energy_J);
      if (s.phase == PhaseType::kFill) fill_dt_s = std::max(fill_dt_s, s.dt_s);
      core = std::max(core, s.max_core_interpenetration);
      shortest_dt_s = std::min(shortest_dt_s, s.dt_s);
      longest_dt_s = std::max(longest_dt_s, s.dt_s);
    }
  };
  const auto squeeze = [](bool adaptive, Run& run) {
    Simulation sim(load_scene(test::example("tiny-squeeze.yaml"),
                              {std::string("time_step.adaptive=") + (adaptive ? "true" : "false")}));
    sim.run(run);
    test::require_inside_and_finite(sim);
    CHECK(sim.target_reached());
    return std::make_tuple(sim.steps(), sim.sample(PhaseType::kHold).void_fraction, sim.time_step());
  };
  Run fixed, adaptive;
  const auto [fixed_steps, fixed_void, fixed_dt] = squeeze(false, fixed);
  const auto [adaptive_steps, adaptive_void, adaptive_dt] = squeeze(true, adaptive);
  CHECK(adaptive_void == Approx(fixed_void).margin(0.025));
  CHECK(adaptive.energy_J < 2 * fixed.energy_J);
  CHECK(adaptive.core < 1.5 * fixed.core + 0.01);
  CHECK(adaptive_steps < 0.8 * fixed_steps);
  // Every step within its bounds; the shells' longest in the fill, where no core is in reach.
  CHECK(fixed.shortest_dt_s == fixed_dt.dt_s);
  CHECK(fixed.longest_dt_s == fixed_dt.dt_s);
  CHECK(adaptive.shortest_dt_s >= adaptive_dt.dt_s);
  CHECK(adaptive.longest_dt_s <= adaptive_dt.max_dt_s);
  CHECK(adaptive.fill_dt_s == adaptive_dt.max_dt_s);
}

TEST_CASE("dt at the measured stable limit runs a dense squeeze stably; above it is refused", "[run][hard]") {
  // bench/stability_limit.md: #650 and silica squeezed to 0.98 MPa and held are stable at 0.25 t_c
  // and gain energy from 0.27 t_c. The coarse squeeze at the limit: reaches the target, the kinetic
  // energy after the fill stays at the level of the default step's run, the cores stay cores.
  const auto squeeze = [](double fraction) {
    Simulation sim(load_scene(test::example("tiny-squeeze.yaml"),
                              {"time_step.fraction_of_contact_time=" + std::to_string(fraction)}));
    struct Peak : RunObserver {
      double energy_J = 0, core = 0;
      void on_sample(const Simulation&, const Sample& s) override {
        if (s.phase != PhaseType::kFill) energy_J = std::max(energy_J, s.kinetic_energy_J);
        core = std::max(core, s.max_core_interpenetration);
      }
    } peak;
    sim.run(peak);
    test::require_inside_and_finite(sim);
    CHECK(sim.target_reached());
    return peak;
  };
  const auto at_default = squeeze(0.05), at_limit = squeeze(kStableFractionOfContactTime);
  CHECK(at_limit.energy_J < 3 * at_default.energy_J);
  CHECK(at_limit.core < 1.5 * at_default.core);

  const Scene s = load_scene(test::example("tiny-squeeze.yaml"));
  const ContactTable t = build_contact_table(s.classes, s.material, s.wall_material, s.effects);
  Scene above = s;
  above.dt_fraction = 1.01 * kStableFractionOfContactTime;
  CHECK_THROWS_WITH(resolve_time_step(above, t), Catch::Contains("time_step") && Catch::Contains("above the stable limit 0.25"));
  Scene at = s;
  at.dt_fraction = kStableFractionOfContactTime;
  CHECK(resolve_time_step(at, t).dt_s == Approx(0.25 * min_contact_time_s(t)).epsilon(1e-12));
}
