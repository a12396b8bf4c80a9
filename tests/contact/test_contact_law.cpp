// The contact law (contact_law.hpp), piece by piece, through one contact: each effect changes exactly
// its own part of a contact, and nothing when it is off.
#include <catch2/catch.hpp>

#include "contact/contact_law.hpp"
#include "support.hpp"

using namespace gsdem;
using V = Eigen::Vector3d;

namespace {
using Setup = test::ContactSetup;

// Two 5.07 mm elements overlapping by delta along x; i moves with v_i, j at rest.
// Whether the bodies interact: a force or a torque.
template <unsigned E>
bool contact(const PairParams& p, double delta, const V& v_i, const V& w_i, double* hist, ContactResult& r) {
  const double R = 5.07e-3 / 2;
  const ContactGeometry g{V(1, 0, 0), delta, R, R};
  r = evaluate_contact<E>(p, g, BodyMotion{v_i, w_i}, BodyMotion{V::Zero(), V::Zero()}, 1e-6, hist);
  return r.force_i.norm() > 0 || r.torque_i.norm() > 0 || r.torque_j.norm() > 0;
}
}  // namespace

TEST_CASE("elastic only: F = k_s delta along the normal, nothing else", "[contact]") {
  const Setup s("hcss");
  ContactResult r;
  REQUIRE(contact<kHcss>(s.pair(), 1e-4, V(-0.1, 0.2, 0), V(0, 0, 5), nullptr, r));
  CHECK(r.force_i.x() == Approx(s.pair().hcss.k_shell * 1e-4));
  CHECK(r.force_i.y() == 0);
  CHECK(r.torque_i.norm() == 0);
  CHECK_FALSE(contact<kHcss>(s.pair(), -1e-5, V::Zero(), V::Zero(), nullptr, r));
}

TEST_CASE("damping adds c v_n while approaching and never pulls", "[contact]") {
  const Setup s("hcss, damping");
  const PairParams& p = s.pair();
  constexpr unsigned E = kHcss | kDamping;
  ContactResult r;
  contact<E>(p, 1e-4, V(-0.1, 0, 0), V::Zero(), nullptr, r);  // approaching at 0.1 m/s
  CHECK(r.force_i.x() == Approx(p.hcss.k_shell * 1e-4 + p.damp_shell * 0.1));
  contact<E>(p, 1e-6, V(5.0, 0, 0), V::Zero(), nullptr, r);  // separating fast: clamped at zero
  CHECK(r.force_i.x() == 0);
  // Beyond the shell range the dash-pot uses the core slope.
  contact<E>(p, p.hcss.both_flat_m + 1e-5, V(-0.1, 0, 0), V::Zero(), nullptr, r);
  CHECK(r.force_i.x() == Approx(hcss_force(p.hcss, p.hcss.both_flat_m + 1e-5) + p.damp_core * 0.1));
  CHECK(p.damp_core > p.damp_shell);
}

TEST_CASE("friction: tangential force, torque, history; reset when the contact opens", "[contact]") {
  const Setup s("hcss, friction");
  constexpr unsigned E = kHcss | kFriction;
  double hist[3] = {0, 0, 0};
  ContactResult r;
  contact<E>(s.pair(), 1e-4, V(0, 0.01, 0), V::Zero(), hist, r);
  const double kt = s.pair().kt_per_kn * s.pair().hcss.k_shell;
  CHECK(hist[1] == Approx(-kt * 0.01 * 1e-6));  // the spring's force on i, -k_t v_t dt
  CHECK(r.force_i.y() == Approx(-kt * 0.01e-6));
  CHECK(r.torque_i.z() != 0);
  contact<E>(s.pair(), -1e-5, V::Zero(), V::Zero(), hist, r);
  CHECK(hist[1] == 0);
  // Without friction the same sliding gives no tangential force (and the kernel has no history).
  const Setup off("hcss");
  contact<kHcss>(off.pair(), 1e-4, V(0, 0.01, 0), V::Zero(), nullptr, r);
  CHECK(r.force_i.y() == 0);
}

TEST_CASE("cohesion: pull in contact and across the rupture gap, none without it", "[contact]") {
  const Setup s("hcss, cohesion");
  constexpr unsigned E = kHcss | kCohesion;
  const PairParams& p = s.pair();
  const double R_eff = 5.07e-3 / 4;
  CHECK(p.cohesion.strength == Approx(100 * R_eff));
  CHECK(p.cohesion.range_m == Approx(0.5 * 2 * s.scene.classes[2].shell_m));
  ContactResult r;
  REQUIRE(contact<E>(p, 1e-4, V::Zero(), V::Zero(), nullptr, r));
  CHECK(r.force_i.x() == Approx(p.hcss.k_shell * 1e-4 - p.cohesion.strength));
  REQUIRE(contact<E>(p, -0.5 * p.cohesion.range_m, V::Zero(), V::Zero(), nullptr, r));
  CHECK(r.force_i.x() == Approx(-0.5 * p.cohesion.strength));
  CHECK_FALSE(contact<E>(p, -1.01 * p.cohesion.range_m, V::Zero(), V::Zero(), nullptr, r));
  const Setup off("hcss");
  CHECK(off.pair().range_m == 0);
  CHECK_FALSE(contact<kHcss>(off.pair(), -0.5 * p.cohesion.range_m, V::Zero(), V::Zero(), nullptr, r));
}

TEST_CASE("rolling resistance: a torque against the relative spin, only with the effect", "[contact]") {
  const Setup s("hcss, friction, rolling");
  constexpr unsigned E = kHcss | kFriction | kRolling;
  double hist[3] = {0, 0, 0};
  ContactResult r;
  // Pure spin about the normal axis x gives no sliding, so all torque is rolling resistance.
  contact<E>(s.pair(), 1e-4, V::Zero(), V(2.0, 0, 0), hist, r);
  const double fn = s.pair().hcss.k_shell * 1e-4;
  CHECK(r.torque_i.x() == Approx(-s.pair().rolling_arm_m * fn));
  CHECK(r.torque_j.x() == Approx(s.pair().rolling_arm_m * fn));
  const Setup off("hcss, friction");
  hist[0] = hist[1] = hist[2] = 0;
  contact<kHcss | kFriction>(off.pair(), 1e-4, V::Zero(), V(2.0, 0, 0), hist, r);
  CHECK(r.torque_i.norm() == 0);
}

TEST_CASE("incompatible or unknown effects are refused by name", "[contact]") {
  CHECK_THROWS_WITH(parse_effects({"hcss", "rolling"}), Catch::Contains("'rolling' needs 'friction'"));
  CHECK_THROWS_WITH(parse_effects({"damping"}), Catch::Contains("'hcss'"));
  CHECK_THROWS_WITH(parse_effects({"hcss", "magic"}), Catch::Contains("unknown effect 'magic'"));
  CHECK(parse_effects({"hcss", "gravity"}) == (kHcss | kGravity));
}

TEST_CASE("pressing a contact into the core range leaves its tangential force unchanged", "[contact][hard]") {
  // Build a tangential force sliding in the shell range, then press the pair past both shells'
  // flattening without sliding: the stored spring force carries over (the slope only changes how
  // fast it grows later), where a spring kept as a displacement would jump by k_c / k_s = 5.
  const Setup s("hcss, friction");
  constexpr unsigned E = kHcss | kFriction;
  const PairParams& p = s.pair();
  double hist[3] = {0, 0, 0};
  ContactResult r;
  for (int k = 0; k < 50; ++k) contact<E>(p, 0.5 * p.hcss.first_flat_m, V(0, 0.01, 0), V::Zero(), hist, r);
  const double ft_shell = r.force_i.y();
  REQUIRE(ft_shell < 0);
  REQUIRE(std::abs(ft_shell) < p.friction * hcss_force(p.hcss, 0.5 * p.hcss.first_flat_m));  // sticking
  contact<E>(p, 1.5 * p.hcss.both_flat_m, V::Zero(), V::Zero(), hist, r);
  CHECK(r.force_i.y() == ft_shell);
  // And sliding on, each step adds k_t of the core slope.
  contact<E>(p, 1.5 * p.hcss.both_flat_m, V(0, 0.01, 0), V::Zero(), hist, r);
  CHECK(r.force_i.y() - ft_shell == Approx(-p.kt_per_kn * p.hcss.k_core * 0.01 * 1e-6));
}
