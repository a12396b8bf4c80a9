// Initial placement: elements dropped at random, non-overlapping positions inside the flask (the
// paper: "preset using random number", then free fall). Largest first, so the big ones find room.
#pragma once
#include <vector>

#include "step/particles.hpp"
#include "scene/psd.hpp"
#include "step/walls.hpp"

namespace gsdem {

// Fills `p` with the classes' elements between floor_m (the bottom, or above a pattern standing
// on it) and height_m, seeded, reproducible. Throws std::runtime_error naming the class when no
// free spot is found (the region is too full).
void insert_random(Particles& p, const std::vector<ElementClass>& classes, double density_kg_per_m3,
                   const Flask& flask, double height_m, unsigned seed, double floor_m = 0);

}  // namespace gsdem
