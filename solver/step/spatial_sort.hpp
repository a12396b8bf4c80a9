// Re-sorting particles in space (z-major cell order), as HOOMD-blue does, so that the threads'
// static shares of the particle arrays are compact slabs of the flask: a thread then mostly reads
// and writes its own particles, and little data crosses between cores each step. At a few
// thousand elements a step takes tens of microseconds, and without this the cache traffic between
// the two cores cost more than the second core gained (measured: 2 threads slower than 1).
#pragma once
#include <vector>

#include "step/particles.hpp"

namespace gsdem {

// old_of_new: the order of the particles by cell (cell edge cell_m), z first, then y, then x;
// ties keep the current order, so the result is deterministic.
std::vector<int> spatial_order(const Particles& p, double cell_m);

}  // namespace gsdem
