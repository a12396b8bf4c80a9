#include "parallel/columns.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <string>

namespace gsdem {

double Column::distance_m(double x, double y) const {
  const double dx = std::max({x_lo - x, 0.0, x - x_hi});
  const double dy = std::max({y_lo - y, 0.0, y - y_hi});
  return std::hypot(dx, dy);
}

double Column::distance_m(const Column& other) const {
  const double dx = std::max({other.x_lo - x_hi, 0.0, x_lo - other.x_hi});
  const double dy = std::max({other.y_lo - y_hi, 0.0, y_lo - other.y_hi});
  return std::hypot(dx, dy);
}

std::vector<int> Columns::neighbours(int rank, double reach_m) const {
  std::vector<int> out;
  for (int r = 0; r < ranks(); ++r)
    if (r != rank && columns_[r].distance_m(columns_[rank]) < reach_m) out.push_back(r);
  return out;
}

Columns::Columns(const std::vector<double>& pos, const std::vector<std::int64_t>& id, int ranks)
    : Columns(pos, id, ranks, {}, {}) {}

Columns::Columns(const std::vector<double>& pos, const std::vector<std::int64_t>& id, int ranks,
                 const std::vector<double>& weight, const std::vector<double>& share) {
  columns_.resize(std::max(1, ranks));
  if (!share.empty() && static_cast<int>(share.size()) != this->ranks())
    throw std::logic_error("Columns: " + std::to_string(share.size()) + " shares for " +
                           std::to_string(this->ranks()) + " ranks");
  std::vector<int> elements(id.size());
  for (std::size_t i = 0; i < elements.size(); ++i) elements[i] = static_cast<int>(i);
  cut(elements, 0, static_cast<int>(elements.size()), 0, static_cast<int>(columns_.size()), Column{}, pos, id,
      weight.empty() ? nullptr : &weight, share.empty() ? std::vector<double>(columns_.size(), 1.0) : share);
}

void Columns::cut(std::vector<int>& elements, int begin, int end, int first_rank, int ranks, Column region,
                  const std::vector<double>& pos, const std::vector<std::int64_t>& id, const std::vector<double>* weight,
                  const std::vector<double>& share) {
  if (ranks == 1) {
    columns_[first_rank] = region;
    return;
  }
  // Across the wider extent of the region's elements (x for none).
  double lo[2] = {INFINITY, INFINITY}, hi[2] = {-INFINITY, -INFINITY};
  for (int k = begin; k < end; ++k)
    for (int a = 0; a < 2; ++a) {
      lo[a] = std::min(lo[a], pos[3 * elements[k] + a]);
      hi[a] = std::max(hi[a], pos[3 * elements[k] + a]);
    }
  const int axis = end > begin && hi[1] - lo[1] > hi[0] - lo[0] ? 1 : 0;
  const auto before = [&](int i, int j) {
    const double a = pos[3 * i + axis], b = pos[3 * j + axis];
    return a < b || (a == b && id[i] < id[j]);
  };
  // The first half of the ranks takes its share of the elements, rounded to the nearest (or of
  // their weight: the split nearest to it, in the order along the axis).
  const int first_ranks = ranks / 2;
  int split = begin + static_cast<int>((static_cast<long>(end - begin) * first_ranks + ranks / 2) / ranks);
  if (weight && end > begin) {
    std::sort(elements.begin() + begin, elements.begin() + end, before);
    double total = 0;
    for (int k = begin; k < end; ++k) total += (*weight)[elements[k]];
    const auto shares = [&](int from, int to) {
      return std::accumulate(share.begin() + from, share.begin() + to, 0.0);
    };
    const double first_weight =
        total * shares(first_rank, first_rank + first_ranks) / shares(first_rank, first_rank + ranks);
    double below = 0;
    split = begin;
    while (split < end && below + 0.5 * (*weight)[elements[split]] < first_weight)
      below += (*weight)[elements[split++]];
  }
  double at = 0;
  if (split > begin && split < end) {
    if (!weight) std::nth_element(elements.begin() + begin, elements.begin() + split, elements.begin() + end, before);
    double left_max = -INFINITY;
    for (int k = begin; k < split; ++k) left_max = std::max(left_max, pos[3 * elements[k] + axis]);
    at = 0.5 * (left_max + pos[3 * elements[split] + axis]);  // midway between the halves
  } else {
    // Too few elements to share: the middle of the elements, or anywhere inside the region (its
    // empty columns may be anywhere).
    const double r_lo = axis ? region.y_lo : region.x_lo, r_hi = axis ? region.y_hi : region.x_hi;
    if (end > begin) at = 0.5 * (lo[axis] + hi[axis]);
    else if (std::isfinite(r_lo) && std::isfinite(r_hi)) at = 0.5 * (r_lo + r_hi);
    else if (std::isfinite(r_lo)) at = r_lo + 1;
    else if (std::isfinite(r_hi)) at = r_hi - 1;
  }
  Column first = region, second = region;
  (axis ? first.y_hi : first.x_hi) = at;
  (axis ? second.y_lo : second.x_lo) = at;
  cut(elements, begin, split, first_rank, first_ranks, first, pos, id, weight, share);
  cut(elements, split, end, first_rank + first_ranks, ranks - first_ranks, second, pos, id, weight, share);
}

int Columns::owner(double x, double y) const {
  for (int r = 0; r < ranks(); ++r)
    if (columns_[r].contains(x, y)) return r;
  return 0;  // not reached: the columns tile the plane
}

std::vector<int> Columns::ghosts(int rank, const std::vector<double>& pos, double reach_m) const {
  std::vector<int> out;
  const Column& c = columns_[rank];
  for (std::size_t i = 0; 3 * i < pos.size(); ++i) {
    const double x = pos[3 * i], y = pos[3 * i + 1];
    if (!c.contains(x, y) && c.distance_m(x, y) < reach_m) out.push_back(static_cast<int>(i));
  }
  return out;
}

double ghost_reach_m(const Scene& scene, const ContactTable& table) {
  double d_max = 0;
  for (const ElementClass& c : scene.classes) d_max = std::max(d_max, c.diameter_m);
  return d_max + table.max_range_m() + scene.skin_m;
}

std::vector<RankLoad> rank_loads(const Columns& columns, const std::vector<double>& pos, double reach_m) {
  std::vector<RankLoad> loads(columns.ranks());
  for (std::size_t i = 0; 3 * i < pos.size(); ++i) ++loads[columns.owner(pos[3 * i], pos[3 * i + 1])].elements;
  for (int r = 0; r < columns.ranks(); ++r) loads[r].ghosts = static_cast<int>(columns.ghosts(r, pos, reach_m).size());
  return loads;
}

}  // namespace gsdem
