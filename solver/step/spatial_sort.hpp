// Re-sorting particles in space (cell order), as HOOMD-blue does, so that the threads' static
// shares of the particle arrays are compact slabs of the flask: a thread then mostly reads and
// writes its own particles, and little data crosses between cores each step. At a few thousand
// elements a step takes tens of microseconds, and without this the cache traffic between the two
// cores cost more than the second core gained (measured: 2 threads slower than 1).
//
// The slabs are cut across the bed's longest side: a plane of cells across it is the bed's
// smallest, so a particle's partners in the next planes are the fewest particles away in memory
// (the force loop sweeps through about three planes: at 10^5 elements in a wide bed, planes across
// its height would not stay in the caches), and the faces the threads' slabs share are the
// smallest. The paper's flask is taller than wide: z first, then y, then x. A foundry's flask,
// 300 x 300 x 150 mm, is wider than tall: x (or y) first, and the cells run along z fastest.
#pragma once
#include <array>
#include <vector>

#include "step/particles.hpp"

namespace gsdem {

// The axes of the cell order, slowest first: the longest side of the particles' cells (at equal
// lengths z, then y), then the other two in the order y, x, z.
std::array<int, 3> sort_axes(const Particles& p, double cell_m);
// The same order for a box of these extents (x, y, z): what the neighbour list's grid follows, so
// that particles next to each other in memory use cells next to each other.
std::array<int, 3> longest_first(const std::array<double, 3>& extent);

// old_of_new: the order of the particles by cell (cell edge cell_m), in sort_axes' order; ties
// keep the current order, so the result is deterministic.
std::vector<int> spatial_order(const Particles& p, double cell_m);

}  // namespace gsdem
