// Cundall-Strack tangential spring (incremental: its history is its force), dash-pot and slider.
#include <catch2/catch.hpp>

#include <Eigen/Core>

#include "contact/contact_tangential.hpp"

using namespace gsdem;
using V = Eigen::Vector3d;

namespace {
struct TangentialParams {
  double stiffness;  // N/m, k_t
  double damping;    // N s/m, c_t
  double friction;   // mu
};
// One step of tangential_step on Eigen vectors: updates the spring force f_s with the tangential
// relative velocity v_t and returns the tangential force on body i (N).
V tangential_force(const TangentialParams& p, const V& n, const V& v_t, double normal_force, double dt, V& f_s) {
  V f;
  tangential_step(n.x(), n.y(), n.z(), v_t.x(), v_t.y(), v_t.z(), p.stiffness * dt, p.damping,
                  p.friction * normal_force, f_s.x(), f_s.y(), f_s.z(), f.x(), f.y(), f.z());
  return f;
}
}  // namespace

TEST_CASE("the spring force grows by -k_t v_t dt", "[tangential]") {
  const TangentialParams p{1000, 0, 0.5};
  V f_s = V::Zero();
  const V f = tangential_force(p, V(0, 0, 1), V(0.1, 0, 0), 10, 1e-3, f_s);
  CHECK(f_s.x() == Approx(-0.1));  // -k_t v_t dt
  CHECK(f.x() == Approx(-0.1));
  CHECK(f.y() == 0);
}

TEST_CASE("a stiffer slope changes only later increments, never the force already stored", "[tangential]") {
  // 100 steps at k_t = 1000 N/m, then the normal law turns stiff (k_t x5, a shell gone flat).
  V f_s = V::Zero();
  const V n(0, 0, 1), v_t(0.01, 0, 0);
  const double dt = 1e-5;
  for (int k = 0; k < 100; ++k) tangential_force({1000, 0, 10}, n, v_t, 100, dt, f_s);
  const double before = f_s.x();
  CHECK(before == Approx(-1000 * 0.01 * 100 * dt));
  // At the switch, with no further sliding: the force is exactly what it was.
  const V at_switch = tangential_force({5000, 0, 10}, n, V::Zero(), 100, dt, f_s);
  CHECK(at_switch.x() == before);
  // Sliding on: the increments are five times larger.
  tangential_force({5000, 0, 10}, n, v_t, 100, dt, f_s);
  CHECK(f_s.x() - before == Approx(-5000 * 0.01 * dt));
}

TEST_CASE("the slider caps |F_t| at mu F_n and resets the spring", "[tangential]") {
  const TangentialParams p{1000, 0, 0.5};
  V f_s(-50, 0, 0);  // would give 50 N
  const V f = tangential_force(p, V(0, 0, 1), V::Zero(), 10, 1e-3, f_s);
  CHECK(f.norm() == Approx(5.0));
  CHECK(f.x() == Approx(-5.0));
  CHECK(f_s.x() == Approx(-5.0));  // exactly the slip force, nothing stored beyond it
}

TEST_CASE("a sliding contact carries mu F_n through a drop of the dash-pot (a core contact unloading)", "[tangential]") {
  // Sliding at 10 m/s with c_t = 2 N s/m, then c_t falls to 0.5 (the core slope back to the
  // shell's): the force stays at mu F_n = 5 N, it does not drop by 1.5 x 10 N.
  V f_s = V::Zero();
  const V n(0, 0, 1), v_t(10, 0, 0);
  for (int k = 0; k < 10; ++k) tangential_force({1000, 2.0, 0.5}, n, v_t, 10, 1e-6, f_s);
  CHECK(f_s.x() == Approx(-5.0));  // the slip force, without the dash-pot's share
  const V after = tangential_force({200, 0.5, 0.5}, n, v_t, 10, 1e-6, f_s);
  CHECK(after.x() == Approx(-5.0));
  // Stopped, it unloads from the slip force.
  CHECK(tangential_force({200, 0.5, 0.5}, n, V::Zero(), 10, 1e-6, f_s).x() == Approx(-5.0));
}

TEST_CASE("history turns into the new tangent plane keeping its length", "[tangential]") {
  const TangentialParams p{1000, 0, 10};
  V f_s(1e-1, 0, 1e-1);  // has a normal part for n = z
  tangential_force(p, V(0, 0, 1), V::Zero(), 10, 1e-3, f_s);
  CHECK(f_s.z() == Approx(0).margin(1e-15));
  CHECK(f_s.norm() == Approx(std::sqrt(2.0) * 1e-1));
}

TEST_CASE("the dash-pot opposes the sliding velocity", "[tangential]") {
  const TangentialParams p{0, 2.0, 10};
  V f_s = V::Zero();
  const V f = tangential_force(p, V(0, 0, 1), V(0, 0.3, 0), 100, 1e-6, f_s);
  CHECK(f.y() == Approx(-0.6));
}
