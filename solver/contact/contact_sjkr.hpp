// Cohesion by the simplified JKR model of LIGGGHTS (material.cohesion_law: sjkr; LIGGGHTS's
// `cohesion sjkr`): while two elements overlap they pull with a force proportional to the area of
// their contact, F = k A, k an energy density (J/m^3), A = pi a^2 the circle in which their
// spheres intersect; nothing across a gap. After Johnson, Kendall and Roberts (Proc. R. Soc. A 324
// (1971) 301), simplified to the geometric overlap as LIGGGHTS's cohesion_model_sjkr does, so a
// LIGGGHTS scene's cohesionEnergyDensity is this law's material.cohesion_energy_density_J_per_m3.
// The pull is added to the normal force as in LIGGGHTS; gsdem's Coulomb limit uses the repulsive
// normal force alone, as with the bridge (docs/physics.md).
#pragma once
#include <cmath>

#include "contact/contact_cohesion.hpp"

namespace gsdem {

// The sjkr constants of a pair: its energy density, no reach beyond touching.
inline CohesionPair sjkr_pair(double energy_density_J_per_m3) { return {energy_density_J_per_m3, 0.0}; }

// a^2 (m^2) of spheres of radii r_i, r_j (r_j = 0: a flat wall) overlapping by delta > 0: with
// d = r_i + r_j - delta, a^2 = delta (2 r_i - delta) (2 r_j - delta) (2 r_i + 2 r_j - delta) / (4 d^2),
// which against a wall (r_j to infinity) is delta (2 r_i - delta). Zero at a gap.
inline double sjkr_contact_radius2(double delta, double r_i, double r_j) {
  const double wall = delta * (2 * r_i - delta);
  const double d = r_i + r_j - delta;
  const double pair = wall * (2 * r_j - delta) * (2 * (r_i + r_j) - delta) / (4 * d * d);
  return delta > 0 ? (r_j > 0 ? pair : wall) : 0.0;
}

// Attractive force magnitude (N, >= 0) at overlap delta (m): k pi a^2.
inline double sjkr_pull(double energy_density_J_per_m3, double delta, double r_i, double r_j) {
  return energy_density_J_per_m3 * M_PI * sjkr_contact_radius2(delta, r_i, r_j);
}

}  // namespace gsdem
