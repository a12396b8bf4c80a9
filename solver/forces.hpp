// The force loop: particle-particle contacts from the neighbour list, particle-wall contacts, and
// per-particle body forces other than gravity (drag). One loop body, instantiated for each set of
// effects; select_force_kernel picks the instance once, when the run starts.
#pragma once
#include <vector>

#include "contact_table.hpp"
#include "neighbours.hpp"
#include "particles.hpp"
#include "walls.hpp"

namespace gsdem {

struct ForceContext {
  Particles& particles;
  NeighbourList& neighbours;
  const ContactTable& table;
  const Flask& flask;
  const Plate& plate;
  const Material& material;
  std::vector<double>& wall_history;  // 3 doubles x kWallCount per particle with friction, else empty
  double dt_s;
  WallLoads loads;  // out
};

using ForceKernel = void (*)(ForceContext&);

// Only the bits of kContactEffects | kDrag matter; the others are ignored.
ForceKernel select_force_kernel(unsigned effects);

// Contacts with overlap > 0 per particle, particle-particle only (the output contract's
// `coordination`); returns the number of such pairs.
long count_contacts(const Particles& p, const NeighbourList& list, std::vector<int>& coordination);

}  // namespace gsdem
