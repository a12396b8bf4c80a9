// Two-sphere normal impacts through the real force loop and integrator, against closed forms:
// a shell-only impact is a linear spring-dashpot with the clamp (contact_damping.hpp); a fast one
// reaches the hard cores and is solved piecewise, each piece a damped oscillator in closed form.
#include <catch2/catch.hpp>
#include <cmath>
#include <functional>

#include "contact_damping.hpp"
#include "simulation.hpp"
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
};

// Head-on impact of two class-2 elements (5.07 mm) at relative speed v_rel.
Measured simulate_impact(double v_rel, double restitution, double dt_fraction, const std::string& scheme = "symplectic_euler") {
  const Scene s = test::scene_from(test::base_scene("hcss, damping",
      "material: {restitution: " + std::to_string(restitution) + "}\nwalls: {restitution: 0.5}\n"
      "time_step: {integrator: " + scheme + ", fraction_of_contact_time: " + std::to_string(dt_fraction) + "}\n"));
  Particles p;
  const double R = s.classes[2].diameter_m / 2;
  test::place(p, s, 2, V(-R - 1e-5, 0, 0.08), V(0.5 * v_rel, 0, 0));
  test::place(p, s, 2, V(R + 1e-5, 0, 0.08), V(-0.5 * v_rel, 0, 0));
  Simulation sim(s, p);
  long contact_steps = 0;
  double max_overlap = 0;
  bool started = false;
  for (int k = 0; k < 2000000; ++k) {
    sim.step();
    const Particles& q = sim.particles();
    const std::size_t a = index_of(q, 0), b = index_of(q, 1);
    max_overlap = std::max(max_overlap, 2 * R - (q.x(b) - q.x(a)).norm());
    const bool touching = q.force[3 * a] != 0;
    if (touching) {
      started = true;
      ++contact_steps;
    } else if (started) {
      const double v_after = q.v(b).x() - q.v(a).x();
      return {v_after / v_rel, contact_steps * sim.time_step().dt_s, max_overlap};
    }
  }
  FAIL("the contact never ended");
  return {};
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

// The piecewise closed form: shell, then cores, then shell again, ending when the force is zero.
Measured closed_form(const PairParams& p, double v0) {
  const double m = p.m_eff_kg, t = p.hcss.shell_range, ks = p.hcss.k_shell, kc = p.hcss.k_core;
  const Piece shell{m, p.damp_shell, ks, 0, v0};
  const double T = 4 * M_PI / shell.omega();
  const double t1 = first_root([&](double s) { return shell.x(s) - t; }, T);
  const double end1 = first_root([&](double s) { return ks * shell.x(s) + p.damp_shell * shell.v(s); }, T);
  if (t1 < 0 || (end1 > 0 && end1 < t1)) return {-shell.v(end1) / v0, end1, 0};
  const double offset = t - ks * t / kc;  // equilibrium of the core piece
  const Piece core{m, p.damp_core, kc, t - offset, shell.v(t1)};
  const double Tc = 4 * M_PI / core.omega();
  const double t2 = first_root([&](double s) { return core.x(s) - (t - offset); }, Tc);
  const double max_overlap = offset + core.x(first_root([&](double s) { return core.v(s); }, Tc));
  const Piece back{m, p.damp_shell, ks, t, core.v(t2)};
  const double t3 = first_root([&](double s) { return ks * back.x(s) + p.damp_shell * back.v(s); }, T);
  return {-back.v(t3) / v0, t1 + t2 + t3, max_overlap};
}

}  // namespace

TEST_CASE("shell-only impact: restitution and contact time of the clamped spring-dashpot", "[impact]") {
  for (double e : {0.3, 0.5, 0.8}) {
    const Scene s = test::scene_from(test::base_scene("hcss, damping", "material: {restitution: " + std::to_string(e) + "}\n"));
    const ContactTable table = build_contact_table(s.classes, s.material, s.wall_material, s.effects);
    const PairParams& p = table.between(2, 2);
    const Measured got = simulate_impact(1.0, e, 0.001);
    INFO("e = " << e);
    REQUIRE(got.max_overlap_m < p.hcss.shell_range);
    CHECK(got.restitution == Approx(e).epsilon(0.01));
    CHECK(got.duration_s == Approx(clamped_contact_time(p.zeta, std::sqrt(p.hcss.k_shell / p.m_eff_kg))).epsilon(0.01));
  }
}

TEST_CASE("fast impact reaching the hard cores matches the piecewise closed form", "[impact]") {
  const Scene s = test::scene_from(test::base_scene("hcss, damping"));
  const ContactTable table = build_contact_table(s.classes, s.material, s.wall_material, s.effects);
  const PairParams& p = table.between(2, 2);
  const double v = 20.0;
  const Measured expect = closed_form(p, v);
  const Measured got = simulate_impact(v, 0.5, 0.001);
  REQUIRE(got.max_overlap_m > p.hcss.shell_range);  // the cores were reached
  CHECK(got.max_overlap_m == Approx(expect.max_overlap_m).epsilon(0.01));
  CHECK(got.duration_s == Approx(expect.duration_s).epsilon(0.01));
  CHECK(got.restitution == Approx(expect.restitution).epsilon(0.01));
  // The stiff cores shorten the contact compared with a shell-only one.
  CHECK(expect.duration_s < clamped_contact_time(p.zeta, std::sqrt(p.hcss.k_shell / p.m_eff_kg)));
}

TEST_CASE("at the production time step (t_c / 20) the restitution error stays small", "[impact]") {
  // Not a closed-form check: it records what the default costs in accuracy (bench/ has the curve).
  const Measured euler = simulate_impact(1.0, 0.5, 0.05);
  const Measured verlet = simulate_impact(1.0, 0.5, 0.05, "velocity_verlet");
  CHECK(euler.restitution == Approx(0.5).epsilon(0.05));
  CHECK(verlet.restitution == Approx(0.5).epsilon(0.05));
}
