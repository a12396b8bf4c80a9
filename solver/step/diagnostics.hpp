// Whole-bed quantities for the history and the progress line: void fraction, kinetic energy, layers.
#pragma once
#include <vector>

#include "step/particles.hpp"
#include "step/rank_exchange.hpp"
#include "step/walls.hpp"

namespace gsdem {

// Of the first `count` particles (all by default; a rank's own elements, its ghosts after them).
double solid_volume_m3(const Particles& p, int count = -1);
double bed_top_m(const Particles& p, int count = -1);  // highest point of any element (max z + R)
// Mean height of the bed's free surface: the height at which a probe lowered at each point of a
// square grid (spacing probe_spacing_m) over the flask's cross-section first touches an element,
// averaged over the grid (0 where it reaches the bottom). What a profilometer reads off a filled
// flask; unlike bed_top_m it does not follow one element standing proud of the surface. On a rank
// of several, `ranks` makes it the whole bed's: each probe's height is the highest over the ranks
// (every rank calls it, with the same spacing).
double bed_surface_m(const Particles& p, const Flask& f, double probe_spacing_m, const RankExchange* ranks = nullptr);
// The spacing bed_surface_m probes at: probe_spacing_m, coarser where the flask would need more
// than 10^7 points.
double probe_grid_spacing_m(const Flask& f, double probe_spacing_m);
// The probe spacing bed_surface_m uses for a run: a quarter of the smallest element radius.
double surface_probe_spacing_m(const Particles& p);
// Global void fraction 1 - V_solid / (pi R^2 h) of the paper, h the plate height during the squeeze,
// the bed height before it; the patterns' volume (below h) is not the bed's.
double void_fraction(const Particles& p, const Flask& f, double height_m, double pattern_volume_m3 = 0);
double void_fraction(double solid_volume_m3, const Flask& f, double height_m, double pattern_volume_m3);
double kinetic_energy_J(const Particles& p, int count = -1);  // translation and rotation
// `layers` equal-count layers by the current height (0 = bottom), as the paper's Fig. 8 colours.
void assign_layers(Particles& p, int layers);
// The same over the ranks of a run on several: each rank's first `owned` elements get the layer of
// their height among all the ranks' elements (equal heights ordered by id).
void assign_layers(Particles& p, int owned, int layers, const RankExchange& ranks);

}  // namespace gsdem
