#include "step/insertion.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>
#include <stdexcept>
#include <string>
#include <unordered_map>

#include "contact/contact_table.hpp"

namespace gsdem {

void insert_random(Particles& p, const std::vector<ElementClass>& classes, double density_kg_per_m3,
                   const Flask& flask, double height_m, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<int> order(classes.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return classes[a].diameter_m > classes[b].diameter_m; });

  double d_max = 0;
  for (const auto& c : classes) d_max = std::max(d_max, c.diameter_m);
  // Hash grid of placed spheres, cells of the largest diameter: a candidate checks 27 cells.
  const double cell = d_max;
  auto key = [&](const Eigen::Vector3d& x) {
    const long ix = static_cast<long>(std::floor((x.x() + flask.radius_m) / cell));
    const long iy = static_cast<long>(std::floor((x.y() + flask.radius_m) / cell));
    const long iz = static_cast<long>(std::floor(x.z() / cell));
    return (iz * 4096 + iy) * 4096 + ix;
  };
  std::unordered_map<long, std::vector<int>> grid;
  std::int64_t next_id = static_cast<std::int64_t>(p.size());

  for (int c : order) {
    const ElementClass& ec = classes[c];
    const double r = ec.diameter_m / 2;
    const double room = flask.radius_m - r;
    if (room <= 0 || height_m < 2 * r)
      throw std::runtime_error("insertion: elements of class " + std::to_string(c) + " (d = " +
                               std::to_string(ec.diameter_m) + " m) do not fit in the insertion region");
    const double m = element_mass_kg(ec, density_kg_per_m3);
    for (int k = 0; k < ec.count; ++k) {
      bool placed = false;
      for (int attempt = 0; attempt < 100000 && !placed; ++attempt) {
        // Uniform in the disc of radius `room`, uniform in height.
        const double rho = room * std::sqrt(unit(rng)), phi = 2 * M_PI * unit(rng);
        const Eigen::Vector3d x(rho * std::cos(phi), rho * std::sin(phi), r + (height_m - 2 * r) * unit(rng));
        bool free = true;
        for (int dz = -1; dz <= 1 && free; ++dz)
          for (int dy = -1; dy <= 1 && free; ++dy)
            for (int dx = -1; dx <= 1 && free; ++dx) {
              const auto it = grid.find(key(x + cell * Eigen::Vector3d(dx, dy, dz)));
              if (it == grid.end()) continue;
              for (int j : it->second) {
                const double reach = r + p.radius[j];
                if ((p.x(j) - x).squaredNorm() < reach * reach) {
                  free = false;
                  break;
                }
              }
            }
        if (!free) continue;
        grid[key(x)].push_back(static_cast<int>(p.size()));
        p.add(next_id++, c, r, ec.core_diameter_m / 2, m, x);
        placed = true;
      }
      if (!placed)
        throw std::runtime_error("insertion: no free place for element " + std::to_string(k + 1) + " of class " +
                                 std::to_string(c) + " after 100000 tries: the insertion region is too full "
                                 "(raise insertion.height_m)");
    }
  }
}

}  // namespace gsdem
