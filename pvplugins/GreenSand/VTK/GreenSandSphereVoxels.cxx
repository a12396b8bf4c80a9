#include "GreenSandSphereVoxels.h"

#include <algorithm>
#include <cmath>

namespace greensand
{
SphereColumns::SphereColumns(int n)
{
  n = std::max(n, 2);
  const double s = 2.0 / n;
  double sampled = 0;
  for (int j = 0; j < n; ++j)
  {
    for (int i = 0; i < n; ++i)
    {
      const double u = -1.0 + (i + 0.5) * s, v = -1.0 + (j + 0.5) * s;
      const double q = 1.0 - u * u - v * v;
      if (q > 0)
      {
        this->U.push_back(u);
        this->V.push_back(v);
        this->H.push_back(std::sqrt(q));
        sampled += 2.0 * std::sqrt(q) * s * s;
      }
    }
  }
  // Midpoint sampling misses part of the rim; rescale so a whole sphere is exact.
  this->Weight = s * s * (4.0 * M_PI / 3.0) / sampled;
}

void SphereColumns::Deposit(const VoxelGrid& g, const double c[3], double R, double* vol) const
{
  const int nx = g.Dims[0], ny = g.Dims[1], nz = g.Dims[2];
  const double zmin = g.Origin[2], zmax = g.Origin[2] + nz * g.Spacing[2];
  const double lo = c[2] - R, hi = c[2] + R;
  if (hi <= zmin || lo >= zmax)
  {
    return;
  }
  const double w = this->Weight * R * R;
  const double ix0 = (c[0] - g.Origin[0]) / g.Spacing[0], sx = R / g.Spacing[0];
  const double iy0 = (c[1] - g.Origin[1]) / g.Spacing[1], sy = R / g.Spacing[1];
  const double dz = g.Spacing[2];
  const size_t m = this->U.size();
  for (size_t k = 0; k < m; ++k)
  {
    const int ix = static_cast<int>(std::floor(ix0 + sx * this->U[k]));
    const int iy = static_cast<int>(std::floor(iy0 + sy * this->V[k]));
    if (ix < 0 || ix >= nx || iy < 0 || iy >= ny)
    {
      continue;
    }
    const double za = std::max(c[2] - R * this->H[k], zmin);
    const double zb = std::min(c[2] + R * this->H[k], zmax);
    if (zb <= za)
    {
      continue;
    }
    double* column = vol + (static_cast<long long>(iy) * nx + ix);
    const long long layer = static_cast<long long>(nx) * ny;
    int iz = std::min(static_cast<int>((za - zmin) / dz), nz - 1);
    double z = za;
    while (z < zb && iz < nz)
    {
      const double top = std::min(zmin + (iz + 1) * dz, zb);
      if (top > z) // guards the round-off of the first layer index
      {
        column[iz * layer] += (top - z) * w;
        z = top;
      }
      ++iz;
    }
  }
}

double SlabVolume(double zc, double R, double a, double b)
{
  // Cap volume below height z: V(t) = pi t^2 (3R - t) / 3, with t = z - (zc - R) in [0, 2R].
  auto below = [zc, R](double z) {
    const double t = std::min(std::max(z - (zc - R), 0.0), 2.0 * R);
    return M_PI * t * t * (3.0 * R - t) / 3.0;
  };
  return b > a ? below(b) - below(a) : 0.0;
}
}
