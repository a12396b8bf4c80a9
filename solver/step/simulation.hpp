// A run: the resolved scene, the particle state, and the time loop through the scene's phases.
// The loop knows the phases and the plate, not which physics exist: the force kernel was chosen
// for the scene's effects when the run was set up. Output goes through an observer, outside the
// hot loop, at the scene's cadences.
#pragma once
#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "contact/contact_table.hpp"
#include "step/forces.hpp"
#include "step/guards.hpp"
#include "step/integrator.hpp"
#include "step/neighbours.hpp"
#include "step/phases.hpp"
#include "step/rank_exchange.hpp"
#include "step/time_step.hpp"
#include "step/particles.hpp"
#include "step/state_archive.hpp"
#include "scene/scene.hpp"
#include "step/walls.hpp"

namespace gsdem {

struct Sample {
  double time_s = 0;
  long step = 0;
  PhaseType phase = PhaseType::kFill;
  double plate_z_m = 0;  // plate height, or the bed height before the squeeze
  double plate_speed_m_per_s = 0;  // the plate's (the rammer's) vertical velocity, negative down; 0 without it
  double rammed_height_m = 0;      // in a ram: the bed's height after its last drop so far (0 before the first)
  double plate_pressure_Pa = 0, side_pressure_Pa = 0, bottom_pressure_Pa = 0;
  double void_fraction = 0;
  double kinetic_energy_J = 0;
  long contacts = 0;
  double mean_coordination = 0;
  double max_overlap_over_shell = 0;     // deepest pair overlap over its two shells (1: cores touch)
  double max_core_interpenetration = 0;  // deepest core overlap over the smaller core radius
  double max_core_in_wall = 0;           // deepest core inside a wall, over its core radius
  double max_speed_m_per_s = 0;
  double dt_s = 0;  // the time step the contacts call for now (fixed, or adaptive: time_step.hpp)
};

// The sample's quantities by name, in history.csv's order (after time_s and phase): the one list
// history.csv's columns, run.json's final block and the VTP field data are made from.
std::vector<std::pair<const char*, double>> sample_quantities(const Sample& s);

class Simulation;

// What watches a run: output writers, the progress line, in-situ processing (Catalyst).
// The hooks run between steps, outside the force loop. An exception from a hook stops the run.
class RunObserver {
 public:
  virtual ~RunObserver() = default;
  virtual void on_step(const Simulation&, PhaseType) {}          // after every step (keep it cheap)
  virtual void on_sample(const Simulation&, const Sample&) {}    // every history_every_s
  virtual void on_snapshot(const Simulation&, const Sample&) {}  // every output every_s
  virtual void on_phase_end(const Simulation&, const Sample&) {}
  // At the end of a step that does not end its phase, once its samples and snapshots are out: a
  // point the run can be saved at and continued from (Simulation::save_state, checkpoints).
  virtual void on_resumable(const Simulation&) {}
};

// Several observers as one, called in the order added.
class ObserverList : public RunObserver {
 public:
  void add(RunObserver& o) { list_.push_back(&o); }
  void on_step(const Simulation& s, PhaseType p) override {
    for (auto* o : list_) o->on_step(s, p);
  }
  void on_sample(const Simulation& s, const Sample& x) override {
    for (auto* o : list_) o->on_sample(s, x);
  }
  void on_snapshot(const Simulation& s, const Sample& x) override {
    for (auto* o : list_) o->on_snapshot(s, x);
  }
  void on_phase_end(const Simulation& s, const Sample& x) override {
    for (auto* o : list_) o->on_phase_end(s, x);
  }
  void on_resumable(const Simulation& s) override {
    for (auto* o : list_) o->on_resumable(s);
  }

 private:
  std::vector<RunObserver*> list_;
};

struct PhaseSummary {
  PhaseType type;
  double start_s, end_s;
  std::string ended_by;  // e.g. "target pressure", "settled", "max_time_s"
  long steps = 0;
  double wall_s = 0;     // wall-clock time of the phase, for per-phase throughput (bench/)
  PhaseRecord record;    // what the phase recorded of itself (a ram: the bed's height after each drop)
  template <class Archive>
  void archive(Archive& a) {
    a(type, start_s, end_s, ended_by, steps, wall_s, record);
  }
};

// Where the run loop is, between two steps: what a restored run continues from.
struct RunPosition {
  std::uint64_t phase = 0;     // the scene's phase being run (phases.size(): the run is done)
  bool phase_started = false;  // its start (the plate lowered, its speed set) is done
  double phase_start_s = 0;
  long phase_start_step = 0;
  double phase_wall_before_s = 0;            // the phase's wall-clock time in earlier processes
  double peak_energy_per_element_J = 0;      // the fill's: settled once below the threshold again
  double next_sample_s = 0, next_snapshot_s = 0;  // absolute multiples of the cadences
};

// The scene's elements where the run starts: placed by hand (insertion.particles) or at random
// (insertion.hpp). A packing read from a file (insertion.from) is the input stage's:
// start_packing (input/snapshot_reader.hpp) reads it; here such a scene is a std::logic_error.
Particles initial_packing(const Scene& scene);

class Simulation {
 public:
  // Starts from initial_packing(scene).
  explicit Simulation(const Scene& scene);
  // Starts from the given particles instead (tests, insertion.from's packing).
  Simulation(const Scene& scene, Particles particles);
  // Continues from a saved state (save_state) of the same scene: every step after it is the one the
  // saved run would have taken, bit for bit, with the same thread count.
  Simulation(const Scene& scene, StateReader& saved);
  // One rank of a run on several continued from its own saved state (the same ranks and columns).
  Simulation(const Scene& scene, StateReader& saved, RankExchange& ranks);
  // One rank of a run on several: of the whole packing (the same on every rank), the elements its
  // column owns, stepped with ghosts of the others' (step/rank_exchange.hpp). Every rank takes the
  // same steps (the step, the plate and the loads are agreed over the ranks), each for its own.
  Simulation(const Scene& scene, Particles whole, RankExchange& ranks);

  // A run continued on another rank count, or in one process, from the saved states of the ranks
  // (or the one process) that wrote it, each restored alone (Simulation(scene, saved, SavedColumn:
  // parallel/column_exchange.hpp), or Simulation(scene, saved)). The run's clock, plate and phases
  // are pieces[0]'s (every piece holds the same); its elements are the own elements of
  // pieces[first_taken..] with their springs with the walls and with each other (by element ids).
  // On a rank of several (`ranks`) they then go to their columns' ranks. The run goes on equal to
  // the uninterrupted one to round-off: its neighbour list is built anew, its forces summed in
  // another order.
  static std::unique_ptr<Simulation> from_pieces(std::vector<Simulation> pieces, std::size_t first_taken,
                                                 RankExchange* ranks);

  void run(RunObserver& observer);  // begin, then resume
  // The start of a run: its first sample and snapshot (step 0), and the cadences set.
  void begin(RunObserver& observer);
  // The rest of the run from where it is (a restored run: its next step); run() starts with it.
  // An observer's exception from on_resumable leaves it where resume can go on again (a paused
  // run: the Python module's advance).
  void resume(RunObserver& observer);
  // The rest of the current phase only; false once every phase has run.
  bool resume_phase(RunObserver& observer);
  void save_state(StateWriter& out) const;
  const RunPosition& position() const { return position_; }
  // The threads a step of this run is split among (fewer than OpenMP's for small runs).
  int step_threads() const;
  void step();  // one time step at the current plate motion

  const Scene& scene() const { return scene_; }
  const Particles& particles() const { return particles_; }
  Particles& particles() { return particles_; }
  // The elements this process steps: particles()' first owned() (all of them on one process; on a
  // rank of several, the ghosts follow them).
  int owned() const { return own_elements(particles_, ranks_); }
  // The other ranks of a run on several (their exchanges' cost: RankExchange); none on one process.
  const RankExchange* rank_exchange() const { return ranks_; }
  // The run's elements, on every rank (the same throughout a run: an element that leaves the flask
  // stops it).
  long element_count() const { return element_count_; }
  const NeighbourList& neighbours() const { return neighbours_; }
  const ContactTable& contact_table() const { return table_; }
  const Plate& plate() const { return plate_; }
  const WallTable& walls() const { return walls_; }
  // The patterns as walls, where they are now (the scene's patterns, in its order).
  const std::vector<MeshWall>& meshes() const { return meshes_; }
  int mesh_triangles_held() const;  // of all patterns, what this process holds (a rank: its share)
  double pattern_volume_m3() const;  // of the patterns in the flask now (a carried one: with the plate)
  // The last step's loads on the patterns' triangles, numbered across the meshes
  // (MeshWall::first_triangle): the normal load (N) and the elements touching each. On a rank of
  // several, the whole bed's: a sum over the ranks, which every rank calls at the same point.
  void triangle_loads(std::vector<double>& load_N, std::vector<int>& contacts) const;
  // On each wall of the table (WallTable's order) the last step's load (N, along its normal) and
  // the elements touching it; the whole bed's, as triangle_loads.
  void analytic_wall_loads(std::array<double, kMaxAnalyticWalls>& load_N, std::array<int, kMaxAnalyticWalls>& contacts) const;
  // The last step's force on each pattern (N, what the elements push on it): this process's
  // elements' (the step sums the ranks' into loads()).
  std::vector<Eigen::Vector3d> mesh_forces_N() const;
  Plate& plate() { return plate_; }
  const WallLoads& loads() const { return loads_; }
  const TimeStepInfo& time_step() const { return dt_; }
  double dt_s() const { return dt_now_s_; }  // the next step's (adaptive: from the last step's contacts)
  double time_s() const { return time_s_; }
  long steps() const { return steps_; }
  const std::vector<PhaseSummary>& phases_done() const { return phases_done_; }
  bool target_reached() const { return target_reached_; }
  // Particle-particle contacts with overlap > 0, per particle (for `coordination`).
  const std::vector<int>& coordination() const;

  // The sample of the current state. Counting the contacts is the one part that walks the
  // neighbour list; with_contacts = false leaves the contact quantities at 0 (Catalyst's field data
  // does not carry them).
  Sample sample(PhaseType phase, bool with_contacts = true) const;
  // What the guards noticed and let the run go on with (guards.on_core_interpenetration: warn).
  const std::vector<std::string>& warnings() const { return warnings_; }
  // Wall-clock time spent in the guards so far (check_state at the neighbour builds, the core
  // guard at the samples): what they cost, for bench/guards_cost.sh.
  double guards_wall_s() const { return guards_wall_s_; }

 private:
  void advance(bool integrate);  // one step's forces (and integration), in one parallel region
  // This process's elements' loads on the walls (analytic_wall_loads sums them over the ranks).
  void own_wall_loads(std::array<double, kMaxAnalyticWalls>& load_N, std::array<int, kMaxAnalyticWalls>& contacts) const;
  double plate_pressure_Pa() const;  // the instantaneous plate pressure, 0 without the plate
  void sort_in_space();  // re-order the particles by cell, before each neighbour list build
  void place_walls();    // the plate's wall and the patterns where the plate and the clock say
  void list_mesh_candidates();  // again after a list build, or once a pattern has moved a quarter of the skin
  // On a rank of several, each pattern cut to the triangles its own elements can meet (near its
  // column), with a margin for the pattern's travel in x and y: again once it has travelled that
  // far, or the columns have moved (the candidates are listed anew after it).
  void cut_meshes();
  // Pattern k's wall made anew of the triangles over within_xy (its frame), where it is now.
  void hold_mesh(std::size_t k, const Eigen::AlignedBox2d& within_xy);
  // The members the scene decides; with `start`, also the first neighbour list and forces (a
  // restore reads them instead).
  Simulation(const Scene& scene, Particles particles, bool start, RankExchange* ranks = nullptr);
  // Re-sorts the particles and builds the neighbour list anew; on a rank of several, first the
  // elements that left the column go (with `migrate`), and the ghosts are made again.
  void rebuild_neighbours(bool migrate);
  // The same with the contacts' springs by element ids given (springs_by_id, sorted).
  void rebuild_neighbours(std::vector<PairSpring> springs, bool migrate);
  // The smallest step's travel limit and the element count, of every rank's elements.
  void agree_on_elements();
  void restore(StateReader& saved);  // the state save_state wrote
  // What in a state just read would make the step run off its arrays (a state whose checksum holds
  // but that no run wrote), or empty.
  std::string restored_problem(const std::vector<std::array<int, 3>>& shares) const;
  void run_phase(const Phase& ph, RunObserver& obs);
  // The state's fields, saved and restored by the one list (step/state_archive.hpp); the run
  // position is apart (its wall-clock time is brought up to date when saved).
  template <class Self, class Archive>
  static void archive_state(Self& self, Archive& a);
  void check_contacts(const Sample& s);  // the core interpenetration guard, at each history sample
  // check_state (step/guards.hpp) of the elements now; on a rank of several, of all the ranks'
  // elements: what one rank finds stops every rank, with its message.
  void check_state_everywhere() const;

  Scene scene_;
  RankExchange* ranks_ = nullptr;  // the other ranks of a run on several; none on one process
  long element_count_ = 0;
  Particles particles_;
  ContactTable table_;
  TimeStepInfo dt_;
  double dt_now_s_;
  double dt_previous_s_ = 0;  // the last step's (symplectic Euler's kick spans half of it)
  NeighbourList neighbours_;
  ForceKernel kernel_;
  Integrator integrator_;
  WallTable walls_;  // the flask's and the plate's (the plate's wall follows plate_ at each step)
  std::vector<MeshWall> meshes_;
  std::vector<double> mesh_history_;  // the mesh contacts' springs (mesh_wall.hpp), with friction
  // Each element's candidate triangles of each mesh, and the list build they were made at.
  std::vector<MeshCandidates> mesh_candidates_;
  int mesh_candidates_build_ = -1;
  int mesh_triangles_ = 0;
  double mesh_reach_m_ = 0;  // the patterns' grids' reach: the largest radius, force range and the skin
  // Each pattern's cut on a rank of several: near which column and at which offset (m).
  struct MeshCut {
    Eigen::AlignedBox2d column_xy_m;
    Eigen::Vector2d offset_xy_m;
  };
  std::vector<MeshCut> mesh_cuts_;
  Plate plate_;
  WallLoads loads_;
  std::vector<double> wall_history_;
  std::vector<ThreadShare> shares_;
  int shares_build_ = -1;  // the neighbour list build the shares were split for
  bool moved_beyond_skin_ = false;
  std::array<double, 3> list_shift_m_{0, 0, 0};  // m, the bed's common displacement since the list's build
  // The shift the last test measured from (every element is within half the skin of its build
  // position plus it): the walls' candidates rely on it. Not known in a run read back from a
  // checkpoint until its next list build.
  std::optional<std::array<double, 3>> tested_shift_m_ = std::array<double, 3>{0, 0, 0};
  double max_travel_m_ = 0;  // per step, before the speed guard stops the run (guards.hpp)
  double time_s_ = 0;
  long steps_ = 0;
  bool target_reached_ = false;
  // The plate pressure low-pass filtered with the phase's pressure_filter_s (Pa): what ends a
  // squeeze and what the hold's servo holds.
  double plate_pressure_filtered_Pa_ = 0;
  PhaseRecord phase_record_;  // the current phase's
  std::vector<PhaseSummary> phases_done_;
  RunPosition position_;
  std::chrono::steady_clock::time_point phase_clock_;  // when this process started the phase
  mutable std::vector<int> coordination_;
  mutable long coordination_step_ = -1;  // the step coordination_ was counted at
  mutable ContactStats contact_stats_;  // of the last sample with contacts
  mutable WallCoreDepth wall_core_;     // of the same sample
  std::vector<std::string> warnings_;
  double guards_wall_s_ = 0;
};

}  // namespace gsdem
