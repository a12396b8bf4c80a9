// The time step: fixed (a fraction of the shortest contact time), or adaptive, the same fraction
// of the contact time of the stiffest slope in reach, between the cores' step and the shells'.
// The impacts under the adaptive step are in tests/contact/test_impact.cpp, its runs in
// tests/step/test_simulation.cpp.
#include <catch2/catch.hpp>

#include <cmath>

#include "step/time_step.hpp"
#include "support.hpp"

using namespace gsdem;

namespace {
ContactTable table_of(const Scene& s) { return build_contact_table(s.classes, s.material, s.wall_material, s.effects); }
}  // namespace

TEST_CASE("a fixed step is its fraction of the shortest contact time, whatever the contacts", "[time_step]") {
  const Scene s = test::scene_from(
      test::base_scene("hcss, damping", "time_step: {adaptive: false, fraction_of_contact_time: 0.05}\n"));
  const ContactTable t = table_of(s);
  const TimeStepInfo dt = resolve_time_step(s, t);
  CHECK_FALSE(dt.adaptive);
  CHECK(dt.dt_s == Approx(0.05 * min_contact_time_s(t)).epsilon(1e-15));
  CHECK(dt.max_dt_s == dt.dt_s);
  CHECK(next_dt_s(dt, 0, 0, 1e-4) == dt.dt_s);
  CHECK(next_dt_s(dt, 1e12, 1e3, 1e-4) == dt.dt_s);
}

TEST_CASE("the adaptive step: the fraction of pi / omega in reach, from the cores' step to the shells'", "[time_step]") {
  const Scene s = test::scene_from(
      test::base_scene("hcss, damping", "time_step: {adaptive: true, fraction_of_contact_time: 0.05}\n"));
  const ContactTable t = table_of(s);
  const TimeStepInfo dt = resolve_time_step(s, t);
  REQUIRE(dt.adaptive);
  // The shortest: every core in reach, the fixed step's.
  CHECK(dt.dt_s == Approx(0.05 * min_contact_time_s(t)).epsilon(1e-15));
  // The longest: the shortest shell contact time, by hand over the pairs and the walls.
  double shortest_shell_s = 1e300;
  for (const PairParams& p : t.pair) shortest_shell_s = std::min(shortest_shell_s, M_PI * std::sqrt(p.m_eff_kg / p.hcss.k_shell));
  for (const PairParams& p : t.wall) shortest_shell_s = std::min(shortest_shell_s, M_PI * std::sqrt(p.m_eff_kg / p.hcss.k_shell));
  CHECK(dt.max_dt_s == Approx(0.05 * shortest_shell_s).epsilon(1e-15));
  // The paper's k_c = 5 k_s (Table 2, to its rounding): shells-only steps sqrt(5) longer.
  CHECK(dt.max_dt_s / dt.dt_s == Approx(std::sqrt(5.0)).epsilon(1e-5));
  // No contact: the longest. The 5.07 mm pair (class 2) on its core: 1/20 of that core's contact
  // time, between the bounds; on its shell, longer than the smallest shells allow: the longest.
  // Beyond the stiffest core: the shortest.
  const PairParams& p22 = t.between(2, 2);
  const double still = 0, travel_m = 1e-4;  // no element moving
  CHECK(next_dt_s(dt, 0, still, travel_m) == dt.max_dt_s);
  const double core22_s = 0.05 * M_PI * std::sqrt(p22.m_eff_kg / p22.hcss.k_core);
  REQUIRE(core22_s > dt.dt_s);
  REQUIRE(core22_s < dt.max_dt_s);
  CHECK(next_dt_s(dt, p22.hcss.k_core / p22.m_eff_kg, still, travel_m) == Approx(core22_s).epsilon(1e-14));
  CHECK(next_dt_s(dt, p22.hcss.k_shell / p22.m_eff_kg, still, travel_m) == dt.max_dt_s);
  CHECK(next_dt_s(dt, 1e30, still, travel_m) == dt.dt_s);
  // A fast element: the step lets it travel half the guard's limit, below the cores' step if need
  // be, down to a tenth of it.
  const double fast = 0.5 * travel_m / (0.5 * dt.dt_s);  // half the limit in half the cores' step
  CHECK(next_dt_s(dt, 0, fast, travel_m) == Approx(0.5 * dt.dt_s).epsilon(1e-14));
  CHECK(next_dt_s(dt, 0, 0.5 * travel_m / dt.max_dt_s, travel_m) == Approx(dt.max_dt_s).epsilon(1e-14));
  CHECK(next_dt_s(dt, 0, 100 * fast, travel_m) == Approx(kShortestAdaptiveShare * dt.dt_s).epsilon(1e-14));
}

TEST_CASE("the adaptive step's longest is held to the cores' stable limit", "[time_step]") {
  // At 0.2 of the contact time the shells would allow 0.2 sqrt(5) = 0.45 t_c: a core reached
  // before the step shortens would then be integrated beyond the dense beds' limit, 0.25 t_c.
  const Scene s = test::scene_from(
      test::base_scene("hcss, damping", "time_step: {adaptive: true, fraction_of_contact_time: 0.2}\n"));
  const TimeStepInfo dt = resolve_time_step(s, table_of(s));
  CHECK(dt.max_dt_s == Approx(kStableFractionOfContactTime * dt.contact_time_s).epsilon(1e-15));
  CHECK(dt.max_dt_s == dt.stable_limit_s);
}

TEST_CASE("an adaptive step is a fraction, not a fixed dt_s", "[time_step]") {
  CHECK_THROWS_WITH(test::scene_from(test::base_scene("hcss", "time_step: {adaptive: true, dt_s: 1.0e-6}\n")),
                    Catch::Contains("time_step.adaptive") && Catch::Contains("fraction_of_contact_time"));
  CHECK_THROWS_WITH(test::scene_from(test::base_scene("hcss", "time_step: {adaptive: maybe}\n")),
                    Catch::Contains("time_step.adaptive"));
}
