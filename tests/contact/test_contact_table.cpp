// Per-pair constants derived once from the element table and the material.
#include <catch2/catch.hpp>
#include <cmath>

#include "contact/contact_damping.hpp"
#include "support.hpp"

using namespace gsdem;

TEST_CASE("pairs combine in series; walls use the particle's own values", "[table]") {
  const Scene s = test::scene_from(test::base_scene("hcss, damping, friction"));
  const ContactTable t = build_contact_table(s.classes, s.material, s.wall_material, s.effects);
  const auto& c = s.classes;
  const PairParams& p03 = t.between(0, 3);
  CHECK(p03.hcss.k_shell == Approx(c[0].shell_stiffness_N_per_m * c[3].shell_stiffness_N_per_m /
                                   (c[0].shell_stiffness_N_per_m + c[3].shell_stiffness_N_per_m)));
  // Class 3 (3.58 mm) is flat first; then its core is in series with class 0's shell.
  CHECK(p03.hcss.k_mixed == Approx(series_stiffness(c[3].core_stiffness_N_per_m, c[0].shell_stiffness_N_per_m)));
  CHECK(p03.hcss.first_flat_m < c[0].shell_m + c[3].shell_m);
  const double m0 = element_mass_kg(c[0], 2185), m3 = element_mass_kg(c[3], 2185);
  CHECK(p03.m_eff_kg == Approx(m0 * m3 / (m0 + m3)));
  CHECK(p03.damp_shell == Approx(2 * zeta_from_restitution(0.5) * std::sqrt(p03.m_eff_kg * p03.hcss.k_shell)));
  CHECK(p03.damp_mixed == Approx(2 * zeta_from_restitution(0.5) * std::sqrt(p03.m_eff_kg * p03.hcss.k_mixed)));
  CHECK(p03.kt_per_kn == Approx(2.0 / 7));
  CHECK(p03.ct_per_cn * p03.ct_per_cn == Approx(2.0 / 7));  // c_t = 2 zeta sqrt(m k_t)
  CHECK(t.between(3, 0).hcss.k_core == p03.hcss.k_core);
  CHECK(t.wall[1].hcss.k_core == c[1].core_stiffness_N_per_m);
  CHECK(t.wall[1].hcss.first_flat_m == c[1].shell_m);
  CHECK(t.wall[1].hcss.both_flat_m == c[1].shell_m);
  CHECK(t.wall[1].friction == 0.3);
  CHECK(t.wall[1].range_m == 0);  // walls take no cohesion by default
}

TEST_CASE("contact time from the stiffest contact and the lightest element", "[table]") {
  const Scene s = test::scene_from(test::base_scene("hcss, damping"));
  const ContactTable t = build_contact_table(s.classes, s.material, s.wall_material, s.effects);
  // The smallest #650 element (3.58 mm) against the wall: m and k_c of its own.
  const double m = element_mass_kg(s.classes[3], 2185);
  const double tc_wall = M_PI * std::sqrt(m / s.classes[3].core_stiffness_N_per_m);
  CHECK(min_contact_time_s(t) == Approx(tc_wall).epsilon(0.02));
  CHECK(min_contact_time_s(t) <= tc_wall);
  CHECK(critical_time_step_s(t) < min_contact_time_s(t) * 2 / M_PI);
}
