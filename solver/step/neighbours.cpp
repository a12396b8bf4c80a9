#include "step/neighbours.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <omp.h>
#include <stdexcept>
#include <string>

#include "step/spatial_sort.hpp"

namespace gsdem {

namespace {
// The threads for a pass over `rows` rows of the list (its build, the springs carried over): 512
// rows a thread at least (some 100 microseconds of listing against a parallel region's few to
// start), so that the smallest beds' lists stay on one thread; the same list either way. 2048 kept
// the 2700-element pattern box's lists on one thread, and its run 9 % slower.
int list_threads(int rows) { return std::max(1, std::min(omp_get_max_threads(), rows / 512)); }
}  // namespace

NeighbourList::NeighbourList(double skin_m, double extra_range_m, int history_doubles)
    : skin_m_(skin_m), extra_range_m_(extra_range_m), history_doubles_(history_doubles) {
  if (history_doubles < 0 || history_doubles > PairSpring::kDoubles)
    throw std::logic_error("NeighbourList: " + std::to_string(history_doubles) + " history doubles per contact, at most " +
                           std::to_string(PairSpring::kDoubles) + " are kept by id");
}

bool NeighbourList::update(const Particles& p) {
  if (!needs_rebuild(p)) return false;
  build(p);
  return true;
}

bool NeighbourList::needs_rebuild(const Particles& p) const {
  Displacements seen;
  return needs_rebuild(p, 0, static_cast<int>(p.size()), {0, 0, 0}, seen);
}

bool NeighbourList::needs_rebuild(const Particles& p, int begin, int end, const std::array<double, 3>& shift_m,
                                  Displacements& seen) const {
  if (ref_pos_.size() != p.pos.size()) return seen.beyond_skin = true;
  const double limit2 = 0.25 * skin_m_ * skin_m_;
  int beyond = 0;  // not a bool: GCC's SIMD reduction has no vector of bools
  // The box and the shift in scalars: `seen` might alias the positions, so the compiler would
  // store the box and reload the shift at every element; as scalars they are the SIMD loop's
  // reductions (942 elements on one thread: the test was 4 % of the step as a scalar loop).
  double lo0 = seen.lo[0], lo1 = seen.lo[1], lo2 = seen.lo[2];
  double hi0 = seen.hi[0], hi1 = seen.hi[1], hi2 = seen.hi[2];
  const double s0 = shift_m[0], s1 = shift_m[1], s2 = shift_m[2];
  const double* pos = p.pos.data();
  const double* ref = ref_pos_.data();
#pragma omp simd reduction(min : lo0, lo1, lo2) reduction(max : hi0, hi1, hi2) reduction(| : beyond)
  for (int i = begin; i < end; ++i) {
    const double m0 = pos[3 * i] - ref[3 * i], m1 = pos[3 * i + 1] - ref[3 * i + 1], m2 = pos[3 * i + 2] - ref[3 * i + 2];
    lo0 = std::min(lo0, m0), lo1 = std::min(lo1, m1), lo2 = std::min(lo2, m2);
    hi0 = std::max(hi0, m0), hi1 = std::max(hi1, m1), hi2 = std::max(hi2, m2);
    const double off2 = (m0 - s0) * (m0 - s0) + (m1 - s1) * (m1 - s1) + (m2 - s2) * (m2 - s2);
    // Written so that a NaN asks for a build too, where the guards see it (guards.hpp).
    beyond |= !(off2 <= limit2);
  }
  seen.lo = {lo0, lo1, lo2};
  seen.hi = {hi0, hi1, hi2};
  seen.beyond_skin = seen.beyond_skin || beyond;
  return beyond != 0;
}

void NeighbourList::renumber(std::vector<int> old_of_new) { old_of_new_ = std::move(old_of_new); }

void NeighbourList::build(const Particles& p, int rows) {
  list_pairs(p, rows);
  carry_springs_over(static_cast<int>(p.size()));
  adopt_new_list(p);
}

void NeighbourList::carry_springs_over(int n) {
  // Each new entry's spring is its pair's in the list, or zero: in parallel, as the rows were
  // listed. The pair (i, j) is in the row of the smaller of their indices when the list was built
  // (renumber's), whose partners are sorted; its spring is the force on that row's element, so it
  // flips its sign where that element is now the partner. Looked up so instead of the list being
  // re-numbered first, on one thread while the other waited: the dense 10^5 stretch took 0.917 of
  // its time on two threads.
  new_history_.resize(new_partner_.size() * history_doubles_);
  if (history_doubles_ == 0) return;
  if (static_cast<int>(start_.size()) != n + 1) {  // no list of these elements: every spring starts at zero
    std::fill(new_history_.begin(), new_history_.end(), 0.0);
    return;
  }
  const int* old_of_new = static_cast<int>(old_of_new_.size()) == n ? old_of_new_.data() : nullptr;
  auto old_index = [&](int i) { return old_of_new ? old_of_new[i] : i; };
  const std::size_t h = history_doubles_;
#pragma omp parallel for schedule(static) num_threads(list_threads(n))
  for (int i = 0; i < n; ++i) {
    const int oi = old_index(i);
    for (int b = new_start_[i]; b < new_start_[i + 1]; ++b) {
      double* to = &new_history_[b * h];
      const int oj = old_index(new_partner_[b]);
      const int row = std::min(oi, oj), other = std::max(oi, oj);
      const int *first = partner_.data() + start_[row], *last = partner_.data() + start_[row + 1];
      const int* at = std::lower_bound(first, last, other);
      if (at == last || *at != other) {
        std::fill_n(to, h, 0.0);
        continue;
      }
      const double* from = &history_[static_cast<std::size_t>(at - partner_.data()) * h];
      for (std::size_t c = 0; c < h; ++c) to[c] = oi < oj ? from[c] : -1.0 * from[c];
    }
  }
}

void NeighbourList::build(const Particles& p, int rows, const std::vector<PairSpring>& springs) {
  list_pairs(p, rows);
  new_history_.assign(new_partner_.size() * history_doubles_, 0.0);
  if (history_doubles_ > 0 && !springs.empty()) {
    const int n = static_cast<int>(p.size());
    for (int i = 0; i < n; ++i)
      for (int k = new_start_[i]; k < new_start_[i + 1]; ++k) {
        const std::int64_t a = p.id[i], b = p.id[new_partner_[k]];
        const PairSpring key{std::min(a, b), std::max(a, b), {}};
        const auto found = std::lower_bound(springs.begin(), springs.end(), key);
        if (found == springs.end() || found->first != key.first || found->second != key.second) continue;
        // Kept for the smaller id relative to the larger: the row's element may be either.
        const double sign = a < b ? 1.0 : -1.0;
        for (int h = 0; h < history_doubles_; ++h)
          new_history_[static_cast<std::size_t>(k) * history_doubles_ + h] = sign * found->spring[h];
      }
  }
  adopt_new_list(p);
}

std::string NeighbourList::restored_problem(std::size_t n) const {
  if (n == 0 && start_.empty() && partner_.empty()) return "";  // no elements yet, no list
  if (start_.size() != n + 1 || start_.front() != 0 || static_cast<std::size_t>(start_.back()) != partner_.size())
    return "a neighbour list of " + std::to_string(start_.size()) + " rows and " + std::to_string(partner_.size()) +
           " pairs for " + std::to_string(n) + " elements";
  if (!std::is_sorted(start_.begin(), start_.end())) return "a neighbour list whose rows are out of order";
  if (std::any_of(partner_.begin(), partner_.end(), [&](int j) { return j < 0 || static_cast<std::size_t>(j) >= n; }))
    return "a neighbour list naming an element beyond the " + std::to_string(n);
  if (history_.size() != partner_.size() * history_doubles_ || ref_pos_.size() != 3 * n)
    return "a neighbour list whose springs or reference positions are not its pairs' and elements'";
  return "";
}

std::vector<PairSpring> NeighbourList::springs_by_id(const Particles& p) const {
  std::vector<PairSpring> springs;
  const int n = static_cast<int>(start_.size()) - 1;
  if (history_doubles_ == 0 || n != static_cast<int>(p.size())) return springs;
  for (int i = 0; i < n; ++i)
    for (int k = start_[i]; k < start_[i + 1]; ++k) {
      const double* h = &history_[static_cast<std::size_t>(k) * history_doubles_];
      if (std::all_of(h, h + history_doubles_, [](double v) { return v == 0; })) continue;
      const std::int64_t a = p.id[i], b = p.id[partner_[k]];
      const double sign = a < b ? 1.0 : -1.0;
      PairSpring s{std::min(a, b), std::max(a, b), {}};
      for (int c = 0; c < history_doubles_; ++c) s.spring[c] = sign * h[c];
      springs.push_back(s);
    }
  std::sort(springs.begin(), springs.end());
  return springs;
}

void NeighbourList::adopt_new_list(const Particles& p) {
  start_.swap(new_start_);
  partner_.swap(new_partner_);
  history_.swap(new_history_);
  ref_pos_ = p.pos;
  old_of_new_.clear();  // the list is of the elements' order now
}

void NeighbourList::list_pairs(const Particles& p, int rows) {
  const int n = static_cast<int>(p.size());
  rows = static_cast<int>(p.first(rows));
  ++builds_;
  new_start_.assign(n + 1, 0);
  new_partner_.clear();
  if (n == 0) return;

  // Cell grid over the bounding box, cells as large as the longest pair cutoff.
  double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
  double r_max = 0;
  for (int i = 0; i < n; ++i) {
    for (int k = 0; k < 3; ++k) {
      lo[k] = std::min(lo[k], p.pos[3 * i + k]);
      hi[k] = std::max(hi[k], p.pos[3 * i + k]);
    }
    r_max = std::max(r_max, p.radius[i]);
  }
  // Cells of at least the longest pair cutoff, and no more than a few per particle: elements
  // strewn over a wide flask would otherwise ask for a grid of gigabytes. The list is the same for
  // any cell size (each row's partners are sorted).
  const double cutoff = 2 * r_max + extra_range_m_ + skin_m_;
  const double volume = (hi[0] - lo[0] + cutoff) * (hi[1] - lo[1] + cutoff) * (hi[2] - lo[2] + cutoff);
  const double cell = std::max(cutoff, std::cbrt(volume / (8.0 * n + 4096)));
  // The cells numbered in the particles' own order (spatial_sort.hpp: slowest axis first), so that
  // the rows, which come in that order, go through the grid's arrays (tens of MB at 10^6
  // elements) nearly in turn; in x, y, z order a wide bed's next row was a plane of cells away.
  const std::array<int, 3> axes = longest_first({hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]});
  int dims[3];  // along axes[0], axes[1], axes[2]
  for (int m = 0; m < 3; ++m)
    dims[m] = std::max(1, std::min(1024, static_cast<int>((hi[axes[m]] - lo[axes[m]]) / cell) + 1));
  const int cells = dims[0] * dims[1] * dims[2];
  auto cell_coord = [&](int i, int m) {
    const int k = axes[m];
    return std::min(dims[m] - 1, static_cast<int>((p.pos[3 * i + k] - lo[k]) / cell));
  };
  cell_of_.resize(n);
  cell_start_.assign(cells + 1, 0);
  for (int i = 0; i < n; ++i) {
    cell_of_[i] = (cell_coord(i, 0) * dims[1] + cell_coord(i, 1)) * dims[2] + cell_coord(i, 2);
    ++cell_start_[cell_of_[i] + 1];
  }
  std::partial_sum(cell_start_.begin(), cell_start_.end(), cell_start_.begin());
  order_.resize(n);
  {
    std::vector<int> fill(cell_start_.begin(), cell_start_.end() - 1);
    for (int i = 0; i < n; ++i) order_[fill[cell_of_[i]]++] = i;
  }
  // The candidates' positions and radii in the grid's order: a run of cells then reads them in
  // turn instead of gathering them by the particle indices in order_ (only the kept index is read
  // from it). The 10^4 and 10^6 fills took 0.98 of their time; a vector loop for the distances
  // before a scalar one keeping the partners took 1.04: the runs are short.
  cand_x_.resize(n);
  cand_y_.resize(n);
  cand_z_.resize(n);
  cand_r_.resize(n);
  for (int s = 0; s < n; ++s) {
    const std::size_t j = order_[s];
    cand_x_[s] = p.pos[3 * j];
    cand_y_[s] = p.pos[3 * j + 1];
    cand_z_[s] = p.pos[3 * j + 2];
    cand_r_[s] = p.radius[j];
  }

  // The rows in contiguous ranges, one a thread (each row is its own: the list is the same for any
  // thread count), each range's partners in a buffer of its own, then one after the other.
  // A row looks at its cell's and the 26 neighbours' particles: along the fastest axis three cells
  // are one run of `order_`, so nine runs. Every particle of a run is measured and kept without a
  // branch, its slot taken only if it is kept: whether the partner's index is above the row's is a
  // coin toss, which as a branch the predictor lost about every other time (the 10^6 fill's rows
  // have some 80 candidates each; its steps took 0.89 of their time without the branch).
  const double skin_range = extra_range_m_ + skin_m_;
  const double *x = cand_x_.data(), *y = cand_y_.data(), *z = cand_z_.data(), *r = cand_r_.data();
  const int threads = list_threads(rows);
  row_parts_.resize(threads);
#pragma omp parallel num_threads(threads)
  {
    const int t = omp_get_thread_num();
    std::vector<int>& out = row_parts_[t];
    std::size_t kept = 0;  // of out's slots
    for (int i = static_cast<int>(static_cast<long>(rows) * t / threads);
         i < static_cast<int>(static_cast<long>(rows) * (t + 1) / threads); ++i) {
      const std::size_t row_begin = kept;
      const int c0 = cell_coord(i, 0), c1 = cell_coord(i, 1), c2 = cell_coord(i, 2);
      const double xi = p.pos[3 * static_cast<std::size_t>(i)], yi = p.pos[3 * static_cast<std::size_t>(i) + 1],
                   zi = p.pos[3 * static_cast<std::size_t>(i) + 2];
      const double ri = p.radius[i];
      const int q2_lo = std::max(0, c2 - 1), q2_hi = std::min(dims[2] - 1, c2 + 1);
      for (int q0 = std::max(0, c0 - 1); q0 <= std::min(dims[0] - 1, c0 + 1); ++q0)
        for (int q1 = std::max(0, c1 - 1); q1 <= std::min(dims[1] - 1, c1 + 1); ++q1) {
          const int run = (q0 * dims[1] + q1) * dims[2];
          // A cell's particles are in index order, its last the highest: a run's first cells whose
          // particles all come before row i hold none of its partners (j > i) and are skipped. The
          // particles being sorted in space, that is most of the plane of cells behind the row's
          // (the 10^4 fill took 0.95 of its time, the dense 10^5 stretch 0.97). Looking further
          // into the first cell kept, by a binary search, cost more than it saved (1.05).
          int c_first = run + q2_lo;
          while (c_first <= run + q2_hi &&
                 (cell_start_[c_first + 1] == cell_start_[c_first] || order_[cell_start_[c_first + 1] - 1] <= i))
            ++c_first;
          const int s_begin = cell_start_[c_first], s_end = cell_start_[run + q2_hi + 1];
          if (kept + (s_end - s_begin) > out.size()) out.resize(std::max(2 * out.size(), kept + (s_end - s_begin)));
          int* slot = out.data();
          for (int s = s_begin; s < s_end; ++s) {
            const int j = order_[s];
            const double dx = x[s] - xi, dy = y[s] - yi, dz = z[s] - zi;
            const double cut = ri + r[s] + skin_range;
            slot[kept] = j;
            kept += (j > i) & (dx * dx + dy * dy + dz * dz < cut * cut);
          }
        }
      std::sort(out.begin() + row_begin, out.begin() + kept);
      new_start_[i + 1] = static_cast<int>(kept - row_begin);  // the row's length, for now
    }
    out.resize(kept);
  }
  std::partial_sum(new_start_.begin(), new_start_.begin() + rows + 1, new_start_.begin());
  std::fill(new_start_.begin() + rows + 1, new_start_.end(), new_start_[rows]);
  new_partner_.resize(new_start_[rows]);
  auto at = new_partner_.begin();
  for (const std::vector<int>& part : row_parts_) at = std::copy(part.begin(), part.end(), at);
}

std::vector<std::pair<int, int>> brute_force_pairs(const Particles& p, double extra_range_m) {
  std::vector<std::pair<int, int>> pairs;
  const int n = static_cast<int>(p.size());
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j) {
      const double d = (p.x(j) - p.x(i)).norm();
      if (d < p.radius[i] + p.radius[j] + extra_range_m) pairs.emplace_back(i, j);
    }
  return pairs;
}

}  // namespace gsdem
