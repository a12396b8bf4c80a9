#include "contact/contact_table.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "contact/contact_damping.hpp"
#include "contact/contact_sjkr.hpp"
#include "scene/effects.hpp"

namespace gsdem {

double element_mass_kg(const ElementClass& c, double density_kg_per_m3) {
  return density_kg_per_m3 * M_PI / 6 * std::pow(c.diameter_m, 3);
}

namespace {
HcssBody body(const ElementClass& c) { return {c.shell_stiffness_N_per_m, c.core_stiffness_N_per_m, c.shell_m}; }

// shell_range: the shells' combined thickness, which scales the cohesive bridge's rupture gap.
PairParams make_pair(const HcssPair& hcss, double shell_range, double m_eff, double r_eff,
                     double restitution, double friction, bool cohesion, const Material& m,
                     unsigned effects) {
  PairParams p{};
  p.hcss = hcss;
  p.m_eff_kg = m_eff;
  p.inv_m_eff_per_kg = 1 / m_eff;
  p.zeta = (effects & kDamping) ? zeta_from_restitution(restitution) : 0.0;
  p.damp_shell = 2 * p.zeta * std::sqrt(m_eff * hcss.k_shell);
  p.damp_mixed = 2 * p.zeta * std::sqrt(m_eff * hcss.k_mixed);
  p.damp_core = 2 * p.zeta * std::sqrt(m_eff * hcss.k_core);
  p.kt_per_kn = m.tangential_stiffness_ratio;
  p.ct_per_cn = std::sqrt(m.tangential_stiffness_ratio);
  p.friction = (effects & kFriction) ? friction : 0.0;
  if ((effects & kCohesion) && cohesion) {
    p.cohesion = m.cohesion_law == CohesionLaw::kSjkr
                     ? sjkr_pair(m.cohesion_energy_density_J_per_m3)
                     : bridge_pair(m.cohesion_strength_N_per_m, m.cohesion_rupture_ratio, r_eff, shell_range);
    p.range_m = p.cohesion.range_m;
  }
  p.rolling_arm_m = (effects & kRolling) ? m.rolling_friction * r_eff : 0.0;
  return p;
}
}  // namespace

ContactTable build_contact_table(const std::vector<ElementClass>& classes, const Material& m,
                                 const WallMaterial& w, unsigned effects) {
  ContactTable t;
  t.classes = static_cast<int>(classes.size());
  t.pair.resize(classes.size() * classes.size());
  for (size_t a = 0; a < classes.size(); ++a) {
    const auto& ca = classes[a];
    const double ma = element_mass_kg(ca, m.density_kg_per_m3);
    for (size_t b = 0; b < classes.size(); ++b) {
      const auto& cb = classes[b];
      const double mb = element_mass_kg(cb, m.density_kg_per_m3);
      const double ra = ca.diameter_m / 2, rb = cb.diameter_m / 2;
      t.pair[a * classes.size() + b] =
          make_pair(hcss_pair(body(ca), body(cb)), ca.shell_m + cb.shell_m, ma * mb / (ma + mb), ra * rb / (ra + rb), m.restitution,
                    m.friction, true, m, effects);
    }
    // A wall is rigid and flat: the particle's own stiffnesses and shell, its own mass and radius.
    t.wall.push_back(make_pair(hcss_wall(body(ca)), ca.shell_m, ma,
                               ca.diameter_m / 2, w.restitution, w.friction, w.cohesion, m, effects));
  }
  return t;
}

namespace {
template <class F>
double min_over_contacts(const ContactTable& t, F f) {
  double best = std::numeric_limits<double>::infinity();
  for (const auto& p : t.pair) best = std::min(best, f(p));
  for (const auto& p : t.wall) best = std::min(best, f(p));
  return best;
}
}  // namespace

double min_contact_time_s(const ContactTable& t) {
  return min_over_contacts(t, [](const PairParams& p) { return M_PI * std::sqrt(p.m_eff_kg / p.hcss.k_core); });
}

double critical_time_step_s(const ContactTable& t) {
  return min_over_contacts(t, [](const PairParams& p) {
    const double omega = std::sqrt(p.hcss.k_core / p.m_eff_kg);
    return 2 / omega * (std::sqrt(1 + p.zeta * p.zeta) - p.zeta);
  });
}

std::vector<PairContactTime> pair_contact_times(const ContactTable& t) {
  const auto times = [](int a, int b, const PairParams& p) {
    return PairContactTime{a, b, M_PI * std::sqrt(p.m_eff_kg / p.hcss.k_shell), M_PI * std::sqrt(p.m_eff_kg / p.hcss.k_core)};
  };
  std::vector<PairContactTime> out;
  for (int a = 0; a < t.classes; ++a)
    for (int b = a; b < t.classes; ++b) out.push_back(times(a, b, t.between(a, b)));
  for (int a = 0; a < t.classes; ++a) out.push_back(times(a, -1, t.wall[a]));
  return out;
}

}  // namespace gsdem
