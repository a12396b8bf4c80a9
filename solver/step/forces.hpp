// The force loop: one sweep over a thread's particles, in passes per particle (forces.cpp): its
// pairs from the neighbour list (in SIMD batches), the flask's walls and the plate, the patterns'
// triangles, the body forces other than gravity (drag), then the walls' loads. Instantiated for
// each set of effects; select_force_kernel picks the instance once, when the run starts.
#pragma once
#include <array>
#include <vector>

#include "contact/contact_table.hpp"
#include "step/mesh_wall.hpp"
#include "step/neighbours.hpp"
#include "step/particles.hpp"
#include "step/wall_candidates.hpp"
#include "step/walls.hpp"

namespace gsdem {

struct ForceContext {
  Particles& particles;
  NeighbourList& neighbours;
  const ContactTable& table;
  const WallTable& walls;
  const Material& material;
  std::vector<double>& wall_history;  // 3 doubles per wall of the table per particle with friction, else empty
  const std::vector<MeshWall>& meshes;
  std::vector<double>& mesh_history;  // kMeshSlots x kMeshSlotDoubles per particle with friction and meshes, else empty
  const std::vector<MeshCandidates>& mesh_candidates;  // per mesh, each particle's triangles within reach
  double dt_s;
  double look_ahead_s;  // the adaptive step's look-ahead (step/time_step.hpp)
  // The common shift of the list's last test (neighbours.hpp), for the walls' candidates; null
  // where the elements may have moved since that test (WallCandidates::update).
  const std::array<double, 3>* list_shift_m;
};

// One thread's share of a step: a contiguous range of particles (a slab of the flask, as the
// particles are sorted in space). The thread writes the forces of its own particles directly; a
// pair whose partner j lies beyond the range (j > i always, the list is a half list) puts j's share
// into the spill buffer, which is added to j after a barrier (Simulation::advance has the thread
// before j's share do it, with j's integration: the spills are in its cache). So only the slab
// boundaries cross between cores, and each particle's sum is in a fixed order: reproducible for a
// thread count, different across thread counts only by round-off.
struct ThreadShare {
  int begin = 0, end = 0;
  // The forces on particles [end, spill_end), from index 0: as long as the share's pairs reach
  // (3 x the next share's band, not 3N: a million elements would clear 48 MB at every list build).
  std::vector<double> spill_force, spill_torque;
  int spill_end = 0;
  // [begin, shared_end) are the particles of this share that earlier shares' pairs reach (they
  // get spills, and are read by those threads): the rest, [shared_end, end), no other thread
  // touches in a step, so they can be integrated as soon as this thread's forces are done.
  int shared_end = 0;
  // Each wall of the table's load (N, along its normal) and the elements touching it: the run's
  // WallLoads are their sums by role.
  std::array<double, kMaxAnalyticWalls> wall_load_N{};
  std::array<int, kMaxAnalyticWalls> wall_contacts{};
  // The meshes' loads: the force on each mesh (N) and, per triangle (numbered across the meshes,
  // MeshWall::first_triangle), the normal load (N) and the contacts; reset at the next step where
  // `touched` lists (a triangle may be listed twice: harmless).
  std::vector<Eigen::Vector3d> mesh_force_N;
  std::vector<double> triangle_load_N;
  std::vector<int> triangle_contacts, touched;
  // The force loop's own, per list entry of the share's rows (from list.begin(begin)): the square
  // of the distance (m^2) within which its pair interacts (the radii and the pair's range), as
  // taken for that list build and share.
  std::vector<double> pair_reach2_m2;
  int reach_build = -1, reach_begin = -1, reach_end = -1;
  // The walls each of the share's particles may reach before the list's next build.
  WallCandidates wall_candidates;
  // The largest omega^2 = k / m_eff of the slopes this share's contacts (pairs and walls) are on
  // within the look-ahead: what the adaptive step resolves (step/time_step.hpp).
  double max_omega2 = 0;
  double max_speed2 = 0;  // the largest |v|^2 of this share's particles (m^2/s^2), at the step's start
};

using ForceKernel = void (*)(ForceContext&, ThreadShare&);

// What stepping each of the first `owned` particles (all by default) costs, in units of a wall's
// or the integration's work: 1, plus 1 per list entry and 1 more per entry that touches (the
// contact law). What the threads' shares and the ranks' rebalanced columns are cut by.
std::vector<double> step_costs(const Particles& p, const NeighbourList& list, int owned = -1);

// Splits the particles into `threads` contiguous shares of about equal work (step_costs). The
// bottom of a bed under a plate has more contacts per element than its top, so equal counts would
// leave one thread waiting at every step. Depends on the state only, not on timings: a run is the
// same for the same thread count. Clears the spill buffers and sets each share's shared_end.
// The shares cover the first `owned` particles (all by default): on a rank of a run on several, its
// own elements, with its ghosts after them as partners only. A pair with a ghost puts the ghost's
// share in a spill buffer that no share gathers: the ghost's owner sums its forces.
void split_by_cost(const Particles& p, const NeighbourList& list, int threads, std::vector<ThreadShare>& shares,
                   int owned = -1);

// Sizes a share's spill buffers for the partners its pairs reach; returns one past the highest.
int size_spills(ThreadShare& s, const NeighbourList& list);

// Adds the spills of the shares before `t` into share t's particles (call after a barrier; they
// reach only share t's band, [begin, shared_end)).
void gather_spills(Particles& p, std::vector<ThreadShare>& shares, int t);

// Only the bits of kForceKernelEffects matter (effects.hpp); throws for a set that is not runnable.
ForceKernel select_force_kernel(unsigned effects);

// What the particle-particle contacts look like now (history.csv, the guards).
struct ContactStats {
  long contacts = 0;                      // pairs with overlap > 0
  double max_overlap_over_shell = 0;      // max delta / (t_i + t_j): 1 where both shells are flat
  double max_core_interpenetration = 0;   // max (r_c,i + r_c,j - d) / min(r_c,i, r_c,j), 0 if none
  int core_i = -1, core_j = -1;           // the pair of that maximum (storage indices)
};

// Walks the neighbour list once: the contacts with overlap > 0 per particle (the output contract's
// `coordination`) and the deepest overlaps.
ContactStats contact_stats(const Particles& p, const NeighbourList& list, std::vector<int>& coordination);

// One element pair in contact (their shells overlap) and what its shells store: for analyses of a
// bed's structure between samples, outside the step (the Python module's Simulation.contacts()).
struct TouchingPair {
  int i = 0, j = 0;             // storage indices, i < j in the list's order
  double overlap_m = 0;         // R_i + R_j - |x_i - x_j| > 0
  double elastic_energy_J = 0;  // the integral of the HCSS normal force over the overlap (hcss_energy)
  int flat_shells = 0;          // of the pair's two shells, how many are pressed flat (HcssPair's slopes)
};
std::vector<TouchingPair> touching_pairs(const Particles& p, const NeighbourList& list, const ContactTable& table);

}  // namespace gsdem
