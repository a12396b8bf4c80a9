// Material inputs (scene file) and the per-pair contact constants derived from them once, when the
// scene is resolved, so the inner loop only looks them up (contact_table.hpp).
#pragma once

namespace gsdem {

struct Material {
  double density_kg_per_m3 = 2185;
  double restitution = 0.5;                 // normal, e
  double friction = 0.5;                    // Coulomb mu, particle-particle
  double tangential_stiffness_ratio = 2.0 / 7.0;  // k_t / k_n (current slope)
  double rolling_friction = 0.0;            // mu_r, used with the 'rolling' effect
  double cohesion_strength_N_per_m = 0.0;   // F_coh = strength * R_eff, with the 'cohesion' effect
  double cohesion_rupture_ratio = 0.5;      // rupture gap = ratio * t_ij (the combined shell)
  double drag_coefficient = 0.44;           // C_d of the 'drag' effect (sphere, Newton regime)
  double air_density_kg_per_m3 = 1.2;
};

struct WallMaterial {
  double restitution = 0.5;
  double friction = 0.3;
  bool cohesion = false;  // does the bentonite stick to the flask and plate?
};

}  // namespace gsdem
