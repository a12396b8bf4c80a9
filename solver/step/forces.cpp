#include "step/forces.hpp"

#include <algorithm>
#include <array>
#include <iterator>
#include <cmath>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>

#include "contact/contact_lanes.hpp"
#include "contact/contact_law.hpp"
#include "scene/effects.hpp"

namespace gsdem {

namespace {

// From how many elements the force loop asks for the partners' state ahead, and how many list
// entries ahead (some ten rows of a dense bed, forty of a falling one). Measured on 2 threads: the
// falling fill of 10^6 elements 0.89 of the time without, the dense squeeze of 10^5 1.04 (its
// partners still in the caches, the requests only cost).
constexpr std::size_t kPrefetchFrom = 300000;
constexpr int kPrefetchEntries = 32;

// The particle whose contacts the loop is at.
struct Body {
  int i;
  Vec3 x;
  double radius_m;
  int cls;
  int table_row;  // the contact table's row of (cls, 0): a pair's row is it plus the partner's class
  BodyMotion motion;
};

// The share's pair_reach2_m2, taken again after each list build: the reach test of every list
// entry at every step is then one load, not the partner's class, the table's row and its range
// (942 elements on one thread: 0.98 of the time).
template <unsigned Effects>
const double* pair_reaches(const Particles& P, const NeighbourList& L, const ContactTable& T, ThreadShare& share) {
  if (share.reach_build != L.builds() || share.reach_begin != share.begin || share.reach_end != share.end) {
    const int first = L.begin(share.begin);
    share.pair_reach2_m2.resize(L.begin(share.end) - first);
    for (int i = share.begin; i < share.end; ++i)
      for (int k = L.begin(i); k < L.end(i); ++k) {
        const int j = L.partner(k);
        const double range_m = (Effects & kAcrossGapEffects) ? T.pair[T.row(P.cls[i], P.cls[j])].range_m : 0.0;
        const double reach = P.radius[i] + P.radius[j] + range_m;
        share.pair_reach2_m2[k - first] = reach * reach;
      }
    share.reach_build = L.builds();
    share.reach_begin = share.begin;
    share.reach_end = share.end;
  }
  return share.pair_reach2_m2.data();
}

// One thread's share of the particles, in passes per particle: its pairs (into the SIMD batch),
// the flask's walls and the plate, the patterns, the body forces; then its wall, pattern and drag
// forces are added to it. The passes run particle by particle in one sweep, not one sweep each: the
// particle's state is read once. They are lambdas on the kernel's locals, not a class's members:
// kept in locals, the sums and the batch stay out of the force arrays' way (as members of one
// object the same loop ran 7-10 % slower).
template <unsigned Effects>
GSDEM_FLATTEN void compute_forces(ForceContext& ctx, ThreadShare& share) {
  Particles& P = ctx.particles;
  NeighbourList& L = ctx.neighbours;
  const ContactTable& T = ctx.table;
  const int begin = share.begin, end = share.end;
  double* F = P.force.data();
  double* M = P.torque.data();
  std::fill(F + 3 * begin, F + 3 * end, 0.0);
  std::fill(M + 3 * begin, M + 3 * end, 0.0);
  // The spill buffers start at particle `end` (ThreadShare).
  std::fill(share.spill_force.begin(), share.spill_force.begin() + 3 * (share.spill_end - end), 0.0);
  std::fill(share.spill_torque.begin(), share.spill_torque.begin() + 3 * (share.spill_end - end), 0.0);
  int spill_end = end;
  double* SF = share.spill_force.data();
  double* SM = share.spill_torque.data();
  // The walls and their sums in locals: the compiler keeps them out of the force arrays' way.
  const int wall_count = ctx.walls.size();
  AnalyticWall walls[kMaxAnalyticWalls];
  std::copy(ctx.walls.walls.begin(), ctx.walls.walls.end(), walls);
  std::array<double, kMaxAnalyticWalls> wall_N{};
  std::array<int, kMaxAnalyticWalls> wall_touching{};
  share.mesh_force_N.assign(ctx.meshes.size(), Vec3::Zero());
  for (int t : share.touched) {
    share.triangle_load_N[t] = 0;
    share.triangle_contacts[t] = 0;
  }
  share.touched.clear();
  double max_omega2 = 0, max_speed2 = 0;
  constexpr int kHistory = contact_history_doubles(Effects);

  // The pairs: a batch of kLanes through the contact law (contact_lanes.hpp: SIMD over the pairs),
  // then each pair's force added to both bodies, one pair at a time (a particle can be in several
  // lanes); a partner beyond the share goes to the spills.
  PairLanes lanes{};
  const TangentialRatios tangential{T.pair.front().kt_per_kn, T.pair.front().ct_per_cn};
  int lane_i[kLanes], lane_j[kLanes];
  double* lane_history[kLanes];
  int used = 0;
  const TableColumns columns(T.pair);
  auto flush = [&] {
    if (columns.usable) columns.fill_constants(lanes, used);
    evaluate_lanes<Effects>(lanes, ctx.dt_s, tangential, ctx.look_ahead_s);
    // The row's sums in registers while its lanes last: loaded when its first lane comes, stored
    // when the next row's does, the same additions in the same order (a later lane's j is beyond
    // every earlier lane's i: no lane of the batch touches row i's sums in between).
    int row = lane_i[0];
    double Fi[3] = {F[3 * row], F[3 * row + 1], F[3 * row + 2]};
    double Mi[3] = {M[3 * row], M[3 * row + 1], M[3 * row + 2]};
    for (int l = 0; l < used; ++l) {
      const int i = lane_i[l], j = lane_j[l];
      if (i != row) {
        for (int a = 0; a < 3; ++a) {
          F[3 * row + a] = Fi[a];
          M[3 * row + a] = Mi[a];
          Fi[a] = F[3 * i + a];
          Mi[a] = M[3 * i + a];
        }
        row = i;
      }
      max_omega2 = std::max(max_omega2, lanes.omega2[l]);
      const double f[3] = {lanes.fx[l], lanes.fy[l], lanes.fz[l]};
      const double ti[3] = {lanes.tix[l], lanes.tiy[l], lanes.tiz[l]};
      const double tj[3] = {lanes.tjx[l], lanes.tjy[l], lanes.tjz[l]};
      double* Fj = F + 3 * j;
      double* Mj = M + 3 * j;
      if (j >= end) {
        Fj = SF + 3 * (j - end);
        Mj = SM + 3 * (j - end);
        spill_end = std::max(spill_end, j + 1);
      }
      for (int a = 0; a < 3; ++a) {
        Fi[a] += f[a];
        Mi[a] += ti[a];
        Fj[a] -= f[a];
        Mj[a] += tj[a];
      }
      if constexpr (Effects & kFriction) {
        lane_history[l][0] = lanes.hx[l];
        lane_history[l][1] = lanes.hy[l];
        lane_history[l][2] = lanes.hz[l];
      }
    }
    for (int a = 0; a < 3; ++a) {
      F[3 * row + a] = Fi[a];
      M[3 * row + a] = Mi[a];
    }
    used = 0;
  };
  // The particle's pairs from the neighbour list take lanes of the batch (the lanes find their
  // normal and overlap). The lanes' constants come from the table's columns where it fits them
  // (TableColumns), else as copies of the pair's row: a loop for each, chosen once a row, not at
  // every entry. The springs are kHistory doubles an entry.
  const double* reach2 = pair_reaches<Effects>(P, L, T, share) - L.begin(begin);  // by list entry
  double* const springs = (Effects & kFriction) ? L.history(0) : nullptr;
  auto add_pairs = [&](const Body& b, auto columns_usable) {
    for (int k = L.begin(b.i); k < L.end(b.i); ++k) {
      const int j = L.partner(k);
      const Vec3 d = b.x - P.x(j);
      const double dist2 = d.squaredNorm();
      if (dist2 >= reach2[k]) {  // within the skin, not (or no longer) interacting
        if constexpr (Effects & kFriction) {
          double* h = springs + kHistory * k;
          h[0] = h[1] = h[2] = 0;
        }
        continue;
      }
      const int row = b.table_row + P.cls[j];
      const int l = used;
      double* spring = (Effects & kFriction) ? springs + kHistory * k : nullptr;
      const Vec3 dv = b.motion.v - P.v(j);
      if constexpr (decltype(columns_usable)::value)
        lanes.set_row(l, row, d.data(), dist2, b.radius_m, P.radius[j], dv.data(), b.motion.w.data(), P.w(j).data(),
                      spring);
      else
        lanes.set(l, T.pair[row], d.data(), dist2, b.radius_m, P.radius[j], dv.data(), b.motion.w.data(),
                  P.w(j).data(), spring);
      lane_history[l] = spring;
      lane_i[l] = b.i;
      lane_j[l] = j;
      if (++used == kLanes) flush();
    }
  };

  // The force a wall (moving at wall_v) puts on the particle, added to its sums f and m (zero
  // without a contact): the class's wall row of the contact table, body j is the wall.
  auto wall_force = [&](const Body& b, const ContactGeometry& g, const Vec3& wall_v, double* history, Vec3& f,
                        Vec3& m) -> Vec3 {
    const ContactResult r = evaluate_contact<Effects>(T.wall[b.cls], g, b.motion, BodyMotion{wall_v, Vec3::Zero()},
                                                      ctx.dt_s, history, ctx.look_ahead_s);
    max_omega2 = std::max(max_omega2, r.omega2);
    f += r.force_i;
    m += r.torque_i;
    return r.force_i;
  };
  // The flask's bottom and side and the plate (the wall table). Each wall's load is what the
  // particle pushes on it, the reaction to the force it receives, along the wall's normal. Most
  // particles touch no wall: the gap test comes first, without the contact's set-up; the sums are
  // touched only by contacts (a store on every particle's way through the walls would cost the
  // step 4 %).
  const std::uint8_t* near_walls = share.wall_candidates.update(ctx.walls, P, L, T, ctx.list_shift_m, begin, end,
                                                                 ctx.wall_history, kHistory) - begin;
  auto add_walls = [&](const Body& b, Vec3& f, Vec3& m) -> bool {
    bool acted = false;
    const unsigned near = near_walls[b.i];
    const double range_m = T.wall[b.cls].range_m;
    double* wh = kHistory ? &ctx.wall_history[kHistory * wall_count * static_cast<std::size_t>(b.i)] : nullptr;
    auto forget = [&](int w) {
      for (int k = 0; k < kHistory; ++k) wh[kHistory * w + k] = 0;
    };
    for (int w = 0; w < wall_count; ++w) {
      const AnalyticWall& aw = walls[w];
      // Not there, or too far from the particle to reach it before the list's next build.
      if (!aw.present || !(near >> w & 1u)) continue;
      ContactGeometry g;
      if (aw.shape == AnalyticWall::Shape::kPlane) {
        g = plane_contact(aw, b.x, b.radius_m);
      } else {
        const double free_radius = aw.radius_m - b.radius_m - range_m;  // a centre inside it is off the cylinder
        if (free_radius > 0 && b.x.x() * b.x.x() + b.x.y() * b.x.y() < free_radius * free_radius) {
          forget(w);
          continue;
        }
        g = cylinder_contact(aw, b.x, b.radius_m);
      }
      if (g.delta <= -range_m) {
        forget(w);
        continue;
      }
      const Vec3 fw = wall_force(b, g, aw.velocity_m_per_s, wh ? wh + kHistory * w : nullptr, f, m);
      wall_N[w] += fw.dot(g.n);
      wall_touching[w] += g.delta > 0;
      acted = true;
    }
    return acted;
  };
  // The patterns' triangles within reach: all the particle's mesh contacts first, as their springs
  // are matched to them by normal (mesh_wall.hpp); each triangle's load for the load maps.
  const std::vector<MeshWall>& meshes = ctx.meshes;
  const int mesh_count = static_cast<int>(meshes.size());
  auto add_meshes = [&](const Body& b, Vec3& f, Vec3& m) -> bool {
    constexpr int kMaxContacts = 2 * kMeshSlots;
    MeshContact mc[kMaxContacts];
    int mesh_of[kMaxContacts], slot_of[kMaxContacts];
    int found = 0;
    for (int k = 0; k < mesh_count && found < kMaxContacts; ++k) {
      if (!meshes[k].present) continue;
      const MeshCandidates& near = ctx.mesh_candidates[k];
      if (near.count(b.i) == 0) continue;  // most elements, away from the pattern
      const int got = meshes[k].contacts(b.x, b.radius_m + T.wall[b.cls].range_m, near.of(b.i), near.count(b.i),
                                         mc + found, kMaxContacts - found);
      std::fill(mesh_of + found, mesh_of + found + got, k);
      found += got;
    }
    double* slots = kHistory ? &ctx.mesh_history[kMeshSlots * kMeshSlotDoubles * static_cast<std::size_t>(b.i)] : nullptr;
    // Without a contact and with every slot free, the match would change nothing.
    const auto any_slot_in_use = [&] {
      for (int s = 0; s < kMeshSlots; ++s)
        if (mesh_slot_in_use(slots, s)) return true;
      return false;
    };
    if (kHistory && (found > 0 || any_slot_in_use())) match_mesh_slots(slots, mc, found, slot_of);
    for (int c = 0; c < found; ++c) {
      const MeshWall& mw = meshes[mesh_of[c]];
      double unkept[3] = {0, 0, 0};  // a contact beyond the slots: a spring that starts anew
      double* history = !kHistory ? nullptr : slot_of[c] >= 0 ? slots + kMeshSlotDoubles * slot_of[c] + 3 : unkept;
      const ContactGeometry g{mc[c].normal, b.radius_m - mc[c].distance_m, b.radius_m, 0};
      const Vec3 fw = wall_force(b, g, mw.velocity_m_per_s, history, f, m);
      share.mesh_force_N[mesh_of[c]] -= fw;
      const int t = mw.first_triangle + mw.triangles()[mc[c].triangle].id;  // by the whole mesh's number
      if (share.triangle_contacts[t] == 0 && share.triangle_load_N[t] == 0) share.touched.push_back(t);
      share.triangle_contacts[t] += g.delta > 0;
      share.triangle_load_N[t] += fw.dot(g.n);
    }
    return found > 0;
  };
  // Per-particle forces other than gravity (the integrator's): air drag,
  // F = -1/2 rho_air C_d A |v| v (paper eq. 1's f_d).
  const double drag_factor = 0.5 * ctx.material.air_density_kg_per_m3 * ctx.material.drag_coefficient * M_PI;
  auto add_body_forces = [&](const Body& b, Vec3& f) {
    if constexpr (Effects & kDrag) f -= (drag_factor * b.radius_m * b.radius_m * b.motion.v.norm()) * b.motion.v;
  };

  // In a bed too large for the caches a partner's state is a miss in each of its arrays, which the
  // processor cannot foresee (the list's order is not the memory's): ask for the partners of the
  // entries some rows ahead while this row is computed. Smaller beds skip it.
  const bool prefetch = P.size() > kPrefetchFrom;
  int ahead = prefetch ? L.begin(begin) : 0;  // the next entry whose partner is asked for
  const int last_entry = prefetch ? L.end(end - 1) : 0;
  for (int i = begin; i < end; ++i) {
    if (prefetch) {
      for (const int until = std::min(L.end(i) + kPrefetchEntries, last_entry); ahead < until; ++ahead) {
        const std::size_t j = L.partner(ahead);
        __builtin_prefetch(&P.pos[3 * j]);
        __builtin_prefetch(&P.vel[3 * j]);
        __builtin_prefetch(&P.omega[3 * j]);
        __builtin_prefetch(&P.radius[j]);
        __builtin_prefetch(&P.cls[j]);
        __builtin_prefetch(&F[3 * j], 1);
        __builtin_prefetch(&M[3 * j], 1);
      }
    }
    const Body b{i, P.x(i), P.radius[i], P.cls[i], T.row(P.cls[i], 0), BodyMotion{P.v(i), P.w(i)}};
    max_speed2 = std::max(max_speed2, b.motion.v.squaredNorm());
    if (columns.usable)
      add_pairs(b, std::true_type{});
    else
      add_pairs(b, std::false_type{});
    Vec3 f = Vec3::Zero(), m = Vec3::Zero();  // from the walls, the patterns, the body forces
    const bool walls_acted = near_walls[i] && add_walls(b, f, m);
    const bool meshes_acted = mesh_count > 0 && add_meshes(b, f, m);
    add_body_forces(b, f);
    // Nothing acted: f and m are +0, and adding them changes no sum (a sum that starts at +0 is
    // never -0), so the particle's forces are left as they are.
    if (walls_acted || meshes_acted || (Effects & kDrag))
      for (int a = 0; a < 3; ++a) {
        F[3 * i + a] += f[a];
        M[3 * i + a] += m[a];
      }
  }
  if (used > 0) flush();
  share.spill_end = spill_end;
  share.wall_load_N = wall_N;
  share.wall_contacts = wall_touching;
  share.max_omega2 = max_omega2;
  share.max_speed2 = max_speed2;
}

// The effects that shape the kernel (effects.hpp), one bit each of a compact index.
constexpr int kKernelBits = [] {
  int n = 0;
  for (unsigned bit = 1; bit; bit <<= 1) n += (kForceKernelEffects & bit) != 0;
  return n;
}();
constexpr std::size_t kKernelCount = std::size_t{1} << kKernelBits;

// The k-th effect of kForceKernelEffects, counting from the lowest bit.
constexpr unsigned kernel_effect(int k) {
  for (unsigned bit = 1; bit; bit <<= 1)
    if ((kForceKernelEffects & bit) && k-- == 0) return bit;
  return 0;
}

constexpr unsigned effects_of(std::size_t index) {
  unsigned e = kHcss;
  for (int k = 0; k < kKernelBits; ++k)
    if (index >> k & 1u) e |= kernel_effect(k);
  return e;
}

constexpr std::size_t index_of(unsigned effects) {
  std::size_t index = 0;
  for (int k = 0; k < kKernelBits; ++k)
    if (effects & kernel_effect(k)) index |= std::size_t{1} << k;
  return index;
}

// One instance per runnable subset, generated from the bit pattern: no list of combinations to
// keep, and none compiled that the scene reader refuses (rolling without friction).
template <std::size_t I>
constexpr ForceKernel kernel_or_null() {
  if constexpr (runnable(effects_of(I))) return &compute_forces<effects_of(I)>;
  else return nullptr;
}
template <std::size_t... I>
constexpr std::array<ForceKernel, sizeof...(I)> make_kernels(std::index_sequence<I...>) {
  return {{kernel_or_null<I>()...}};
}
const auto kKernels = make_kernels(std::make_index_sequence<kKernelCount>{});

}  // namespace

ForceKernel select_force_kernel(unsigned effects) {
  if (!runnable(effects | kHcss)) throw std::invalid_argument("no force kernel for effects " + std::to_string(effects));
  return kKernels[index_of(effects)];
}

namespace {
// Whether two elements overlap (the output contract's `coordination` counts these pairs).
bool touching(const Particles& p, int i, int j) {
  const double reach = p.radius[i] + p.radius[j];
  return (p.x(i) - p.x(j)).squaredNorm() < reach * reach;
}
}  // namespace

std::vector<double> step_costs(const Particles& p, const NeighbourList& list, int owned) {
  const int n = static_cast<int>(p.first(owned));
  std::vector<double> cost_of(n);
  for (int i = 0; i < n; ++i) {
    int touches = 0;
    for (int k = list.begin(i); k < list.end(i); ++k) touches += touching(p, i, list.partner(k));
    cost_of[i] = 1 + (list.end(i) - list.begin(i)) + touches;
  }
  return cost_of;
}

void split_by_cost(const Particles& p, const NeighbourList& list, int threads, std::vector<ThreadShare>& shares,
                   int owned) {
  const int n = static_cast<int>(p.first(owned));
  shares.resize(threads);
  const std::vector<double> cost_of = step_costs(p, list, owned);
  double total = 0;
  for (double c : cost_of) total += c;
  int i = 0;
  double cost = 0;  // of particles [0, i)
  int reached = 0;  // one past the highest partner of particles [0, i) (partners are sorted)
  for (int t = 0; t < threads; ++t) {
    ThreadShare& s = shares[t];
    s.begin = i;
    const double target = total * (t + 1) / threads;
    for (; i < n && t < threads - 1; ++i) {  // the last share takes the rest
      const double c = cost_of[i];
      if (cost + 0.5 * c >= target) break;  // i goes to the share whose target it is nearer
      cost += c;
    }
    if (t == threads - 1) i = n;
    s.end = i;
    s.shared_end = std::clamp(reached, s.begin, s.end);
    size_spills(s, list);
    // The band of the next shares: one past the highest partner among the own particles (a row's
    // partners are sorted, the ghosts last).
    for (int k = s.begin; k < s.end; ++k) {
      int e = list.end(k);
      while (e > list.begin(k) && list.partner(e - 1) >= n) --e;
      if (e > list.begin(k)) reached = std::max(reached, list.partner(e - 1) + 1);
    }
  }
}

int size_spills(ThreadShare& s, const NeighbourList& list) {
  int reach = s.end;  // one past the highest partner of the share's particles (partners are sorted)
  for (int k = s.begin; k < s.end; ++k)
    if (list.end(k) > list.begin(k)) reach = std::max(reach, list.partner(list.end(k) - 1) + 1);
  s.spill_force.assign(3 * static_cast<std::size_t>(reach - s.end), 0.0);
  s.spill_torque.assign(3 * static_cast<std::size_t>(reach - s.end), 0.0);
  s.spill_end = s.end;
  return reach;
}

void gather_spills(Particles& p, std::vector<ThreadShare>& shares, int t) {
  ThreadShare& own = shares[t];
  for (int s = 0; s < t; ++s) {
    const ThreadShare& other = shares[s];
    const int hi = std::min(other.spill_end, own.end);
    for (int k = 3 * own.begin; k < 3 * hi; ++k) {
      p.force[k] += other.spill_force[k - 3 * other.end];
      p.torque[k] += other.spill_torque[k - 3 * other.end];
    }
  }
}

ContactStats contact_stats(const Particles& p, const NeighbourList& list, std::vector<int>& coordination) {
  const int n = static_cast<int>(p.size());
  coordination.assign(n, 0);
  ContactStats s;
  for (int i = 0; i < n; ++i)
    for (int k = list.begin(i); k < list.end(i); ++k) {
      const int j = list.partner(k);
      const double reach = p.radius[i] + p.radius[j], d2 = (p.x(i) - p.x(j)).squaredNorm();
      if (!(d2 < reach * reach)) continue;  // touching(), with the distance kept for the overlaps
      ++coordination[i];
      ++coordination[j];
      ++s.contacts;
      const double d = std::sqrt(d2);
      const double shells = (p.radius[i] - p.core_radius[i]) + (p.radius[j] - p.core_radius[j]);
      if (shells > 0) s.max_overlap_over_shell = std::max(s.max_overlap_over_shell, (reach - d) / shells);
      const double core = (p.core_radius[i] + p.core_radius[j] - d) / std::min(p.core_radius[i], p.core_radius[j]);
      if (core > s.max_core_interpenetration) {
        s.max_core_interpenetration = core;
        s.core_i = i;
        s.core_j = j;
      }
    }
  return s;
}

std::vector<TouchingPair> touching_pairs(const Particles& p, const NeighbourList& list, const ContactTable& table) {
  std::vector<TouchingPair> out;
  for (int i = 0; i < static_cast<int>(p.size()); ++i)
    for (int k = list.begin(i); k < list.end(i); ++k) {
      const int j = list.partner(k);
      const double overlap = p.radius[i] + p.radius[j] - (p.x(i) - p.x(j)).norm();
      if (!(overlap > 0)) continue;
      const HcssPair& law = table.between(p.cls[i], p.cls[j]).hcss;
      out.push_back({i, j, overlap, hcss_energy(law, overlap), (overlap > law.first_flat_m) + (overlap > law.both_flat_m)});
    }
  return out;
}

}  // namespace gsdem
