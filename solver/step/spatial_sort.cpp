#include "step/spatial_sort.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>

namespace gsdem {

std::vector<int> spatial_order(const Particles& p, double cell_m) {
  const std::size_t n = p.size();
  std::vector<std::int64_t> key(n);
  for (std::size_t i = 0; i < n; ++i) {
    // Offsets keep the (small, flask-sized) cell coordinates positive.
    const auto c = [&](int k) { return static_cast<std::int64_t>(std::floor(p.pos[3 * i + k] / cell_m)) + (1 << 20); };
    key[i] = (c(2) << 42) | (c(1) << 21) | c(0);
  }
  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return key[a] < key[b]; });
  return order;
}

}  // namespace gsdem
