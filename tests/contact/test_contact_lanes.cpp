// The pairs' batches give, lane by lane, what one contact at a time gives (the walls' way through
// the same law, contact_law.hpp) for the same pair, its normal and overlap found from x_i - x_j:
// on random contacts in the shell and core ranges, cohesive gaps, springs that stick, slip, turn,
// are new or are reset, for each set of effects that shapes the law. The law itself is checked
// piece by piece against closed forms in test_contact_law.cpp and the pieces' own tests.
#include <catch2/catch.hpp>

#include <random>

#include "contact/contact_lanes.hpp"
#include "contact/contact_law.hpp"
#include "support.hpp"

using namespace gsdem;
using V = Eigen::Vector3d;

namespace {

double rel_diff(const V& a, const V& b) { return (a - b).norm() / std::max(1e-12, std::max(a.norm(), b.norm())); }

template <unsigned E>
void compare_on_random_contacts(const ContactTable& table, int classes) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> unit(-1, 1);
  auto random_vec = [&](double scale) -> V { return V(unit(rng), unit(rng), unit(rng)) * scale; };
  const double dt = 2e-6, look_ahead_s = 1e-4;
  int touching = 0, gaps = 0, slipping = 0;
  for (int round = 0; round < 200; ++round) {
    PairLanes lanes{};
    struct Expected {
      bool interacts;
      ContactResult r;
      V spring;
    } expected[kLanes];
    for (int l = 0; l < kLanes; ++l) {
      const int ci = round % classes, cj = (round / classes + l) % classes;
      const PairParams& p = table.between(ci, cj);
      // Overlaps from a cohesive gap to deep in the core range; every 4th lane a fresh contact.
      const double delta = (unit(rng) * 1.2 + 0.6) * (p.hcss.both_flat_m + 1e-5);
      const V n = random_vec(1).normalized();
      const double arm_i = 1.2e-3 + 2e-3 * std::abs(unit(rng)), arm_j = 1.2e-3 + 2e-3 * std::abs(unit(rng));
      const BodyMotion bi{random_vec(0.2), random_vec(300)}, bj{random_vec(0.2), random_vec(300)};
      // A spring force (N) in (or near) the tangent plane; big ones slip.
      V spring = l % 4 == 0 ? V(V::Zero()) : random_vec(l % 2 ? 1e-3 : 10);
      spring -= 0.999 * spring.dot(n) * n;

      // The pair as the force loop sees it: x_i - x_j, from which both find normal and overlap.
      const V d = (arm_i + arm_j - delta) * n;
      const double inv_dist = 1 / std::sqrt(d.squaredNorm());
      const ContactGeometry g{d * inv_dist, arm_i + arm_j - d.squaredNorm() * inv_dist, arm_i, arm_j};
      Expected& e = expected[l];
      e.spring = spring;
      e.r = evaluate_contact<E>(p, g, bi, bj, dt, (E & kFriction) ? e.spring.data() : nullptr, look_ahead_s);
      e.interacts = e.r.force_i.norm() > 0;
      touching += delta > 0;
      gaps += delta <= 0 && e.interacts;
      slipping += (E & kFriction) && delta > 0 &&
                  (e.r.force_i - e.r.normal_force * n + cohesion_pull(p.cohesion.strength, p.cohesion.range_m, delta) * n).norm() >=
                      0.999999 * p.friction * e.r.normal_force;

      const V dv = bi.v - bj.v;
      lanes.set(l, p, d.data(), d.squaredNorm(), arm_i, arm_j, dv.data(), bi.w.data(), bj.w.data(), spring.data());
    }
    evaluate_lanes<E>(lanes, dt, TangentialRatios{table.pair[0].kt_per_kn, table.pair[0].ct_per_cn}, look_ahead_s);
    for (int l = 0; l < kLanes; ++l) {
      const Expected& e = expected[l];
      INFO("round " << round << " lane " << l);
      CHECK(rel_diff(V(lanes.fx[l], lanes.fy[l], lanes.fz[l]), e.r.force_i) < 1e-12);
      CHECK(rel_diff(V(lanes.tix[l], lanes.tiy[l], lanes.tiz[l]), e.r.torque_i) < 1e-12);
      CHECK(rel_diff(V(lanes.tjx[l], lanes.tjy[l], lanes.tjz[l]), e.r.torque_j) < 1e-12);
      if constexpr ((E & kFriction) != 0) CHECK(rel_diff(V(lanes.hx[l], lanes.hy[l], lanes.hz[l]), e.spring) < 1e-12);
      CHECK(lanes.omega2[l] == Approx(e.r.omega2).epsilon(1e-12));
      CHECK(lanes.normal_force[l] == Approx(e.r.normal_force).epsilon(1e-12));
    }
  }
  // The random contacts covered what they are meant to.
  CHECK(touching > 600);
  if constexpr ((E & kCohesion) != 0 && (E & kSjkr) == 0) CHECK(gaps > 100);  // sjkr: no pull across a gap
  if constexpr ((E & kFriction) != 0) CHECK(slipping > 100);
}

using Setup = test::ContactSetup;

}  // namespace

TEST_CASE("lanes = one contact at a time: the #650 squeeze's law (HCSS, dash-pot, friction, cohesion)", "[contact]") {
  const Setup s("hcss, damping, friction, cohesion");
  compare_on_random_contacts<kHcss | kDamping | kFriction | kCohesion>(s.table, s.table.classes);
}

TEST_CASE("lanes = one contact at a time: cohesion by the simplified JKR law", "[contact]") {
  const Setup s("hcss, damping, friction, cohesion",
                "{restitution: 0.5, friction: 0.5, cohesion_law: sjkr, cohesion_energy_density_J_per_m3: 2.0e5}");
  compare_on_random_contacts<kHcss | kDamping | kFriction | kCohesion | kSjkr>(s.table, s.table.classes);
}

TEST_CASE("lanes = one contact at a time: with rolling resistance", "[contact]") {
  const Setup s("hcss, damping, friction, cohesion, rolling");
  compare_on_random_contacts<kHcss | kDamping | kFriction | kCohesion | kRolling>(s.table, s.table.classes);
}

TEST_CASE("lanes = one contact at a time: elastic only, and without damping", "[contact]") {
  const Setup a("hcss");
  compare_on_random_contacts<kHcss>(a.table, a.table.classes);
  const Setup b("hcss, friction");
  compare_on_random_contacts<kHcss | kFriction>(b.table, b.table.classes);
}

TEST_CASE("the table's columns give each lane its row's constants, as the copy of the row does", "[contact]") {
  const Setup s("hcss, damping, friction, cohesion, rolling");
  REQUIRE(s.table.classes == 4);  // 16 rows: the columns fit
  const TableColumns columns(s.table.pair);
#if defined(__AVX512F__)
  REQUIRE(columns.usable);
#else
  REQUIRE_FALSE(columns.usable);  // the copy does it all
  return;
#endif
  std::mt19937 rng(3);
  std::uniform_int_distribution<int> any_row(0, static_cast<int>(s.table.pair.size()) - 1);
  const double d[3] = {1e-3, -2e-3, 3e-3}, v[3] = {0.1, 0.2, 0.3}, w[3] = {1, 2, 3}, h[3] = {4, 5, 6};
  for (int used : {1, 7, 8, 13, kLanes}) {
    PairLanes copied{}, picked{};
    for (int l = 0; l < used; ++l) {
      const int row = any_row(rng);
      copied.set(l, s.table.pair[row], d, 1e-5, 2e-3, 3e-3, v, w, w, h);
      picked.set_row(l, row, d, 1e-5, 2e-3, 3e-3, v, w, w, h);
    }
    columns.fill_constants(picked, used);
    for (int k = 0; k < TableColumns::kConstants; ++k)
      for (int l = 0; l < used; ++l) {
        INFO("lanes " << used << ", constant " << k << ", lane " << l);
        CHECK((picked.*PairLanes::kConstantLanes[k])[l] == (copied.*PairLanes::kConstantLanes[k])[l]);
      }
  }
  // Five classes are 25 rows: beyond two registers, so the force loop copies the rows instead.
  CHECK_FALSE(TableColumns(std::vector<PairParams>(25, s.table.pair[0])).usable);
}
