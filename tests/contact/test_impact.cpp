// Two-sphere normal impacts through the real force loop and integrator, against closed forms:
// a shell-only impact is a linear spring-dashpot with the clamp (contact_damping.hpp); a fast one
// reaches the hard cores and is solved piecewise, each piece a damped oscillator in closed form.
#include <catch2/catch.hpp>
#include <cmath>
#include <algorithm>
#include <functional>
#include <vector>

#include "contact/contact_damping.hpp"
#include "step/simulation.hpp"
#include "support.hpp"

using namespace gsdem;
using V = Eigen::Vector3d;

namespace {

std::size_t index_of(const Particles& p, std::int64_t id) {
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.id[i] == id) return i;
  throw std::runtime_error("id not found");
}

struct Measured {
  double restitution, duration_s, max_overlap_m;
  long steps = 0;  // of the simulated contact
};

// A scene of impacts: the sand's classes, the elastic law and dash-pot only (no gravity, no
// cohesion), at dt = dt_fraction of the shortest contact time.
// adaptive: dt_fraction of the contact time of the stiffest slope in reach (step/time_step.hpp).
Scene impact_scene(double restitution, double dt_fraction, const std::string& scheme = "symplectic_euler",
                   bool adaptive = false) {
  return test::scene_from(test::base_scene("hcss, damping",
      "material: {restitution: " + std::to_string(restitution) + "}\nwalls: {restitution: 0.5}\n"
      "time_step: {integrator: " + scheme + ", fraction_of_contact_time: " + std::to_string(dt_fraction) +
      ", adaptive: " + (adaptive ? "true" : "false") + "}\n"));
}

// Steps until the contact `touching` watches has begun and ended: how long it lasted (the steps
// it was on, fixed or adaptive), in how many steps, and the deepest `overlap` on the way. `sim` is
// left at the first step after the contact.
struct ContactSpan {
  double duration_s, max_overlap_m;
  long steps;
};
template <class Overlap, class Touching>
ContactSpan step_through_contact(Simulation& sim, Overlap overlap, Touching touching) {
  long contact_steps = 0;
  double max_overlap = 0, duration_s = 0;
  bool started = false;
  for (int k = 0; k < 2000000; ++k) {
    const double dt = sim.dt_s();
    sim.step();
    max_overlap = std::max(max_overlap, overlap(sim.particles()));
    if (touching(sim.particles())) {
      started = true;
      ++contact_steps;
      duration_s += dt;
    } else if (started) {
      return {duration_s, max_overlap, contact_steps};
    }
  }
  FAIL("the contact never ended");
  return {};
}

// Head-on impact of an element of class ci against one of class cj of scene s at relative speed v_rel.
Measured simulate_impact(const Scene& s, double v_rel, int ci, int cj) {
  Particles p;
  const double Ri = s.classes[ci].diameter_m / 2, Rj = s.classes[cj].diameter_m / 2;
  test::place(p, s, ci, V(-Ri - 1e-5, 0, 0.08), V(0.5 * v_rel, 0, 0));
  test::place(p, s, cj, V(Rj + 1e-5, 0, 0.08), V(-0.5 * v_rel, 0, 0));
  Simulation sim(s, p);
  const ContactSpan span = step_through_contact(
      sim, [&](const Particles& q) { return Ri + Rj - (q.x(index_of(q, 1)) - q.x(index_of(q, 0))).norm(); },
      [&](const Particles& q) { return q.force[3 * index_of(q, 0)] != 0; });
  const Particles& q = sim.particles();
  const double v_after = q.v(index_of(q, 1)).x() - q.v(index_of(q, 0)).x();
  return {v_after / v_rel, span.duration_s, span.max_overlap_m, span.steps};
}

// The same for #650 (Table 2; class 2 is 5.07 mm).
Measured simulate_impact(double v_rel, double restitution, double dt_fraction, const std::string& scheme = "symplectic_euler",
                         int ci = 2, int cj = 2) {
  return simulate_impact(impact_scene(restitution, dt_fraction, scheme), v_rel, ci, cj);
}

// One linear piece: m x'' + c x' + k x = 0 with x(0) = x0, x'(0) = v0 (under-damped).
struct Piece {
  double m, c, k, x0, v0;
  double beta() const { return c / (2 * m); }
  double omega() const { return std::sqrt(k / m - beta() * beta()); }
  double x(double t) const {
    const double B = (v0 + beta() * x0) / omega();
    return std::exp(-beta() * t) * (x0 * std::cos(omega() * t) + B * std::sin(omega() * t));
  }
  double v(double t) const {
    const double B = (v0 + beta() * x0) / omega();
    return std::exp(-beta() * t) * (v0 * std::cos(omega() * t) + (-beta() * B - omega() * x0) * std::sin(omega() * t));
  }
};

// First t in (0, t_max] where f changes sign from its start, refined by bisection (or -1).
double first_root(const std::function<double(double)>& f, double t_max) {
  const int n = 20000;
  double a = 0, fa = f(1e-15 * t_max);
  for (int k = 1; k <= n; ++k) {
    double b = t_max * k / n;
    const double fb = f(b);
    if ((fa > 0) != (fb > 0)) {
      for (int it = 0; it < 100; ++it) {
        const double mid = 0.5 * (a + b);
        ((f(mid) > 0) == (fa > 0) ? a : b) = mid;
      }
      return 0.5 * (a + b);
    }
    a = b;
    fa = fb;
  }
  return -1;
}

// The piecewise closed form of the per-body law (contact_hcss.hpp): each of the three slopes is a
// damped oscillator about its own equilibrium, a piece ends where the overlap crosses a slope
// change (a piece of zero width, equal elements' middle slope, is stepped over), and the contact
// ends where the clamped force F_el - c v_n reaches zero.
Measured closed_form(const PairParams& p, double v0) {
  const double k[3] = {p.hcss.k_shell, p.hcss.k_mixed, p.hcss.k_core};
  const double c[3] = {p.damp_shell, p.damp_mixed, p.damp_core};
  const double lo[3] = {0, p.hcss.first_flat_m, p.hcss.both_flat_m};
  const double hi[3] = {p.hcss.first_flat_m, p.hcss.both_flat_m, 1e300};
  int j = 0;
  double delta = 0, v = v0, t = 0, max_overlap = 0;
  for (int piece = 0; piece < 16; ++piece) {
    const double b = hcss_force(p.hcss, lo[j]) - k[j] * lo[j];  // F_el = k_j delta + b_j on this piece
    const double eq = -b / k[j];
    const Piece q{p.m_eff_kg, c[j], k[j], delta - eq, v};
    const double T = 4 * M_PI / q.omega();
    const auto overlap = [&](double s) { return q.x(s) + eq; };
    const double t_end = first_root([&](double s) { return k[j] * overlap(s) + b + c[j] * q.v(s); }, T);
    const double t_up = j < 2 ? first_root([&](double s) { return overlap(s) - hi[j]; }, T) : -1;
    const double t_down = j > 0 ? first_root([&](double s) { return overlap(s) - lo[j]; }, T) : -1;
    double t_next = 1e300;
    for (double tt : {t_end, t_up, t_down})
      if (tt > 0) t_next = std::min(t_next, tt);
    REQUIRE(t_next < 1e300);
    const double t_turn = first_root([&](double s) { return q.v(s); }, T);
    if (t_turn > 0 && t_turn <= t_next) max_overlap = std::max(max_overlap, overlap(t_turn));
    t += t_next;
    v = q.v(t_next);
    if (t_next == t_end) return {-v / v0, t, max_overlap};
    const int dir = t_next == t_up ? 1 : -1;
    delta = dir > 0 ? hi[j] : lo[j];
    j += dir;
    while (j > 0 && j < 2 && lo[j] == hi[j]) j += dir;
  }
  FAIL("the closed form did not end");
  return {};
}

}  // namespace

TEST_CASE("shell-only impact: restitution and contact time of the clamped spring-dashpot", "[impact]") {
  for (double e : {0.3, 0.5, 0.8}) {
    const Scene s = test::scene_from(test::base_scene("hcss, damping", "material: {restitution: " + std::to_string(e) + "}\n"));
    const ContactTable table = build_contact_table(s.classes, s.material, s.wall_material, s.effects);
    const PairParams& p = table.between(2, 2);
    const Measured got = simulate_impact(1.0, e, 0.001);
    INFO("e = " << e);
    REQUIRE(got.max_overlap_m < p.hcss.first_flat_m);
    CHECK(got.restitution == Approx(e).epsilon(0.01));
    CHECK(got.duration_s == Approx(clamped_contact_time(p.zeta, std::sqrt(p.hcss.k_shell / p.m_eff_kg))).epsilon(0.01));
  }
}

TEST_CASE("sand.stiffness_scale: a quarter of the stiffness, twice the contact time and the overlap, the same restitution",
          "[impact]") {
  // A linear spring-dashpot's contact lasts pi / sqrt(k / m) (with the damping that keeps e):
  // k x 1/4 doubles it, and the deepest overlap v sqrt(m / k) with it.
  const auto impact = [](double scale) {
    const Scene s = test::scene_from(test::base_scene(
        "hcss, damping", "material: {restitution: 0.5}\ntime_step: {fraction_of_contact_time: 0.001}\n"
                         "sand: {preset: \"650\", elements: 942, stiffness_scale: " + std::to_string(scale) + "}\n"));
    return std::make_pair(s, simulate_impact(s, 1.0, 2, 2));
  };
  const auto [stiff, full] = impact(1.0);
  const auto [soft, quarter] = impact(0.25);
  CHECK(soft.classes[2].shell_stiffness_N_per_m == Approx(0.25 * stiff.classes[2].shell_stiffness_N_per_m).epsilon(1e-15));
  CHECK(soft.classes[2].core_stiffness_N_per_m == Approx(0.25 * stiff.classes[2].core_stiffness_N_per_m).epsilon(1e-15));
  CHECK(quarter.duration_s == Approx(2 * full.duration_s).epsilon(0.003));
  CHECK(quarter.max_overlap_m == Approx(2 * full.max_overlap_m).epsilon(0.003));
  CHECK(quarter.restitution == Approx(full.restitution).epsilon(0.003));
  CHECK(soft.resolved_yaml["sand"]["stiffness_scale"].as<double>() == 0.25);  // echoed, and read back once
  CHECK(parse_scene(soft.resolved_yaml, "echo").classes[2].shell_stiffness_N_per_m == soft.classes[2].shell_stiffness_N_per_m);
}

TEST_CASE("fast impact reaching the hard cores matches the piecewise closed form", "[impact]") {
  const Scene s = test::scene_from(test::base_scene("hcss, damping"));
  const ContactTable table = build_contact_table(s.classes, s.material, s.wall_material, s.effects);
  const PairParams& p = table.between(2, 2);
  const double v = 20.0;
  const Measured expect = closed_form(p, v);
  const Measured got = simulate_impact(v, 0.5, 0.001);
  REQUIRE(got.max_overlap_m > p.hcss.both_flat_m);  // the cores were reached
  CHECK(got.max_overlap_m == Approx(expect.max_overlap_m).epsilon(0.01));
  CHECK(got.duration_s == Approx(expect.duration_s).epsilon(0.01));
  CHECK(got.restitution == Approx(expect.restitution).epsilon(0.01));
  // The stiff cores shorten the contact compared with a shell-only one.
  CHECK(expect.duration_s < clamped_contact_time(p.zeta, std::sqrt(p.hcss.k_shell / p.m_eff_kg)));
}

TEST_CASE("at the default time step (adaptive, t_c / 10) a fill's impacts keep their restitution to 10 %", "[impact]") {
  // Not a closed-form check: it records what the default costs in accuracy on single contacts
  // (bench/accuracy_cost.md, docs/accuracy.md "The single contact"): at 2 m/s, the smallest
  // elements' shell contact is resolved at 1/10 of its time and loses about 9 %, the largest's at
  // 1/37 and about 2.5 %; the fixed t_c / 20 of before, about 1 %.
  const Scene defaults = test::scene_from(test::base_scene("hcss, damping", "material: {restitution: 0.5}\n"));
  REQUIRE(defaults.dt_adaptive);
  const Measured smallest = simulate_impact(defaults, 2.0, 3, 3), largest = simulate_impact(defaults, 2.0, 0, 0);
  CHECK(smallest.restitution == Approx(0.5).epsilon(0.10));
  CHECK(largest.restitution == Approx(0.5).epsilon(0.03));
  const Measured fixed = simulate_impact(2.0, 0.5, 0.05, "symplectic_euler", 3, 3);
  CHECK(fixed.restitution == Approx(0.5).epsilon(0.015));
  const Measured verlet = simulate_impact(2.0, 0.5, 0.05, "velocity_verlet", 3, 3);
  CHECK(verlet.restitution == Approx(0.5).epsilon(0.015));
}

TEST_CASE("core-reaching impacts of equal and unequal pairs at 2, 10 and 30 m/s follow the closed form", "[impact][hard]") {
  // 5.07 + 5.07 mm and 10.1 + 3.58 mm (#650's largest and smallest): contact time and deepest
  // overlap within 0.5 % of the piecewise closed form of the per-body law. At 2 m/s both pairs stay
  // in their shells; at 30 m/s both reach a core (the 5.07 mm pair both cores).
  const Scene s = impact_scene(0.5, 0.0005);
  const ContactTable table = build_contact_table(s.classes, s.material, s.wall_material, s.effects);
  for (const auto& [ci, cj] : {std::pair{2, 2}, std::pair{0, 3}}) {
    const PairParams& p = table.between(ci, cj);
    for (double v : {2.0, 10.0, 30.0}) {
      INFO("classes " << ci << " + " << cj << " at " << v << " m/s");
      const Measured expect = closed_form(p, v);
      const Measured got = simulate_impact(s, v, ci, cj);
      if (v == 2.0) CHECK(got.max_overlap_m < p.hcss.first_flat_m);   // shells only
      if (v == 30.0) CHECK(got.max_overlap_m > p.hcss.first_flat_m);  // a core was reached
      CHECK(got.max_overlap_m == Approx(expect.max_overlap_m).epsilon(0.005));
      CHECK(got.duration_s == Approx(expect.duration_s).epsilon(0.005));
      CHECK(got.restitution == Approx(expect.restitution).epsilon(0.01));
    }
  }
}

TEST_CASE("restitution of core-reaching impacts: the table of docs/physics.md", "[impact][hard]") {
  // The closed form of the per-body law (which the simulation follows, above): shell-only impacts
  // give the input e exactly; those that reach a core come out lower.
  struct Row {
    double e_in;
    int ci, cj;
    double at_2, at_10, at_30;
  };
  for (const Row& r : {Row{0.5, 2, 2, 0.500, 0.500, 0.422}, Row{0.5, 0, 3, 0.500, 0.500, 0.473},
                       Row{0.8, 2, 2, 0.800, 0.800, 0.771}, Row{0.8, 0, 3, 0.800, 0.795, 0.786}}) {
    const Scene s = test::scene_from(test::base_scene("hcss, damping", "material: {restitution: " + std::to_string(r.e_in) + "}\n"));
    const ContactTable table = build_contact_table(s.classes, s.material, s.wall_material, s.effects);
    const PairParams& p = table.between(r.ci, r.cj);
    INFO("e = " << r.e_in << ", classes " << r.ci << " + " << r.cj);
    CHECK(closed_form(p, 2.0).restitution == Approx(r.at_2).margin(0.0015));
    CHECK(closed_form(p, 10.0).restitution == Approx(r.at_10).margin(0.0015));
    CHECK(closed_form(p, 30.0).restitution == Approx(r.at_30).margin(0.0015));
  }
}

TEST_CASE("a 10:1 pair (20 and 2 mm) at 2, 10 and 30 m/s follows the closed form", "[impact][hard]") {
  // The hardest size ratio of the hard beds (tests/fixtures/ten_to_one.yaml): the small element's
  // shell goes flat long before the large one's, so the law's middle slope (one shell flat) carries
  // most of a fast impact. Contact time and deepest overlap within 0.5 % of the closed form.
  const Scene s = load_scene(test::source_file("tests/fixtures/ten_to_one.yaml"),
                             {"effects=[hcss, damping]", "time_step.fraction_of_contact_time=0.0005",
                              "time_step.integrator=symplectic_euler", "phases=[{type: fill, max_time_s: 0.01}]"});
  const auto by_size = [&](int a, int b) { return s.classes[a].diameter_m < s.classes[b].diameter_m; };
  std::vector<int> order(s.classes.size());
  for (std::size_t c = 0; c < order.size(); ++c) order[c] = static_cast<int>(c);
  std::sort(order.begin(), order.end(), by_size);
  const int small = order.front(), large = order.back();
  REQUIRE(s.classes[large].diameter_m / s.classes[small].diameter_m == Approx(10).epsilon(0.05));
  const ContactTable table = build_contact_table(s.classes, s.material, s.wall_material, s.effects);
  const PairParams& p = table.between(large, small);
  REQUIRE(p.hcss.first_flat_m < p.hcss.both_flat_m);  // three slopes
  for (double v : {2.0, 10.0, 30.0}) {
    INFO(v << " m/s");
    const Measured expect = closed_form(p, v);
    const Measured got = simulate_impact(s, v, large, small);
    if (v == 30.0) CHECK(got.max_overlap_m > p.hcss.first_flat_m);  // the small element's shell went flat
    CHECK(got.max_overlap_m == Approx(expect.max_overlap_m).epsilon(0.005));
    CHECK(got.duration_s == Approx(expect.duration_s).epsilon(0.005));
    CHECK(got.restitution == Approx(expect.restitution).epsilon(0.01));
  }
}

namespace {
struct WallImpact {
  Measured normal;           // restitution, contact time and deepest overlap of the normal motion
  double v_t_after, spin_R;  // m/s: the sliding speed after, and omega R (about the y axis)
};

// An element of class c hits the bottom at normal speed v_n while moving along x at v_t.
WallImpact simulate_wall_impact(const Scene& s, int c, double v_n, double v_t) {
  Particles p;
  const double R = s.classes[c].diameter_m / 2;
  test::place(p, s, c, V(0, 0, R + 1e-5), V(v_t, 0, -v_n));
  Simulation sim(s, p);
  const ContactSpan span = step_through_contact(
      sim, [&](const Particles& q) { return R - q.x(0).z(); }, [](const Particles& q) { return q.force[2] != 0; });
  const Particles& q = sim.particles();
  return {{q.v(0).z() / v_n, span.duration_s, span.max_overlap_m}, q.v(0).x(), q.w(0).y() * R};
}
}  // namespace

TEST_CASE("oblique impacts on the bottom at 2, 10 and 30 m/s: the normal closed form and Coulomb's impulse", "[impact][hard]") {
  // The wall's normal stays fixed, so the normal motion is the closed form of the element alone
  // against a rigid wall whatever the tangential force does (contact time and deepest overlap within
  // 0.5 %), at 45 degrees and at a glancing angle. At the glancing angle (v_t = 3 v_n > 7/2 mu (1 + e)
  // v_n) the contact slides throughout, so the tangential impulse is mu times the normal one:
  // v_t drops by mu (v_n,in + v_n,out) and omega R grows by 5/2 of that (a solid sphere).
  const Scene s = test::scene_from(test::base_scene("hcss, damping, friction",
      "walls: {restitution: 0.5, friction: 0.3}\n"
      "time_step: {integrator: symplectic_euler, fraction_of_contact_time: 0.0005}\n"));
  const ContactTable table = build_contact_table(s.classes, s.material, s.wall_material, s.effects);
  const int c = 0;  // #650's largest element, 10.1 mm
  const PairParams& w = table.wall[c];
  const double mu = s.wall_material.friction;
  for (double speed : {2.0, 10.0, 30.0})
    for (double tangent_over_normal : {1.0, 3.0}) {
      const double v_n = speed / std::hypot(1.0, tangent_over_normal), v_t = tangent_over_normal * v_n;
      INFO(speed << " m/s, v_t / v_n = " << tangent_over_normal);
      const Measured expect = closed_form(w, v_n);
      const WallImpact got = simulate_wall_impact(s, c, v_n, v_t);
      if (speed == 30.0) CHECK(got.normal.max_overlap_m > w.hcss.first_flat_m);  // the core was reached
      CHECK(got.normal.max_overlap_m == Approx(expect.max_overlap_m).epsilon(0.005));
      CHECK(got.normal.duration_s == Approx(expect.duration_s).epsilon(0.005));
      CHECK(got.normal.restitution == Approx(expect.restitution).epsilon(0.01));
      if (tangent_over_normal == 3.0) {
        const double dv_t = mu * v_n * (1 + got.normal.restitution);
        CHECK(v_t - got.v_t_after == Approx(dv_t).epsilon(0.005));
        CHECK(got.spin_R == Approx(2.5 * dv_t).epsilon(0.005));
      }
    }
}

TEST_CASE("the adaptive step: core-reaching impacts follow the closed form, each step resolves the slope in reach",
          "[impact][hard]") {
  // A fine adaptive step changes dt within the contact, as the slopes change: the impacts of the
  // fixed-step test above still follow the piecewise closed form within 0.5 %.
  const Scene fine = impact_scene(0.5, 0.0005, "symplectic_euler", true);
  const ContactTable table = build_contact_table(fine.classes, fine.material, fine.wall_material, fine.effects);
  for (const auto& [ci, cj] : {std::pair{2, 2}, std::pair{0, 3}})
    for (double v : {2.0, 10.0, 30.0}) {
      INFO("classes " << ci << " + " << cj << " at " << v << " m/s");
      const PairParams& p = table.between(ci, cj);
      const Measured expect = closed_form(p, v);
      const Measured got = simulate_impact(fine, v, ci, cj);
      CHECK(got.max_overlap_m == Approx(expect.max_overlap_m).epsilon(0.005));
      CHECK(got.duration_s == Approx(expect.duration_s).epsilon(0.005));
      CHECK(got.restitution == Approx(expect.restitution).epsilon(0.01));
    }

  // At t_c / 20: a shell-only impact (1 m/s) takes the longest step, 1/20 of the smallest
  // elements' shell contact time (this pair's own is longer): sqrt(k_c / k_s) = sqrt(5) fewer
  // steps than the fixed step, with the same restitution to 5 %.
  const double f = 0.05;
  const Scene adaptive = impact_scene(0.5, f, "symplectic_euler", true);
  const TimeStepInfo steps = resolve_time_step(adaptive, table);
  const PairParams& p22 = table.between(2, 2);
  const Measured slow = simulate_impact(adaptive, 1.0, 2, 2);
  const Measured slow_fixed = simulate_impact(impact_scene(0.5, f), 1.0, 2, 2);
  REQUIRE(slow.max_overlap_m < p22.hcss.first_flat_m);
  REQUIRE(f * M_PI * std::sqrt(p22.m_eff_kg / p22.hcss.k_shell) > steps.max_dt_s);
  CHECK(slow.duration_s / slow.steps == Approx(steps.max_dt_s).epsilon(1e-12));
  CHECK(double(slow_fixed.steps) / slow.steps == Approx(std::sqrt(5.0)).epsilon(0.05));
  CHECK(slow.restitution == Approx(0.5).epsilon(0.05));

  // The look-ahead: at 30 m/s the overlap crosses into the middle and the core slopes; every step
  // on a slope was already at most f of that slope's contact time (2 steps ahead at the speed).
  Particles two;
  const double R = adaptive.classes[2].diameter_m / 2;
  test::place(two, adaptive, 2, V(-R - 1e-5, 0, 0.08), V(15, 0, 0));
  test::place(two, adaptive, 2, V(R + 1e-5, 0, 0.08), V(-15, 0, 0));
  Simulation sim(adaptive, two);
  double deepest = 0;
  int core_steps = 0;
  for (int k = 0; k < 100000 && (k < 10 || sim.particles().force[0] != 0); ++k) {
    const double dt = sim.dt_s();
    sim.step();
    const double overlap = 2 * R - (sim.particles().x(1) - sim.particles().x(0)).norm();
    deepest = std::max(deepest, overlap);
    if (overlap <= 0) continue;
    const double k_in_use = hcss_slope(p22.hcss, overlap);
    INFO("step " << k << ", overlap " << overlap << " m");
    CHECK(dt <= f * M_PI * std::sqrt(p22.m_eff_kg / k_in_use) * (1 + 1e-12));
    core_steps += overlap > p22.hcss.both_flat_m;
  }
  CHECK(deepest > p22.hcss.both_flat_m);
  CHECK(core_steps > 5);

  // Without the dash-pot, an impact through the cores of the smallest elements at 20 m/s gives
  // its energy back to 1 % (0.4 % measured; kicking symplectic Euler by the new step alone when
  // the step changes, instead of half the old and half the new, gained 6.5 %).
  const Scene elastic = test::scene_from(
      test::base_scene("hcss", "time_step: {integrator: symplectic_euler, fraction_of_contact_time: 0.05, adaptive: true}\n"));
  const Measured through = simulate_impact(elastic, 20.0, 3, 3);
  CHECK(through.max_overlap_m > table.between(3, 3).hcss.both_flat_m);
  CHECK(std::abs(through.restitution * through.restitution - 1) < 0.01);
}
