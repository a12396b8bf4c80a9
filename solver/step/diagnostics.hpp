// Whole-bed quantities for the history and the progress line: void fraction, kinetic energy, layers.
#pragma once
#include <vector>

#include "step/particles.hpp"
#include "step/walls.hpp"

namespace gsdem {

double solid_volume_m3(const Particles& p);
double bed_top_m(const Particles& p);  // highest point of any element (max z + R)
// Global void fraction 1 - V_solid / (pi R^2 h) of the paper, h the plate height during the squeeze,
// the bed height before it.
double void_fraction(const Particles& p, const Flask& f, double height_m);
double kinetic_energy_J(const Particles& p);  // translation and rotation
// `layers` equal-count layers by the current height (0 = bottom), as the paper's Fig. 8 colours.
void assign_layers(Particles& p, int layers);

}  // namespace gsdem
