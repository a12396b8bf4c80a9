// Material inputs (scene file) and the per-pair contact constants derived from them once, when the
// scene is resolved, so the inner loop only looks them up (contact_table.hpp).
#pragma once
#include "scene/effects.hpp"

namespace gsdem {

// The laws the 'cohesion' effect can follow (material.cohesion_law), each a piece under contact/.
enum class CohesionLaw { kBridge, kSjkr };

struct CohesionLawInfo {
  CohesionLaw law;
  const char* name;          // as material.cohesion_law gives it
  const char* strength_key;  // its material key: what `gsdem calibrate` searches
  const char* strength_unit;
  unsigned kernel_bit;       // the bit the force kernel is compiled for (effects.hpp), 0: the default law
};

inline constexpr CohesionLawInfo kCohesionLaws[] = {
    // A liquid bridge: F_coh = strength R_eff while touching, falling to zero at the rupture gap
    // (contact/contact_cohesion.hpp).
    {CohesionLaw::kBridge, "bridge", "cohesion_strength_N_per_m", "N/m", 0},
    // LIGGGHTS's simplified JKR: F = k A, the energy density times the contact area, while touching
    // (contact/contact_sjkr.hpp).
    {CohesionLaw::kSjkr, "sjkr", "cohesion_energy_density_J_per_m3", "J/m^3", kSjkr},
};

inline const CohesionLawInfo& cohesion_law_info(CohesionLaw law) {
  for (const auto& row : kCohesionLaws)
    if (row.law == law) return row;
  return kCohesionLaws[0];
}

struct Material {
  double density_kg_per_m3 = 2185;
  double restitution = 0.5;                 // normal, e
  double friction = 0.5;                    // Coulomb mu, particle-particle
  double tangential_stiffness_ratio = 2.0 / 7.0;  // k_t / k_n (current slope)
  double rolling_friction = 0.0;            // mu_r, used with the 'rolling' effect
  CohesionLaw cohesion_law = CohesionLaw::kBridge;  // with the 'cohesion' effect
  double cohesion_strength_N_per_m = 0.0;   // the bridge: F_coh = strength * R_eff
  double cohesion_rupture_ratio = 0.5;      // the bridge: rupture gap = ratio * t_ij (the combined shell)
  double cohesion_energy_density_J_per_m3 = 0.0;  // sjkr: F = k A
  double drag_coefficient = 0.44;           // C_d of the 'drag' effect (sphere, Newton regime)
  double air_density_kg_per_m3 = 1.2;
};

// The strength of the material's cohesion law, in its unit (CohesionLawInfo::strength_unit).
inline double cohesion_strength(const Material& m) {
  return m.cohesion_law == CohesionLaw::kSjkr ? m.cohesion_energy_density_J_per_m3 : m.cohesion_strength_N_per_m;
}

struct WallMaterial {
  double restitution = 0.5;
  double friction = 0.3;
  bool cohesion = false;  // does the bentonite stick to the flask and plate?
};

}  // namespace gsdem
