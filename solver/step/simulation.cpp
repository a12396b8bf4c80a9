#include "step/simulation.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <optional>
#include <stdexcept>

#include <omp.h>

#include "step/diagnostics.hpp"
#include "scene/effects.hpp"
#include "step/guards.hpp"
#include "step/insertion.hpp"
#include "step/phases.hpp"
#include "step/spatial_sort.hpp"

namespace gsdem {

namespace {
// Loads and contact counts, element by element, summed over the ranks in one exchange.
template <class Loads, class Counts>
void sum_over_ranks(const RankExchange& ranks, Loads& load_N, Counts& contacts) {
  std::vector<double> both(load_N.begin(), load_N.end());
  both.insert(both.end(), contacts.begin(), contacts.end());
  ranks.sum(both);
  std::copy(both.begin(), both.begin() + load_N.size(), load_N.begin());
  for (std::size_t k = 0; k < contacts.size(); ++k) contacts[k] = static_cast<int>(both[load_N.size() + k]);
}
}  // namespace

Particles initial_packing(const Scene& scene) {
  if (!scene.start_from.empty())
    throw std::logic_error("scene '" + scene.source + "' starts from the packing in " + scene.start_from +
                           ": read it with start_packing (input/snapshot_reader.hpp)");
  Particles p;
  if (scene.placed.empty()) {
    insert_random(p, scene.classes, scene.material.density_kg_per_m3, scene.flask, scene.insertion_height_m, scene.seed,
                  insertion_floor_m(scene));
  }
  for (const PlacedElement& e : scene.placed) {
    const ElementClass& c = scene.classes[e.element_class];
    p.add(static_cast<std::int64_t>(p.size()), e.element_class, c.diameter_m / 2, c.core_diameter_m / 2,
          element_mass_kg(c, scene.material.density_kg_per_m3), Eigen::Vector3d(e.position_m));
    p.v(p.size() - 1) = Eigen::Vector3d(e.velocity_m_per_s);
  }
  return p;
}

Simulation::Simulation(const Scene& scene) : Simulation(scene, initial_packing(scene)) {}

Simulation::Simulation(const Scene& scene, Particles particles) : Simulation(scene, std::move(particles), true) {}

Simulation::Simulation(const Scene& scene, Particles whole, RankExchange& ranks)
    : Simulation(scene, std::move(whole), true, &ranks) {}

Simulation::Simulation(const Scene& scene, Particles particles, bool start, RankExchange* ranks)
    : scene_(scene),
      ranks_(ranks),
      particles_(std::move(particles)),
      table_(build_contact_table(scene.classes, scene.material, scene.wall_material, scene.effects)),
      dt_(resolve_time_step(scene, table_)),
      dt_now_s_(dt_.dt_s),
      neighbours_(scene.skin_m, table_.max_range_m(), contact_history_doubles(scene.effects)),
      kernel_(select_force_kernel(scene.effects)),
      integrator_(scene.scheme, Eigen::Vector3d(0, 0, (scene.effects & kGravity) ? -scene.gravity_m_per_s2 : 0.0)),
      walls_(flask_walls(scene.flask)) {
  mesh_reach_m_ = pattern_grid_reach_m(scene, table_);
  for (const Pattern& pattern : scene.patterns) {
    // On a rank of several, none of it until the rank's column is known (cut_meshes).
    meshes_.emplace_back(pattern.mesh, mesh_reach_m_, ranks_ ? Eigen::AlignedBox2d() : MeshWall::kWholePlane);
    meshes_.back().first_triangle = mesh_triangles_;
    mesh_triangles_ += static_cast<int>(pattern.mesh.triangles.size());
  }
  if (!start) return;
  // Of the whole packing (the same on every rank): the same limit, and so the same steps, and the
  // same verdict on it everywhere. A start packing read from a file is checked like the state of a
  // running step; its speeds against the shortest step the run may take (the adaptive one
  // shortens for fast elements: the first step's is known only once the forces are).
  max_travel_m_ = max_travel_per_step_m(particles_, scene.guards);
  check_state(particles_, scene_.flask, plate_, 0, 0.0, shortest_dt_s(dt_), max_travel_m_);
  element_count_ = static_cast<long>(particles_.size());
  if (ranks_) ranks_->keep_own(particles_);
  wall_history_.assign(contact_history_doubles(scene.effects) * walls_.size() * particles_.size(), 0.0);
  if (contact_history_doubles(scene.effects) && !meshes_.empty())
    mesh_history_.assign(kMeshSlots * kMeshSlotDoubles * particles_.size(), 0.0);
  rebuild_neighbours(false);
  // Forces at t = 0, which velocity Verlet's first half kick uses (and the first adaptive step).
  advance(false);
  dt_previous_s_ = dt_now_s_;  // the first step's kick spans that step alone
}

// Each field that a step reads and a later step depends on. Not saved: what the scene and the
// elements decide (the contact table, the kernel, the step's bounds, the speed limit) and scratch (the spill buffers, the caches of
// the last sample). The thread shares' bounds are: they were split by the contacts at the last
// list build, and the shares fix the order of the force sums.
template <class Self, class Archive>
void Simulation::archive_state(Self& self, Archive& a) {
  a(self.particles_, self.neighbours_, self.wall_history_, self.mesh_history_, self.dt_now_s_, self.dt_previous_s_, self.plate_,
    self.loads_, self.moved_beyond_skin_, self.time_s_, self.steps_, self.target_reached_,
    self.plate_pressure_filtered_Pa_, self.phase_record_, self.phases_done_, self.warnings_, self.guards_wall_s_,
    self.list_shift_m_);
}

void Simulation::save_state(StateWriter& out) const {
  archive_state(*this, out);
  std::vector<std::array<int, 3>> shares;
  for (const ThreadShare& s : shares_) shares.push_back({s.begin, s.end, s.shared_end});
  RunPosition position = position_;
  if (position.phase_started)
    position.phase_wall_before_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - phase_clock_).count();
  out(shares, position);
  if (ranks_) ranks_->save_state(out);
}

Simulation::Simulation(const Scene& scene, StateReader& saved) : Simulation(scene, Particles{}, false) { restore(saved); }

Simulation::Simulation(const Scene& scene, StateReader& saved, RankExchange& ranks)
    : Simulation(scene, Particles{}, false, &ranks) {
  restore(saved);
}

void Simulation::restore(StateReader& saved) {
  archive_state(*this, saved);
  tested_shift_m_.reset();
  std::vector<std::array<int, 3>> shares;
  saved(shares, position_);
  if (ranks_) ranks_->restore_state(saved);
  std::string problem = restored_problem(shares);
  if (ranks_) problem = ranks_->first_message(problem);  // every rank stops, with the first rank's word
  if (!problem.empty()) throw StateReadError("the saved state holds " + problem);
  agree_on_elements();
  phase_clock_ = std::chrono::steady_clock::now();
  mesh_candidates_build_ = -1;  // listed again from the restored list
  // Another thread count splits the step anew (advance): the run goes on, equal only to round-off.
  if (static_cast<int>(shares.size()) == step_threads()) {
    shares_.resize(shares.size());
    for (std::size_t t = 0; t < shares.size(); ++t) {
      ThreadShare& s = shares_[t];
      s.begin = shares[t][0];
      s.end = shares[t][1];
      s.shared_end = shares[t][2];
      size_spills(s, neighbours_);
    }
    shares_build_ = neighbours_.builds();
  }
}

void Simulation::agree_on_elements() {
  // Of the elements just read; on a rank of several, of all the ranks' (the same everywhere, as at
  // the start).
  max_travel_m_ = max_travel_per_step_m(particles_, scene_.guards);
  element_count_ = owned();
  if (ranks_) {
    std::vector<double> least{-max_travel_m_};
    ranks_->max(least);  // the largest -travel: the smallest travel
    max_travel_m_ = -least[0];
    std::vector<double> count{static_cast<double>(element_count_)};
    ranks_->sum(count);
    element_count_ = std::lround(count[0]);
  }
}

std::unique_ptr<Simulation> Simulation::from_pieces(std::vector<Simulation> pieces, std::size_t first_taken,
                                                    RankExchange* ranks) {
  if (pieces.empty()) throw std::logic_error("Simulation::from_pieces: no piece");
  Particles elements;
  std::vector<double> wall_history, mesh_history, rows;
  std::vector<PairSpring> springs;
  for (std::size_t k = first_taken; k < pieces.size(); ++k) {
    Simulation& piece = pieces[k];
    const std::vector<PairSpring> kept = piece.neighbours_.springs_by_id(piece.particles_);
    springs.insert(springs.end(), kept.begin(), kept.end());
    rows.clear();
    for (int i = 0; i < piece.owned(); ++i) piece.particles_.append_row(i, rows);
    for (std::size_t at = 0; at < rows.size();) at = elements.add_row(rows, at);
    // The springs with the walls and patterns are the own elements' only, in their order.
    wall_history.insert(wall_history.end(), piece.wall_history_.begin(), piece.wall_history_.end());
    mesh_history.insert(mesh_history.end(), piece.mesh_history_.begin(), piece.mesh_history_.end());
  }
  // A contact across a face of the old columns was kept on both sides: the first piece's is taken.
  std::stable_sort(springs.begin(), springs.end());
  springs.erase(std::unique(springs.begin(), springs.end(), PairSpring::same_pair), springs.end());
  auto sim = std::make_unique<Simulation>(std::move(pieces.front()));
  sim->ranks_ = ranks;
  sim->particles_ = std::move(elements);
  sim->wall_history_ = std::move(wall_history);
  sim->mesh_history_ = std::move(mesh_history);
  sim->neighbours_ = NeighbourList(sim->scene_.skin_m, sim->table_.max_range_m(), contact_history_doubles(sim->scene_.effects));
  sim->shares_.clear();
  sim->shares_build_ = -1;
  sim->moved_beyond_skin_ = false;
  sim->coordination_step_ = -1;
  // The pieces held their old ranks' shares of the patterns: this rank cuts its own, one process
  // holds them whole.
  sim->mesh_cuts_.clear();
  if (!ranks)
    for (std::size_t k = 0; k < sim->meshes_.size(); ++k) sim->hold_mesh(k, MeshWall::kWholePlane);
  sim->agree_on_elements();
  sim->rebuild_neighbours(std::move(springs), true);
  sim->phase_clock_ = std::chrono::steady_clock::now();
  return sim;
}

std::string Simulation::restored_problem(const std::vector<std::array<int, 3>>& shares) const {
  const long n = static_cast<long>(particles_.size()), own = owned();
  if (!particles_.shaped()) return "elements' arrays of different lengths";
  for (long i = 0; i < n; ++i)
    if (particles_.cls[i] < 0 || particles_.cls[i] >= static_cast<int>(scene_.classes.size()))
      return "element id " + std::to_string(particles_.id[i]) + " of class " + std::to_string(particles_.cls[i]) +
             ", a class this scene has not";
  if (const std::string list = neighbours_.restored_problem(particles_.size()); !list.empty()) return list;
  // The walls' and the patterns' springs are the own elements' (a rank's ghosts have none).
  const long wall_width = contact_history_doubles(scene_.effects) * walls_.size(), mesh_width = kMeshSlots * kMeshSlotDoubles;
  if ((!wall_history_.empty() && static_cast<long>(wall_history_.size()) != wall_width * own) ||
      (!mesh_history_.empty() && static_cast<long>(mesh_history_.size()) != mesh_width * own))
    return "wall or pattern springs of another element count than its " + std::to_string(own);
  for (const auto& [begin, end, shared_end] : shares)
    if (begin < 0 || begin > end || end > own || shared_end < begin || shared_end > own)
      return "a thread's share of elements " + std::to_string(begin) + ".." + std::to_string(end) + " of " +
             std::to_string(own);
  if (position_.phase > scene_.phases.size()) return "phase " + std::to_string(position_.phase) + " of a scene of " +
                                                     std::to_string(scene_.phases.size());
  return "";
}

void Simulation::check_state_everywhere() const {
  if (!ranks_) return check_state(particles_, scene_.flask, plate_, steps_, time_s_, dt_now_s_, max_travel_m_);
  // The ghosts are checked too: copies of their owners, they fail where their owners do.
  std::string found;
  try {
    check_state(particles_, scene_.flask, plate_, steps_, time_s_, dt_now_s_, max_travel_m_);
  } catch (const StateError& e) {
    found = e.what();
  }
  found = ranks_->first_message(found);
  if (!found.empty()) throw StateError(found);
}

int Simulation::step_threads() const {
  // A thread's share must be worth the per-step meeting: at least kMinShare particles each.
  constexpr int kMinShare = 128;
  return std::max(1, std::min(omp_get_max_threads(), owned() / kMinShare));
}

void Simulation::step() {
  if (moved_beyond_skin_) {
    const auto t0 = std::chrono::steady_clock::now();
    check_state_everywhere();
    guards_wall_s_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    rebuild_neighbours(true);
  }
  const double dt = dt_now_s_;
  if (plate_.present) plate_.z_m += plate_.vz_m_per_s * dt;
  advance(true);  // sets the next step's dt_now_s_
  dt_previous_s_ = dt;
  time_s_ += dt;
  ++steps_;
}

void Simulation::advance(bool integrate) {
  const int n = owned();
  const int threads = step_threads();
  // Re-split after each neighbour list build (the particles were re-sorted and the work moved).
  if (static_cast<int>(shares_.size()) != threads || shares_.back().end != n || shares_build_ != neighbours_.builds()) {
    split_by_cost(particles_, neighbours_, threads, shares_, n);
    shares_build_ = neighbours_.builds();
  }
  for (ThreadShare& s : shares_)
    if (static_cast<int>(s.triangle_load_N.size()) != mesh_triangles_) {
      s.triangle_load_N.assign(mesh_triangles_, 0.0);
      s.triangle_contacts.assign(mesh_triangles_, 0);
      s.touched.clear();
    }
  const double dt = dt_now_s_, previous_dt = dt_previous_s_;
  // Looking ahead by the longest step: the next one may be longer than this one.
  place_walls();
  if (!meshes_.empty()) list_mesh_candidates();
  // Velocity Verlet moves the elements after the list's test: the walls' candidates cannot rely on it.
  const std::array<double, 3>* tested_shift =
      tested_shift_m_ && !integrator_.moves_before_forces() ? &*tested_shift_m_ : nullptr;
  ForceContext ctx{particles_, neighbours_, table_, walls_, scene_.material, wall_history_, meshes_, mesh_history_,
                   mesh_candidates_, dt, kLookAheadSteps * dt_.max_dt_s, tested_shift};
  std::vector<Displacements> moved(threads);
  // A rank's ghosts move as their owners do: refreshed once the owners have moved, after the
  // step's integration (velocity Verlet moves them before the forces, in the parallel region: its
  // main thread calls MPI there), so the forces and the samples see them where they are.
  const bool refresh_in_region = ranks_ && integrate && integrator_.moves_before_forces();
  // The whole step in one parallel region: each thread integrates and computes its own share;
  // the only synchronisation is the barrier before the spills are gathered (and, for velocity
  // Verlet, one after the drift). The particles no other thread touches are integrated before
  // that barrier, so a thread with the lighter share does its work there instead of waiting;
  // after it, each thread gathers and integrates the next share's band.
  auto step_share = [&](int t) {
    ThreadShare& share = shares_[t];
    if (integrate) integrator_.before_forces(particles_, dt, share.begin, share.end);
    if (integrate && integrator_.moves_before_forces()) {
#pragma omp barrier
    }
    if (refresh_in_region) {
#pragma omp master
      ranks_->refresh_ghosts(particles_);
#pragma omp barrier
    }
    kernel_(ctx, share);
    if (integrate) integrator_.after_forces(particles_, dt, previous_dt, share.shared_end, share.end);
#pragma omp barrier
    // The band of the next share (the particles this share's pairs reach) is finished by this
    // thread: the spills it adds are its own, still in this core's cache, and the next thread,
    // which would otherwise gather them from here, is free. (The first share has no band.)
    if (t + 1 < threads) {
      const ThreadShare& next = shares_[t + 1];
      gather_spills(particles_, shares_, t + 1);
      if (integrate) {
        integrator_.after_forces(particles_, dt, previous_dt, next.begin, next.shared_end);
        neighbours_.needs_rebuild(particles_, next.begin, next.shared_end, list_shift_m_, moved[t]);
      }
    }
    if (integrate) neighbours_.needs_rebuild(particles_, share.shared_end, share.end, list_shift_m_, moved[t]);
  };
  // One thread steps outside a parallel region (its barriers are then no-ops): with GCC's libgomp
  // the region's start and each barrier cost a system call, even for one thread; squeeze-942 on
  // one thread took 0.93 of the time without them (docs/performance.md).
  if (threads == 1) {
    step_share(0);
  } else {
#pragma omp parallel num_threads(threads)
    step_share(omp_get_thread_num());
  }
  if (ranks_ && integrate && !refresh_in_region) ranks_->refresh_ghosts(particles_);
  double max_omega2 = 0, max_speed2 = 0;  // maxima: the same for every thread count
  for (const ThreadShare& s : shares_) {
    max_omega2 = std::max(max_omega2, s.max_omega2);
    max_speed2 = std::max(max_speed2, s.max_speed2);
  }
  std::array<double, kMaxAnalyticWalls> wall_N;
  std::array<int, kMaxAnalyticWalls> touching;
  own_wall_loads(wall_N, touching);
  std::vector<Eigen::Vector3d> mesh_N = mesh_forces_N();
  Displacements moved_all;
  for (const Displacements& m : moved) moved_all.merge(m);
  bool moved_any = moved_all.beyond_skin;
  if (ranks_) {
    // One maximum and one sum over the ranks: every rank takes the same step with the same loads.
    // The displacements' box too: the list's common shift must be the same on every rank.
    const std::array<double, 3>& lo = moved_all.lo;
    const std::array<double, 3>& hi = moved_all.hi;
    std::vector<double> peaks{max_omega2, max_speed2, moved_any ? 1.0 : 0.0, hi[0], hi[1], hi[2], -lo[0], -lo[1], -lo[2]};
    ranks_->max(peaks);
    max_omega2 = peaks[0];
    max_speed2 = peaks[1];
    moved_any = peaks[2] > 0;
    for (int a = 0; a < 3; ++a) {
      moved_all.hi[a] = peaks[3 + a];
      moved_all.lo[a] = -peaks[6 + a];
    }
    std::vector<double> sums(wall_N.begin(), wall_N.begin() + walls_.size());
    for (const Eigen::Vector3d& f : mesh_N) sums.insert(sums.end(), f.data(), f.data() + 3);
    ranks_->sum(sums);
    std::copy(sums.begin(), sums.begin() + walls_.size(), wall_N.begin());
    for (std::size_t m = 0; m < mesh_N.size(); ++m) mesh_N[m] = Eigen::Vector3d(&sums[walls_.size() + 3 * m]);
  }
  loads_ = WallLoads{};
  for (int w = 0; w < walls_.size(); ++w) loads_.add(walls_.walls[w].role, wall_N[w]);
  // A pattern the plate carries loads the plate: its servo and pressure see it.
  for (std::size_t m = 0; m < meshes_.size(); ++m)
    if (scene_.patterns[m].motion == Pattern::Motion::kWithPlate && meshes_[m].present) loads_.plate_N += mesh_N[m].z();
  dt_now_s_ = next_dt_s(dt_, max_omega2, std::sqrt(max_speed2), max_travel_m_);
  moved_beyond_skin_ = moved_any;
  // The next step's test from the middle of where the particles have gone (any common shift is
  // rigorous for the pairs). Not with a pattern, whose candidate triangles are listed around where
  // each element was at the build (list_mesh_candidates).
  if (integrate) {
    tested_shift_m_ = list_shift_m_;
    if (meshes_.empty()) list_shift_m_ = moved_all.middle();
  }
}

void Simulation::rebuild_neighbours(bool migrate) {
  list_shift_m_ = {0, 0, 0};
  tested_shift_m_ = list_shift_m_;
  if (!ranks_) {
    sort_in_space();
    neighbours_.build(particles_);
    return;
  }
  // The springs by element ids: the elements are not where the list had them after a migration.
  rebuild_neighbours(neighbours_.springs_by_id(particles_), migrate);
}

void Simulation::rebuild_neighbours(std::vector<PairSpring> springs, bool migrate) {
  list_shift_m_ = {0, 0, 0};
  tested_shift_m_ = list_shift_m_;
  if (!ranks_) {
    sort_in_space();
    neighbours_.build(particles_, -1, springs);
    return;
  }
  // What the scene keeps per element travels with it (a rank without elements has empty arrays,
  // and still takes the others' rows whole).
  std::vector<PerElement> along;
  const int history = contact_history_doubles(scene_.effects);
  if (history) along.push_back({&wall_history_, history * walls_.size()});
  if (history && !meshes_.empty()) along.push_back({&mesh_history_, kMeshSlots * kMeshSlotDoubles});
  if (migrate) {
    ranks_->rebalance(particles_, [&] { return step_costs(particles_, neighbours_, owned()); }, steps_, time_s_);
    ranks_->migrate(particles_, along, springs);
  }
  sort_in_space();
  const int own = static_cast<int>(particles_.size());
  ranks_->add_ghosts(particles_);
  neighbours_.build(particles_, own, springs);
}

void Simulation::sort_in_space() {
  double r_max = 0;
  for (double r : particles_.radius) r_max = std::max(r_max, r);
  // Cells of half the largest pair reach: thinner layers of cells, so the band of particles that a
  // thread's slab shares with the one before it (ThreadShare::shared_end) is thinner too.
  const std::vector<int> old_of_new = spatial_order(particles_, (2 * r_max + scene_.skin_m) / 2);
  std::vector<int> new_of_old(old_of_new.size());
  for (std::size_t k = 0; k < old_of_new.size(); ++k) new_of_old[old_of_new[k]] = static_cast<int>(k);
  particles_.permute(old_of_new);
  if (!wall_history_.empty()) Particles::permute_sparse_rows(new_of_old, 3 * walls_.size(), wall_history_);
  if (!mesh_history_.empty()) Particles::permute_sparse_rows(new_of_old, kMeshSlots * kMeshSlotDoubles, mesh_history_);
  if (!ranks_) neighbours_.renumber(old_of_new);  // on a rank of several, the list is built by ids
}

void Simulation::list_mesh_candidates() {
  const double skin_m = neighbours_.skin_m();
  bool stale = mesh_candidates_build_ != neighbours_.builds() || mesh_candidates_.size() != meshes_.size();
  for (std::size_t k = 0; !stale && k < meshes_.size(); ++k)
    stale = (meshes_[k].offset_m - mesh_candidates_[k].offset_m).norm() >= skin_m / 4;
  if (!stale) return;
  cut_meshes();
  // Around each element's centre of the list's build, which it stays within half the skin of; with
  // the mesh a quarter of it from where it is now, a margin of the whole skin holds both.
  const int n = owned();
  mesh_candidates_.resize(meshes_.size());
  for (std::size_t k = 0; k < meshes_.size(); ++k) {
    MeshCandidates& c = mesh_candidates_[k];
    c.offset_m = meshes_[k].offset_m;
    c.start.assign(n + 1, 0);
    c.triangles.clear();
    for (int i = 0; i < n; ++i) {
      const Eigen::Map<const Eigen::Vector3d> built_at(neighbours_.built_at(i));
      meshes_[k].candidates(built_at, particles_.radius[i] + table_.wall[particles_.cls[i]].range_m, skin_m, c.triangles);
      c.start[i + 1] = static_cast<int>(c.triangles.size());
    }
  }
  mesh_candidates_build_ = neighbours_.builds();
}

void Simulation::cut_meshes() {
  if (!ranks_) return;
  const double skin_m = neighbours_.skin_m();
  const Eigen::AlignedBox2d column = ranks_->column_xy_m();
  mesh_cuts_.resize(meshes_.size(), {Eigen::AlignedBox2d(), Eigen::Vector2d::Zero()});
  for (std::size_t k = 0; k < meshes_.size(); ++k) {
    MeshCut& cut = mesh_cuts_[k];
    const Eigen::Vector2d offset = meshes_[k].offset_m.head<2>();
    // The candidates are listed at most a quarter of the skin of travel apart: a share with a
    // margin of the skin (pattern_share_xy_m) holds them until the pattern has gone that, less the
    // quarter (a sideways-moving pattern is cut again every few thousand steps, a pass over its
    // triangles each time).
    const bool same_column = cut.column_xy_m.min() == column.min() && cut.column_xy_m.max() == column.max();
    if (same_column && (offset - cut.offset_xy_m).norm() + skin_m / 4 < skin_m) continue;
    hold_mesh(k, pattern_share_xy_m(column, offset, skin_m, mesh_reach_m_));
    cut = {column, offset};
  }
}

void Simulation::hold_mesh(std::size_t k, const Eigen::AlignedBox2d& within_xy) {
  MeshWall& m = meshes_[k];
  MeshWall share(scene_.patterns[k].mesh, mesh_reach_m_, within_xy);
  share.offset_m = m.offset_m;
  share.velocity_m_per_s = m.velocity_m_per_s;
  share.present = m.present;
  share.first_triangle = m.first_triangle;
  m = std::move(share);
  mesh_candidates_build_ = -1;  // their numbers are of the triangles held before
}

void Simulation::place_walls() {
  walls_.follow(plate_);
  for (std::size_t k = 0; k < meshes_.size(); ++k) {
    MeshWall& m = meshes_[k];
    const Pattern& p = scene_.patterns[k];
    switch (p.motion) {
      case Pattern::Motion::kFixed: break;
      case Pattern::Motion::kWithPlate:
        m.present = plate_.present;
        m.offset_m = Eigen::Vector3d(0, 0, plate_.z_m);
        m.velocity_m_per_s = Eigen::Vector3d(0, 0, plate_.vz_m_per_s);
        break;
      case Pattern::Motion::kVelocity:
        m.offset_m = time_s_ * p.velocity_m_per_s;
        m.velocity_m_per_s = p.velocity_m_per_s;
        break;
    }
  }
}

int Simulation::mesh_triangles_held() const {
  int n = 0;
  for (const MeshWall& m : meshes_) n += static_cast<int>(m.triangles().size());
  return n;
}

double Simulation::pattern_volume_m3() const {
  double v = 0;
  for (std::size_t m = 0; m < meshes_.size(); ++m)
    if (meshes_[m].present) v += scene_.patterns[m].volume_m3;
  return v;
}

void Simulation::triangle_loads(std::vector<double>& load_N, std::vector<int>& contacts) const {
  load_N.assign(mesh_triangles_, 0.0);
  contacts.assign(mesh_triangles_, 0);
  // Each share's arrays are zero but where its elements touched (for output, not every step).
  for (const ThreadShare& s : shares_)
    for (int t = 0; t < mesh_triangles_; ++t) {
      load_N[t] += s.triangle_load_N[t];
      contacts[t] += s.triangle_contacts[t];
    }
  if (ranks_) sum_over_ranks(*ranks_, load_N, contacts);
}

std::vector<Eigen::Vector3d> Simulation::mesh_forces_N() const {
  std::vector<Eigen::Vector3d> f(meshes_.size(), Eigen::Vector3d::Zero());
  for (const ThreadShare& s : shares_)
    for (std::size_t m = 0; m < s.mesh_force_N.size(); ++m) f[m] += s.mesh_force_N[m];
  return f;
}

void Simulation::analytic_wall_loads(std::array<double, kMaxAnalyticWalls>& load_N,
                                     std::array<int, kMaxAnalyticWalls>& contacts) const {
  own_wall_loads(load_N, contacts);
  if (ranks_) sum_over_ranks(*ranks_, load_N, contacts);
}

void Simulation::own_wall_loads(std::array<double, kMaxAnalyticWalls>& load_N,
                                std::array<int, kMaxAnalyticWalls>& contacts) const {
  load_N.fill(0);
  contacts.fill(0);
  for (const ThreadShare& s : shares_)
    for (int w = 0; w < kMaxAnalyticWalls; ++w) {
      load_N[w] += s.wall_load_N[w];
      contacts[w] += s.wall_contacts[w];
    }
}

const std::vector<int>& Simulation::coordination() const {
  // A snapshot's sample has just counted them (contact_stats): the list is walked once per step.
  if (coordination_step_ != steps_) {
    contact_stats(particles_, neighbours_, coordination_);
    coordination_step_ = steps_;
  }
  return coordination_;
}

std::vector<std::pair<const char*, double>> sample_quantities(const Sample& s) {
  return {{"plate_z_m", s.plate_z_m},
          {"plate_pressure_Pa", s.plate_pressure_Pa},
          {"side_pressure_Pa", s.side_pressure_Pa},
          {"bottom_pressure_Pa", s.bottom_pressure_Pa},
          {"void_fraction", s.void_fraction},
          {"kinetic_energy_J", s.kinetic_energy_J},
          {"contacts", static_cast<double>(s.contacts)},
          {"mean_coordination", s.mean_coordination},
          {"max_overlap_over_shell", s.max_overlap_over_shell},
          {"max_core_interpenetration", s.max_core_interpenetration},
          {"max_speed_m_per_s", s.max_speed_m_per_s},
          {"max_core_in_wall", s.max_core_in_wall},
          {"dt_s", s.dt_s},
          {"plate_speed_m_per_s", s.plate_speed_m_per_s},
          {"rammed_height_m", s.rammed_height_m}};
}

Sample Simulation::sample(PhaseType phase, bool with_contacts) const {
  Sample s;
  s.time_s = time_s_;
  s.step = steps_;
  s.phase = phase;
  s.dt_s = dt_now_s_;
  // This process's own elements; on a rank of several, one sum and one maximum make the whole bed's.
  const int own = owned();
  double solid = solid_volume_m3(particles_, own), top = bed_top_m(particles_, own);
  double energy = kinetic_energy_J(particles_, own), speed2 = 0;
  for (std::size_t k = 0; k < 3 * static_cast<std::size_t>(own); k += 3)
    speed2 = std::max(speed2, particles_.vel[k] * particles_.vel[k] + particles_.vel[k + 1] * particles_.vel[k + 1] +
                                  particles_.vel[k + 2] * particles_.vel[k + 2]);
  double elements = own;
  long contacts = 0;
  if (with_contacts) {
    contact_stats_ = contact_stats(particles_, neighbours_, coordination_);
    coordination_step_ = steps_;
    contacts = contact_stats_.contacts;
    WallTable walls = walls_;  // as the plate is now (a phase's start may have moved it since the last step)
    walls.follow(plate_);
    wall_core_ = deepest_core_in_wall(particles_, walls, meshes_);
  }
  double max_overlap = contact_stats_.max_overlap_over_shell, max_core = contact_stats_.max_core_interpenetration;
  double core_in_wall = wall_core_.depth;
  if (ranks_) {
    // A pair across a column face is listed on both its ranks: the own elements' contacts, summed
    // over the ranks, count each pair twice.
    long ends = 0;
    if (with_contacts)
      for (int i = 0; i < own; ++i) ends += coordination_[i];
    std::vector<double> sums{solid, energy, elements, static_cast<double>(ends)};
    std::vector<double> peaks{top, speed2, max_overlap, max_core, core_in_wall};
    ranks_->sum(sums);
    ranks_->max(peaks);
    solid = sums[0], energy = sums[1], elements = sums[2], contacts = std::lround(sums[3]) / 2;
    top = peaks[0], speed2 = peaks[1], max_overlap = peaks[2], max_core = peaks[3], core_in_wall = peaks[4];
  }
  const double area = cross_section_m2(scene_.flask);
  const double height = plate_.present ? plate_.z_m : top;
  s.plate_z_m = height;
  s.plate_speed_m_per_s = plate_.present ? plate_.vz_m_per_s : 0.0;
  s.rammed_height_m = phase_record_.drop_heights_m.empty() ? 0.0 : phase_record_.drop_heights_m.back();
  s.plate_pressure_Pa = plate_pressure_Pa();
  s.side_pressure_Pa = loads_.side_N / (perimeter_m(scene_.flask) * height);
  s.bottom_pressure_Pa = loads_.bottom_N / area;
  s.void_fraction = void_fraction(solid, scene_.flask, height, pattern_volume_m3());
  s.kinetic_energy_J = energy;
  s.max_speed_m_per_s = std::sqrt(speed2);
  if (with_contacts) {
    s.contacts = contacts;
    s.mean_coordination = elements > 0 ? 2.0 * s.contacts / elements : 0.0;
    s.max_overlap_over_shell = max_overlap;
    s.max_core_interpenetration = max_core;
    s.max_core_in_wall = core_in_wall;
  }
  return s;
}

void Simulation::check_contacts(const Sample& s) {
  // Its data come with the sample (contact_stats, the walk that counts the contacts for
  // history.csv): the guard itself is this comparison. On a rank of several the sample's maxima
  // are the whole bed's, so every rank sees them exceed the limit; the rank whose own contact is
  // the deepest names the elements (Simulation::sample's one maximum: no other exchange unless
  // the guard fires).
  const GuardLimits& g = scene_.guards;
  std::string m;
  if (s.max_core_interpenetration > g.max_core_interpenetration) {
    if (contact_stats_.max_core_interpenetration == s.max_core_interpenetration)
      m = core_interpenetration_message(particles_, contact_stats_.core_i, contact_stats_.core_j,
                                        s.max_core_interpenetration, g.max_core_interpenetration, s.step, s.time_s);
  } else if (s.max_core_in_wall > g.max_core_interpenetration) {
    if (wall_core_.depth == s.max_core_in_wall)
      m = core_in_wall_message(particles_, wall_core_, g.max_core_interpenetration, s.step, s.time_s);
  } else {
    return;
  }
  if (ranks_) m = ranks_->first_message(m);
  if (g.stop_on_core_interpenetration) throw StateError(m);
  // Warned once: the first time says where it started; the history's column shows the rest.
  if (warnings_.empty()) warnings_.push_back(m);
}

double Simulation::plate_pressure_Pa() const {
  return plate_.present ? loads_.plate_N / cross_section_m2(scene_.flask) : 0.0;
}

void Simulation::begin(RunObserver& obs) {
  const PhaseType first = scene_.phases.empty() ? PhaseType::kFill : scene_.phases.front().type;
  const Sample start = sample(first);
  obs.on_sample(*this, start);
  check_contacts(start);
  obs.on_snapshot(*this, start);
  position_.next_sample_s = scene_.history_every_s;
  position_.next_snapshot_s = scene_.output_every_s;
}

void Simulation::run(RunObserver& obs) {
  begin(obs);
  resume(obs);
}

void Simulation::resume(RunObserver& obs) {
  while (resume_phase(obs)) {
  }
}

bool Simulation::resume_phase(RunObserver& obs) {
  if (position_.phase >= scene_.phases.size()) return false;
  run_phase(scene_.phases[position_.phase], obs);
  position_.phase_started = false;
  return ++position_.phase < scene_.phases.size();
}

void Simulation::run_phase(const Phase& ph, RunObserver& obs) {
  RunPosition& at = position_;
  const PhaseKind& kind = phase_kind(ph.type);
  PhaseView view{ph, plate_, particles_, scene_, phase_record_, time_s_, at.phase_start_s, plate_pressure_filtered_Pa_,
                 loads_.plate_N, dt_now_s_, ranks_};
  if (!at.phase_started) {
    phase_record_ = PhaseRecord{};
    at.phase_started = true;
    at.phase_start_s = time_s_;
    at.phase_start_step = steps_;
    at.phase_wall_before_s = 0;
    at.peak_energy_per_element_J = 0;
    phase_clock_ = std::chrono::steady_clock::now();
    kind.start(view);
  }
  const double t0 = at.phase_start_s;
  const double n = static_cast<double>(std::max(1L, element_count_));
  std::string ended_by = "max_time_s";
  // Sample times are absolute multiples of the cadence; a step lands within dt of them.
  const double eps = 1e-3 * dt_.dt_s;
  // The filter's weight of a step of dt: exact for a first-order low-pass (1 without a filter: the
  // filtered pressure is the instantaneous one).
  const auto filter_weight = [&](double dt) {
    return ph.pressure_filter_s > 0 ? -std::expm1(-dt / ph.pressure_filter_s) : 1.0;
  };
  while (time_s_ - t0 < ph.max_time_s - eps) {
    kind.before_step(view);
    step();
    plate_pressure_filtered_Pa_ += filter_weight(dt_previous_s_) * (plate_pressure_Pa() - plate_pressure_filtered_Pa_);
    obs.on_step(*this, ph.type);
    std::optional<Sample> sampled;  // this step's, which a snapshot at the same step reuses
    std::optional<PhaseSample> energy;
    if (time_s_ >= at.next_sample_s - eps) {
      const Sample& s = sampled.emplace(sample(ph.type));
      obs.on_sample(*this, s);
      check_contacts(s);
      at.next_sample_s += scene_.history_every_s;
      at.peak_energy_per_element_J = std::max(at.peak_energy_per_element_J, s.kinetic_energy_J / n);
      energy = PhaseSample{s.kinetic_energy_J / n, at.peak_energy_per_element_J};
    }
    const char* why = kind.ended(view, energy ? &*energy : nullptr);
    const bool last_step = why || time_s_ - t0 >= ph.max_time_s - eps;
    if (time_s_ >= at.next_snapshot_s - eps) {
      // A phase's last step is written by on_phase_end, once the phase's end is applied (the
      // fill's layers): written here, it would say layer -1 at the settled fill's time.
      if (!last_step) obs.on_snapshot(*this, sampled ? *sampled : sample(ph.type));
      at.next_snapshot_s += scene_.output_every_s;
    }
    if (why) {
      ended_by = why;
      target_reached_ = target_reached_ || kind.reaches_target();
      break;
    }
    if (!last_step) obs.on_resumable(*this);
  }
  kind.end(view);
  phases_done_.push_back({ph.type, t0, time_s_, ended_by, steps_ - at.phase_start_step,
                          at.phase_wall_before_s +
                              std::chrono::duration<double>(std::chrono::steady_clock::now() - phase_clock_).count(),
                          phase_record_});
  obs.on_phase_end(*this, sample(ph.type));
}

}  // namespace gsdem
