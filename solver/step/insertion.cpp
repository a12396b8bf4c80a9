#include "step/insertion.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>
#include <stdexcept>
#include <string>

#include "contact/contact_table.hpp"

namespace gsdem {

void insert_random(Particles& p, const std::vector<ElementClass>& classes, double density_kg_per_m3,
                   const Flask& flask, double height_m, unsigned seed, double floor_m) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<int> order(classes.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return classes[a].diameter_m > classes[b].diameter_m; });

  double d_max = 0;
  for (const auto& c : classes) d_max = std::max(d_max, c.diameter_m);
  // A cell-linked grid of the placed spheres over the region (a candidate checks the 27 cells around
  // it): cells of the largest diameter, coarser when the region would need more than kMaxCells
  // (a tall, wide region of tiny elements). The test is exact either way: the same packing.
  constexpr double kMaxCells = 1 << 24;
  const Eigen::Vector2d half = footprint_half_size_m(flask);
  const double cell = std::max(d_max, std::cbrt(4 * half.x() * half.y() * height_m / kMaxCells));
  const int nx = std::max(1, static_cast<int>(std::ceil(2 * half.x() / cell)));
  const int ny = std::max(1, static_cast<int>(std::ceil(2 * half.y() / cell)));
  const int nz = std::max(1, static_cast<int>(std::ceil(height_m / cell)));
  const auto index = [&](double v, double origin, int n) {
    return std::clamp(static_cast<int>(std::floor((v - origin) / cell)), 0, n - 1);
  };
  std::vector<int> head(static_cast<std::size_t>(nx) * ny * nz, -1), next;  // next: per placed sphere
  const std::size_t first = p.size();
  std::int64_t next_id = static_cast<std::int64_t>(p.size());

  for (int c : order) {
    const ElementClass& ec = classes[c];
    const double r = ec.diameter_m / 2;
    const double room = flask.radius_m - r;  // the cylinder's
    const Eigen::Vector2d box_room = half - Eigen::Vector2d(r, r);
    const bool cylinder = flask.shape == FlaskShape::kCylinder;
    if ((cylinder ? room <= 0 : box_room.minCoeff() <= 0) || height_m - floor_m < 2 * r)
      throw std::runtime_error("insertion: elements of class " + std::to_string(c) + " (d = " +
                               std::to_string(ec.diameter_m) + " m) do not fit in the insertion region");
    const double m = element_mass_kg(ec, density_kg_per_m3);
    for (int k = 0; k < ec.count; ++k) {
      bool placed = false;
      for (int attempt = 0; attempt < 100000 && !placed; ++attempt) {
        // Uniform in the disc of radius `room` (or the box's footprint less r), uniform in height.
        Eigen::Vector3d x;
        if (cylinder) {
          const double rho = room * std::sqrt(unit(rng)), phi = 2 * M_PI * unit(rng);
          x = Eigen::Vector3d(rho * std::cos(phi), rho * std::sin(phi), floor_m + r + (height_m - floor_m - 2 * r) * unit(rng));
        } else {
          const double u = unit(rng), w = unit(rng);
          x = Eigen::Vector3d((2 * u - 1) * box_room.x(), (2 * w - 1) * box_room.y(),
                              floor_m + r + (height_m - floor_m - 2 * r) * unit(rng));
        }
        const int ix = index(x.x(), -half.x(), nx), iy = index(x.y(), -half.y(), ny), iz = index(x.z(), 0, nz);
        bool free = true;
        for (int z = std::max(0, iz - 1); z <= std::min(nz - 1, iz + 1) && free; ++z)
          for (int y = std::max(0, iy - 1); y <= std::min(ny - 1, iy + 1) && free; ++y)
            for (int xc = std::max(0, ix - 1); xc <= std::min(nx - 1, ix + 1) && free; ++xc)
              for (int j = head[(static_cast<std::size_t>(z) * ny + y) * nx + xc]; j >= 0; j = next[j - first]) {
                const double reach = r + p.radius[j];
                if ((p.x(j) - x).squaredNorm() < reach * reach) {
                  free = false;
                  break;
                }
              }
        if (!free) continue;
        int& cell_head = head[(static_cast<std::size_t>(iz) * ny + iy) * nx + ix];
        next.push_back(cell_head);
        cell_head = static_cast<int>(p.size());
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
