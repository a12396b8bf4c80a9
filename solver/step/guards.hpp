// Checks that stop a run gone wrong instead of letting it run on silently: a position or velocity
// that is not finite (a NaN or Inf from a force), an element that has left the flask (through the
// bottom, through the side, above the plate). The time loop calls check_state at every neighbour
// list build: an element's displacement is compared with the skin every step (neighbours.cpp),
// and a NaN or an element on its way out triggers a build, so the scan costs no extra pass.
#pragma once
#include <stdexcept>
#include <string>

#include "step/particles.hpp"
#include "step/walls.hpp"

namespace gsdem {

// The run's state is physically impossible; what() names the step, time, element, position and
// the quantity that failed.
class StateError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Throws StateError for the first element that is not finite or is fully outside the flask (its
// centre more than its radius beyond a wall: no contact can push it back).
void check_state(const Particles& p, const Flask& flask, const Plate& plate, long step, double time_s);

}  // namespace gsdem
