// Contact constants per pair of element classes and per class against a wall, derived once from
// the element table and the material. The kernel indexes it by class; it is small and stays in cache.
#pragma once
#include <vector>

#include "contact_cohesion.hpp"
#include "contact_hcss.hpp"
#include "material.hpp"
#include "psd.hpp"

namespace gsdem {

struct PairParams {
  HcssPair hcss;
  double m_eff_kg;
  double zeta;                       // damping ratio (0 without the 'damping' effect)
  double damp_shell, damp_core;      // N s/m, c = 2 zeta sqrt(m_eff k) with k the current slope
  double kt_shell, kt_core;          // N/m, tangential stiffness for each slope
  double damp_t_shell, damp_t_core;  // N s/m
  double friction;                   // mu
  CohesionParams cohesion;           // zero pull without the 'cohesion' effect
  double rolling_arm_m;              // mu_r R_eff
  double range_m;                    // largest gap at which a force acts (the rupture gap or 0)
};

struct ContactTable {
  int classes = 0;
  std::vector<PairParams> pair;  // [a * classes + b]
  std::vector<PairParams> wall;  // [a]
  const PairParams& between(int a, int b) const { return pair[a * classes + b]; }
};

double element_mass_kg(const ElementClass& c, double density_kg_per_m3);

ContactTable build_contact_table(const std::vector<ElementClass>& classes, const Material& m,
                                 const WallMaterial& w, unsigned effects);

// Collision time of the stiffest contact, pi sqrt(m_eff / k_core), over all pairs and walls (s).
double min_contact_time_s(const ContactTable& t);
// Stability limit of explicit integration for that contact: (2 / omega)(sqrt(1 + zeta^2) - zeta).
double critical_time_step_s(const ContactTable& t);

}  // namespace gsdem
