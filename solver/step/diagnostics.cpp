#include "step/diagnostics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <unordered_map>
#include <utility>

namespace gsdem {

double solid_volume_m3(const Particles& p, int count) {
  double v = 0;
  for (std::size_t i = 0; i < p.first(count); ++i) v += 4.0 / 3.0 * M_PI * p.radius[i] * p.radius[i] * p.radius[i];
  return v;
}

double bed_top_m(const Particles& p, int count) {
  double top = 0;
  for (std::size_t i = 0; i < p.first(count); ++i) top = std::max(top, p.pos[3 * i + 2] + p.radius[i]);
  return top;
}

double probe_grid_spacing_m(const Flask& f, double probe_spacing_m) {
  // At most kMaxProbes points (80 MB): a flask of square metres is probed more coarsely.
  constexpr double kMaxProbes = 1e7;
  const Eigen::Vector2d half_size = footprint_half_size_m(f);
  return std::max(probe_spacing_m, std::sqrt(4 * half_size.x() * half_size.y() / kMaxProbes));
}

double bed_surface_m(const Particles& p, const Flask& f, double probe_spacing_m, const RankExchange* ranks) {
  // Probe points at the centres of the cells of a grid centred on the axis, kept when inside the
  // flask; each element raises the points under it to the top of its sphere there.
  const Eigen::Vector2d half_size = footprint_half_size_m(f);
  const double h = probe_grid_spacing_m(f, probe_spacing_m);
  const int half_x = static_cast<int>(std::ceil(half_size.x() / h)), half_y = static_cast<int>(std::ceil(half_size.y() / h));
  const int side_x = 2 * half_x, side_y = 2 * half_y;
  auto coord = [&](int k, int half) { return (k - half + 0.5) * h; };
  std::vector<double> top(static_cast<std::size_t>(side_x) * side_y, 0.0);
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double x = p.pos[3 * i], y = p.pos[3 * i + 1], z = p.pos[3 * i + 2], r = p.radius[i];
    const int kx0 = std::max(0, static_cast<int>(std::floor((x - r) / h)) + half_x);
    const int kx1 = std::min(side_x - 1, static_cast<int>(std::floor((x + r) / h)) + half_x);
    const int ky0 = std::max(0, static_cast<int>(std::floor((y - r) / h)) + half_y);
    const int ky1 = std::min(side_y - 1, static_cast<int>(std::floor((y + r) / h)) + half_y);
    for (int ky = ky0; ky <= ky1; ++ky)
      for (int kx = kx0; kx <= kx1; ++kx) {
        const double dx = coord(kx, half_x) - x, dy = coord(ky, half_y) - y, d2 = r * r - dx * dx - dy * dy;
        if (d2 <= 0) continue;
        double& t = top[static_cast<std::size_t>(ky) * side_x + kx];
        t = std::max(t, z + std::sqrt(d2));
      }
  }
  if (ranks) ranks->max(top);
  double sum = 0;
  long points = 0;
  for (int ky = 0; ky < side_y; ++ky)
    for (int kx = 0; kx < side_x; ++kx)
      if (inside_footprint(f, coord(kx, half_x), coord(ky, half_y), 0)) {
        sum += top[static_cast<std::size_t>(ky) * side_x + kx];
        ++points;
      }
  return points ? sum / points : 0.0;
}

double surface_probe_spacing_m(const Particles& p) {
  double r_min = std::numeric_limits<double>::infinity();
  for (double r : p.radius) r_min = std::min(r_min, r);
  return p.size() ? r_min / 4 : 1e-3;
}

double void_fraction(const Particles& p, const Flask& f, double height_m, double pattern_volume_m3) {
  return void_fraction(solid_volume_m3(p), f, height_m, pattern_volume_m3);
}

double void_fraction(double solid_volume_m3, const Flask& f, double height_m, double pattern_volume_m3) {
  return 1 - solid_volume_m3 / (cross_section_m2(f) * height_m - pattern_volume_m3);
}

double kinetic_energy_J(const Particles& p, int count) {
  double e = 0;
  for (std::size_t i = 0; i < p.first(count); ++i) {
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

void assign_layers(Particles& p, int owned, int layers, const RankExchange& ranks) {
  std::vector<double> mine;
  for (int i = 0; i < owned; ++i) mine.insert(mine.end(), {p.pos[3 * i + 2], static_cast<double>(p.id[i])});
  const std::vector<double> all = ranks.gather(mine);  // height, id of every element
  std::vector<std::pair<double, std::int64_t>> order;
  for (std::size_t k = 0; k + 1 < all.size(); k += 2) order.emplace_back(all[k], static_cast<std::int64_t>(all[k + 1]));
  std::sort(order.begin(), order.end());
  std::unordered_map<std::int64_t, std::size_t> rank_of;
  for (int i = 0; i < owned; ++i) rank_of.emplace(p.id[i], 0);
  for (std::size_t r = 0; r < order.size(); ++r) {
    const auto it = rank_of.find(order[r].second);
    if (it != rank_of.end()) it->second = r;
  }
  const std::size_t n = order.size();
  for (int i = 0; i < owned; ++i) p.layer[i] = static_cast<int>(rank_of[p.id[i]] * layers / n);
}

}  // namespace gsdem
