// The flask's walls and the plate (walls.hpp) that each element may reach before the neighbour
// list's next build, listed with the list as its pairs are: the force loop tests an element
// against those walls only. Most elements of a bed are far from every wall, and the gap tests
// and spring resets of every element against every wall at every step were a tenth of the force
// loop's time in the paper's squeeze.
//
// Rigorous, so the forces are the same bit for bit. The candidates are taken from where each
// element was at the list's build (NeighbourList::built_at). Between builds every element stays
// within half the skin of its build position plus the shift s the list's test measured from
// (needs_rebuild), so it has come towards a plane wall (inward normal n) by at most -n.s + skin/2
// and towards the cylinder by at most |s_xy| + skin/2; the wall itself has come by its own travel
// (the plate). An element is left out when its gap at the build exceeds its reach by a margin
// (the skin at a build); the wall's candidates are taken again when those two approaches add up
// to the margin (a falling bed, the plate's stroke), with a margin of what they then are plus
// half the skin.
#pragma once
#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <vector>

#include "step/walls.hpp"

namespace gsdem {

class NeighbourList;
struct ContactTable;
struct Particles;

class WallCandidates {
 public:
  // Per element of [begin, end) (from `begin`), bit w set where wall w may reach it (a wall that
  // is not there reaches none). shift_m: the common shift of the list's last test, or null where
  // it is not known (a run read back from a checkpoint, until its next list build; velocity
  // Verlet, which moves the elements between the test and the forces): then every wall is tested.
  // The wall springs (`history_doubles` per wall and element in wall_history, none without
  // friction) of an element left out of a wall's candidates are set to zero: it is beyond that
  // wall's reach, where the force loop forgets a spring.
  const std::uint8_t* update(const WallTable& walls, const Particles& p, const NeighbourList& list,
                             const ContactTable& table, const std::array<double, 3>* shift_m, int begin, int end,
                             std::vector<double>& wall_history, int history_doubles);

 private:
  // A wall as it was when its candidates were taken, and the margin they were taken with.
  struct Taken {
    bool valid = false;
    AnalyticWall wall;
    double margin_m = 0;
  };
  void take(int w, const AnalyticWall& wall, double margin_m, const Particles& p, const NeighbourList& list,
            const ContactTable& table, std::vector<double>& wall_history, int history_doubles, int wall_count);
  std::vector<std::uint8_t> near_;
  std::array<Taken, kMaxAnalyticWalls> taken_{};
  int build_ = -1, begin_ = -1, end_ = -1;
};

}  // namespace gsdem
