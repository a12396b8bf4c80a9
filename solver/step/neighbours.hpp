// Neighbour search: a cell grid builds a half Verlet list (each pair once, j > i, partners sorted),
// with a skin so the list stays valid until some particle has moved more than skin / 2 (from where
// the bed as a whole has gone: needs_rebuild).
// Per-contact tangential history lives beside the list entries and is carried over, by particle
// index, when the list is rebuilt (only when the scene has friction: otherwise it has no storage);
// or by the two elements' ids, when the elements changed between two builds in more than their
// order (a rank's elements after a migration, a restart on another rank count).
#pragma once
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "step/particles.hpp"

namespace gsdem {

// A contact's history keyed by its two elements' ids (first < second): the history of `first`
// relative to `second` (the list keeps it for the row's element relative to its partner).
struct PairSpring {
  static constexpr int kDoubles = 3;  // the most any set of effects keeps per contact (friction's spring)
  std::int64_t first, second;
  std::array<double, kDoubles> spring;
  bool operator<(const PairSpring& o) const { return first != o.first ? first < o.first : second < o.second; }
  static bool same_pair(const PairSpring& a, const PairSpring& b) { return a.first == b.first && a.second == b.second; }
};

// The particles' displacements since the list was built, as needs_rebuild measured them: their
// bounding box, and whether one of them is more than half the skin from the common shift given.
struct Displacements {
  std::array<double, 3> lo{HUGE_VAL, HUGE_VAL, HUGE_VAL}, hi{-HUGE_VAL, -HUGE_VAL, -HUGE_VAL};  // m
  bool beyond_skin = false;
  void merge(const Displacements& o) {
    for (int a = 0; a < 3; ++a) {
      lo[a] = std::min(lo[a], o.lo[a]);
      hi[a] = std::max(hi[a], o.hi[a]);
    }
    beyond_skin = beyond_skin || o.beyond_skin;
  }
  // The box's middle (0 for an empty box): the common shift from which the farthest displacement
  // is least, axis by axis.
  std::array<double, 3> middle() const {
    std::array<double, 3> m{0, 0, 0};
    for (int a = 0; a < 3; ++a)
      if (lo[a] <= hi[a]) m[a] = 0.5 * (lo[a] + hi[a]);
    return m;
  }
};

class NeighbourList {
 public:
  // extra_range_m: the largest gap at which a pair force acts (cohesion's rupture gap, or 0).
  // history_doubles: per-pair history size (3 with friction, 0 without).
  NeighbourList(double skin_m, double extra_range_m, int history_doubles);

  // True once some particle has moved more than skin / 2 since the last build.
  bool needs_rebuild(const Particles& p) const;
  // The same for the pairs alone, particles [begin, end) of p: whether one has moved more than
  // skin / 2 from where the list was built plus shift_m, a shift common to all particles (two
  // particles have then come at most a skin closer: |dx_i - dx_j| <= |dx_i - s| + |dx_j - s| for
  // any s). A bed that falls or is pushed as a whole moves far with little change between
  // neighbours. Adds the particles' displacements to `seen`.
  bool needs_rebuild(const Particles& p, int begin, int end, const std::array<double, 3>& shift_m,
                     Displacements& seen) const;
  // Rebuilds if needed; returns true if it did.
  bool update(const Particles& p);
  // Lists the pairs of the first `rows` particles (all of them by default) with any particle: on a
  // rank of a run on several, its own elements come first and its ghosts after them, partners only
  // (their rows are empty: the pairs between two ghosts belong to other ranks).
  void build(const Particles& p, int rows = -1);
  // The same list, the history taken from `springs` by the elements' ids (sorted, springs_by_id)
  // instead of from the last list by index.
  void build(const Particles& p, int rows, const std::vector<PairSpring>& springs);
  // The contacts that hold a history (not all zero) by their elements' ids, sorted: p as the list
  // was built for (the same elements in the same order).
  std::vector<PairSpring> springs_by_id(const Particles& p) const;
  // The particles were re-ordered (old index = old_of_new[new index]) since the list was built:
  // the next build() finds each contact's history in the list by their old indices. Until that
  // build the list is the old order's, not to be used.
  void renumber(std::vector<int> old_of_new);

  std::size_t size() const { return partner_.size(); }
  int begin(std::size_t i) const { return start_[i]; }
  int end(std::size_t i) const { return start_[i + 1]; }
  int partner(int k) const { return partner_[k]; }
  double* history(int k) { return history_.data() + static_cast<std::size_t>(k) * history_doubles_; }
  int builds() const { return builds_; }
  // Where particle i was when the list was built (3 doubles, m): it stays within half the skin,
  // while the list's builds are asked for without a shift.
  const double* built_at(int i) const { return ref_pos_.data() + 3 * static_cast<std::size_t>(i); }
  double skin_m() const { return skin_m_; }
  // The list as built, with its history and the positions it was built at (a checkpoint: the pair
  // order is the force sums' order, so a restored run continues bit for bit only with this list).
  template <class Archive>
  void archive(Archive& a) {
    a(builds_, start_, partner_, history_, ref_pos_);
  }
  // What makes a list read back (archive) unusable for n particles, or empty: rows that are not
  // in order, partners out of range, a history or reference positions of another length.
  std::string restored_problem(std::size_t n) const;

 private:
  void list_pairs(const Particles& p, int rows);  // into new_start_, new_partner_
  void carry_springs_over(int n);                  // the list's springs into new_history_, by new_partner_
  void adopt_new_list(const Particles& p);         // the new list (and new_history_) becomes the list
  double skin_m_, extra_range_m_;
  int history_doubles_;
  int builds_ = 0;
  std::vector<int> start_, partner_;
  std::vector<double> history_;
  std::vector<double> ref_pos_;
  // scratch, kept to avoid re-allocating on every build
  std::vector<int> cell_start_, cell_of_, order_;
  std::vector<double> cand_x_, cand_y_, cand_z_, cand_r_;  // m, the particles' positions and radii in order_'s order
  std::vector<int> new_start_, new_partner_;
  // The threads' partners while the list is built (each thread a contiguous range of rows).
  std::vector<std::vector<int>> row_parts_;
  std::vector<double> new_history_;
  std::vector<int> old_of_new_;  // renumber's, until the next build (empty: the order is the list's)
};

// Brute-force O(N^2) list of interacting pairs (i < j, gap below extra_range_m): the reference the
// tests compare the cell grid against.
std::vector<std::pair<int, int>> brute_force_pairs(const Particles& p, double extra_range_m);

}  // namespace gsdem
