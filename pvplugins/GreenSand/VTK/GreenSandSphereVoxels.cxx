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
  this->Half = 0.5 * s;
}

void SphereColumns::Deposit(const VoxelGrid& g, const double c[3], double R, double* vol) const
{
  const int nx = g.Dims[0], ny = g.Dims[1], nz = g.Dims[2];
  const double zmin = g.Origin[2], zmax = g.Origin[2] + nz * g.Spacing[2];
  if (c[2] + R <= zmin || c[2] - R >= zmax)
  {
    return;
  }
  const double w = this->Weight * R * R;
  // Column centre and half width in voxel units.
  const double fx0 = (c[0] - g.Origin[0]) / g.Spacing[0], sx = R / g.Spacing[0];
  const double fy0 = (c[1] - g.Origin[1]) / g.Spacing[1], sy = R / g.Spacing[1];
  const double ax = this->Half * sx, ay = this->Half * sy;
  const double dz = g.Spacing[2];
  const long long layer = static_cast<long long>(nx) * ny;
  const size_t m = this->U.size();
  for (size_t k = 0; k < m; ++k)
  {
    const double za = std::max(c[2] - R * this->H[k], zmin);
    const double zb = std::min(c[2] + R * this->H[k], zmax);
    if (zb <= za)
    {
      continue;
    }
    // The column's square footprint is shared between the x-y voxels it overlaps in
    // proportion to the overlapped area (the chord is taken constant across the column).
    const double xl = fx0 + sx * this->U[k] - ax, xr = xl + 2 * ax;
    const double yl = fy0 + sy * this->V[k] - ay, yr = yl + 2 * ay;
    const int ix0 = std::max(0, static_cast<int>(std::floor(xl)));
    const int ix1 = std::min(nx - 1, static_cast<int>(std::floor(xr)));
    const int iy0 = std::max(0, static_cast<int>(std::floor(yl)));
    const int iy1 = std::min(ny - 1, static_cast<int>(std::floor(yr)));
    for (int iy = iy0; iy <= iy1; ++iy)
    {
      const double wy = (std::min(yr, iy + 1.0) - std::max(yl, static_cast<double>(iy))) / (yr - yl);
      for (int ix = ix0; ix <= ix1; ++ix)
      {
        const double wx = (std::min(xr, ix + 1.0) - std::max(xl, static_cast<double>(ix))) / (xr - xl);
        const double wk = w * wx * wy;
        if (wk <= 0)
        {
          continue;
        }
        double* column = vol + (static_cast<long long>(iy) * nx + ix);
        int iz = std::min(static_cast<int>((za - zmin) / dz), nz - 1);
        double z = za;
        while (z < zb && iz < nz)
        {
          const double top = std::min(zmin + (iz + 1) * dz, zb);
          if (top > z) // guards the round-off of the first layer index
          {
            column[iz * layer] += (top - z) * wk;
            z = top;
          }
          ++iz;
        }
      }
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
