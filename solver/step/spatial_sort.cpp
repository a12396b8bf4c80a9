#include "step/spatial_sort.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>

namespace gsdem {

namespace {
// A position's cell on axis k; offsets keep the (small, flask-sized) cell coordinates positive.
std::int64_t cell(const Particles& p, std::size_t i, int k, double cell_m) {
  return static_cast<std::int64_t>(std::floor(p.pos[3 * i + k] / cell_m)) + (1 << 20);
}
}  // namespace

std::array<int, 3> sort_axes(const Particles& p, double cell_m) {
  if (p.size() == 0) return {2, 1, 0};
  std::array<std::int64_t, 3> lo{INT64_MAX, INT64_MAX, INT64_MAX}, hi{INT64_MIN, INT64_MIN, INT64_MIN};
  for (std::size_t i = 0; i < p.size(); ++i)
    for (int k = 0; k < 3; ++k) {
      lo[k] = std::min(lo[k], cell(p, i, k, cell_m));
      hi[k] = std::max(hi[k], cell(p, i, k, cell_m));
    }
  return longest_first({static_cast<double>(hi[0] - lo[0]), static_cast<double>(hi[1] - lo[1]),
                        static_cast<double>(hi[2] - lo[2])});
}

std::array<int, 3> longest_first(const std::array<double, 3>& extent) {
  // The longest first (at equal lengths z, then y); the other two as y, x, z order them: the
  // paper's tall flask keeps z, y, x, and a wide bed's cells run along z, its shortest side.
  int first = 2;
  for (int k : {1, 0})
    if (extent[k] > extent[first]) first = k;
  std::array<int, 3> axes{first, 0, 0};
  int next = 1;
  for (int k : {1, 0, 2})
    if (k != first) axes[next++] = k;
  return axes;
}

std::vector<int> spatial_order(const Particles& p, double cell_m) {
  const std::size_t n = p.size();
  const std::array<int, 3> axes = sort_axes(p, cell_m);
  std::vector<std::int64_t> key(n);
  for (std::size_t i = 0; i < n; ++i)
    key[i] = (cell(p, i, axes[0], cell_m) << 42) | (cell(p, i, axes[1], cell_m) << 21) | cell(p, i, axes[2], cell_m);
  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return key[a] < key[b]; });
  return order;
}

}  // namespace gsdem
