#include "step/diagnostics.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace gsdem {

double solid_volume_m3(const Particles& p) {
  double v = 0;
  for (double r : p.radius) v += 4.0 / 3.0 * M_PI * r * r * r;
  return v;
}

double bed_top_m(const Particles& p) {
  double top = 0;
  for (std::size_t i = 0; i < p.size(); ++i) top = std::max(top, p.pos[3 * i + 2] + p.radius[i]);
  return top;
}

double void_fraction(const Particles& p, const Flask& f, double height_m) {
  return 1 - solid_volume_m3(p) / (disc_area_m2(f) * height_m);
}

double kinetic_energy_J(const Particles& p) {
  double e = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double inertia = 1 / p.inv_inertia[i];
    e += 0.5 * p.mass[i] * p.v(i).squaredNorm() + 0.5 * inertia * p.w(i).squaredNorm();
  }
  return e;
}

void assign_layers(Particles& p, int layers) {
  std::vector<int> order(p.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return p.pos[3 * a + 2] < p.pos[3 * b + 2]; });
  const std::size_t n = p.size();
  for (std::size_t rank = 0; rank < n; ++rank)
    p.layer[order[rank]] = static_cast<int>(rank * layers / n);
}

}  // namespace gsdem
