// Contact constants per pair of element classes and per class against a wall, derived once from
// the element table and the material. The kernel indexes it by class; it is small and stays in cache.
#pragma once
#include <algorithm>
#include <vector>

#include "contact/contact_cohesion.hpp"
#include "contact/contact_hcss.hpp"
#include "scene/material.hpp"
#include "scene/psd.hpp"

namespace gsdem {

struct PairParams {
  HcssPair hcss;
  double m_eff_kg;
  double inv_m_eff_per_kg;           // 1 / m_eff, for the adaptive step's omega^2 (contact_hcss.hpp)
  double zeta;                       // damping ratio (0 without the 'damping' effect)
  // N s/m, the dash-pot c = 2 zeta sqrt(m_eff k) for each of the three slopes (contact_hcss.hpp)
  double damp_shell, damp_mixed, damp_core;
  double kt_per_kn;                  // k_t / k of the slope in use (the material's ratio)
  double ct_per_cn;                  // c_t / c of the slope in use: sqrt(k_t / k), the same zeta
  double friction;                   // mu
  CohesionPair cohesion;             // the scene's cohesion law's (zero without the 'cohesion' effect)
  double rolling_arm_m;              // mu_r R_eff
  double range_m;                    // largest gap at which a force acts (the cohesion's, or 0)
};

struct ContactTable {
  int classes = 0;
  std::vector<PairParams> pair;  // [a * classes + b]
  std::vector<PairParams> wall;  // [a]
  int row(int a, int b) const { return a * classes + b; }  // the pair's index in `pair`
  const PairParams& between(int a, int b) const { return pair[row(a, b)]; }
  // How far apart the surfaces of a pair may be and still pull (m): the cohesion's longest range.
  double max_range_m() const {
    double r = 0;
    for (const PairParams& p : pair) r = std::max(r, p.range_m);
    return r;
  }
};

double element_mass_kg(const ElementClass& c, double density_kg_per_m3);

ContactTable build_contact_table(const std::vector<ElementClass>& classes, const Material& m,
                                 const WallMaterial& w, unsigned effects);

// Collision time of the stiffest contact, pi sqrt(m_eff / k_core), over all pairs and walls (s).
double min_contact_time_s(const ContactTable& t);
// Stability limit of explicit integration for that contact: (2 / omega)(sqrt(1 + zeta^2) - zeta).
double critical_time_step_s(const ContactTable& t);

// The contact times of one class pair (or a class against a wall, b = -1): pi sqrt(m_eff / k) on
// the shell slope and on the core slope.
struct PairContactTime {
  int a, b;
  double shell_s, core_s;
};
std::vector<PairContactTime> pair_contact_times(const ContactTable& t);

}  // namespace gsdem
