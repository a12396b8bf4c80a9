// Checks that stop a run gone wrong instead of letting it run on silently: a position or velocity
// that is not finite (a NaN or Inf from a force), an element that has left the flask (through the
// bottom, through the side, above the plate), a speed the time step cannot resolve, cores that
// pass through each other or through a wall (checked at each history sample, where the contacts
// are counted). The time loop calls check_state at every neighbour list build: an element's
// displacement is compared with the skin every step (neighbours.cpp), and a NaN or an element on
// its way out triggers a build, so the scan costs no extra pass.
#pragma once
#include <stdexcept>
#include <string>

#include "scene/scene.hpp"
#include "step/particles.hpp"
#include "step/mesh_wall.hpp"
#include "step/walls.hpp"

namespace gsdem {

// The run's state is physically impossible; what() names the step, time, element, position and
// the quantity that failed.
class StateError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Throws StateError for the first element that is not finite, is fully outside the flask (its
// centre more than its radius beyond a wall: no contact can push it back), or moves more than
// max_travel_m in a step of dt_s (the time step cannot resolve its contacts).
void check_state(const Particles& p, const Flask& flask, const Plate& plate, long step, double time_s, double dt_s,
                 double max_travel_m);

// The largest travel per step that check_state allows: the limit's fraction of the thinnest shell.
double max_travel_per_step_m(const Particles& p, const GuardLimits& limits);

// The message for two elements whose cores overlap by `interpenetration` of the smaller core radius.
std::string core_interpenetration_message(const Particles& p, int i, int j, double interpenetration, double limit,
                                          long step, double time_s);

// The element whose core reaches deepest into a wall (bottom, side, plate).
struct WallCoreDepth {
  double depth = 0;  // (r_c - distance from the centre to the wall) / r_c, 0 if no core reaches one
  int element = -1;  // storage index
  WallRole wall = WallRole::kBottom;
};
WallCoreDepth deepest_core_in_wall(const Particles& p, const WallTable& walls, const std::vector<MeshWall>& meshes = {});

// The message for a core `d.depth` of its radius inside a wall.
std::string core_in_wall_message(const Particles& p, const WallCoreDepth& d, double limit, long step, double time_s);

}  // namespace gsdem
