#include "GreenSandSphereVoxels.h"

#include <algorithm>
#include <cmath>

namespace greensand
{
SphereColumns::SphereColumns(int n)
{
  n = std::max(n, 2);
  this->N = n;
  const double s = 2.0 / n;
  double sampled = 0;
  for (int j = 0; j < n; ++j)
  {
    this->RowStart.push_back(static_cast<int>(this->H.size()));
    for (int i = 0; i < n; ++i)
    {
      const double u = -1.0 + (i + 0.5) * s, v = -1.0 + (j + 0.5) * s;
      const double q = 1.0 - u * u - v * v;
      if (q > 0)
      {
        this->I.push_back(i);
        this->J.push_back(j);
        this->H.push_back(std::sqrt(q));
        sampled += 2.0 * std::sqrt(q) * s * s;
      }
    }
  }
  this->RowStart.push_back(static_cast<int>(this->H.size()));
  // Midpoint sampling misses part of the rim; rescale so a whole sphere is exact.
  this->Weight = s * s * (4.0 * M_PI / 3.0) / sampled;
}

namespace
{
// The voxels that column strip [lo, hi) of a sphere overlaps along one axis (voxel units).
// The filter keeps columns no wider than a voxel, so a strip meets at most two voxels; up to
// four are kept for direct callers. No initialiser: this sits on the stack for every sphere.
struct Strip
{
  int First, Count;
  double W[4]; // share of the strip in voxel First + c
};

void Overlap(double lo, double hi, int cells, Strip& s)
{
  s.Count = 0;
  const int a = std::max(0, static_cast<int>(std::floor(lo)));
  const int b = std::min(cells - 1, static_cast<int>(std::floor(hi)));
  s.First = a;
  for (int c = a; c <= b && s.Count < 4; ++c)
  {
    s.W[s.Count++] = (std::min(hi, c + 1.0) - std::max(lo, static_cast<double>(c))) / (hi - lo);
  }
}

// The usual case, NL <= 8 voxel layers and strips meeting at most two voxels, row by row:
// along a row the columns fall in one x voxel (or straddle the next one), so their volumes
// are summed in registers and written once per voxel and row instead of once per column
// (the repeated read-modify-write of one voxel was the cost of the plain loop).
template <int NL>
void DepositRows(const Strip* xs, const Strip* ys, const int* rowStart, const int* colI,
  const double* H, int n, const double* bounds, double R, double w, int ny, int nz, int k0,
  double* vol)
{
  for (int j = 0; j < n; ++j)
  {
    const Strip& sy = ys[j];
    if (sy.Count == 0 || rowStart[j] == rowStart[j + 1])
    {
      continue;
    }
    double cur[NL] = {}, next[NL] = {}; // volumes of voxel `cell` and of `cell + 1`
    int cell = -1;
    auto flush = [&](int cx, double* acc) {
      for (int b = 0; b < sy.Count; ++b)
      {
        double* column = vol + (static_cast<long long>(cx) * ny + sy.First + b) * nz + k0;
        const double f = sy.W[b] * w;
        for (int l = 0; l < NL; ++l)
        {
          column[l] += acc[l] * f;
        }
      }
      for (int l = 0; l < NL; ++l)
      {
        acc[l] = 0;
      }
    };
    // `next` is written only when a strip reached into that voxel (which then exists).
    auto flushNext = [&](int cx) {
      bool any = false;
      for (int l = 0; l < NL; ++l)
      {
        any = any || next[l] != 0;
      }
      if (any)
      {
        flush(cx, next);
      }
    };
    for (int k = rowStart[j]; k < rowStart[j + 1]; ++k)
    {
      const Strip& sx = xs[colI[k]];
      if (sx.Count == 0)
      {
        continue; // outside the grid in x
      }
      if (sx.First != cell)
      {
        if (cell >= 0)
        {
          flush(cell, cur);
          if (sx.First == cell + 1)
          {
            std::swap(cur, next); // the straddled voxel is the new current one
          }
          else
          {
            flushNext(cell + 1);
          }
        }
        cell = sx.First;
      }
      const double hk = R * H[k];
      for (int l = 0; l < NL; ++l)
      {
        const double seg = std::max(0.0, std::min(hk, bounds[l + 1]) - std::max(-hk, bounds[l]));
        cur[l] += seg * sx.W[0];
        if (sx.Count > 1)
        {
          next[l] += seg * sx.W[1];
        }
      }
    }
    if (cell >= 0)
    {
      flush(cell, cur);
      flushNext(cell + 1);
    }
  }
}
}

void SphereColumns::Deposit(const VoxelGrid& g, const double c[3], double R, double* vol) const
{
  const int nx = g.Dims[0], ny = g.Dims[1], nz = g.Dims[2];
  const double zmin = g.Origin[2], zmax = g.Origin[2] + nz * g.Spacing[2];
  if (c[2] + R <= zmin || c[2] - R >= zmax)
  {
    return;
  }
  // The column strips are the same for every row (x) and every column (y) of the sphere:
  // find their voxels and shares once. A strip cut by a voxel face is shared in proportion
  // to its width on each side (the chord is taken as constant across the column).
  const int n = this->N;
  Strip xs[256], ys[256];
  const double wx = 2.0 * R / n / g.Spacing[0], wy = 2.0 * R / n / g.Spacing[1];
  const double x0 = (c[0] - R - g.Origin[0]) / g.Spacing[0];
  const double y0 = (c[1] - R - g.Origin[1]) / g.Spacing[1];
  for (int i = 0; i < n; ++i)
  {
    Overlap(x0 + i * wx, x0 + (i + 1) * wx, nx, xs[i]);
    Overlap(y0 + i * wy, y0 + (i + 1) * wy, ny, ys[i]);
  }
  const double w = this->Weight * R * R;
  // The voxel layers the sphere spans, as bounds relative to its centre: each column's chord
  // [-R h, R h] is then cut by a few min/max, with no division in the column loop.
  const double dz = g.Spacing[2];
  const int k0 = std::max(0, std::min(nz - 1, static_cast<int>(std::floor((c[2] - R - zmin) / dz))));
  const int k1 = std::max(0, std::min(nz - 1, static_cast<int>(std::floor((c[2] + R - zmin) / dz))));
  const int nl = k1 - k0 + 1;
  // Stack buffers for the usual few layers; the heap only for spheres spanning many voxels.
  double stackBuffer[2 * 64 + 1];
  std::vector<double> heapBuffer;
  double* bounds = stackBuffer;
  if (nl > 64)
  {
    heapBuffer.resize(2 * static_cast<size_t>(nl) + 1);
    bounds = heapBuffer.data();
  }
  double* seg = bounds + nl + 1;

  for (int l = 0; l <= nl; ++l)
  {
    bounds[l] = zmin + (k0 + l) * dz - c[2];
  }
  bounds[0] = std::max(bounds[0], zmin - c[2]);
  bounds[nl] = std::min(bounds[nl], zmax - c[2]);

  bool narrow = true; // every strip within two voxels: the row-wise fast path applies
  for (int i = 0; i < n && narrow; ++i)
  {
    narrow = xs[i].Count <= 2 && ys[i].Count <= 2;
  }
  if (narrow && nl <= 8)
  {
    const int* rs = this->RowStart.data();
    const int* ci = this->I.data();
    const double* h = this->H.data();
    switch (nl)
    {
      case 1:
        DepositRows<1>(xs, ys, rs, ci, h, n, bounds, R, w, ny, nz, k0, vol);
        return;
      case 2:
        DepositRows<2>(xs, ys, rs, ci, h, n, bounds, R, w, ny, nz, k0, vol);
        return;
      case 3:
        DepositRows<3>(xs, ys, rs, ci, h, n, bounds, R, w, ny, nz, k0, vol);
        return;
      case 4:
        DepositRows<4>(xs, ys, rs, ci, h, n, bounds, R, w, ny, nz, k0, vol);
        return;
      case 5:
        DepositRows<5>(xs, ys, rs, ci, h, n, bounds, R, w, ny, nz, k0, vol);
        return;
      case 6:
        DepositRows<6>(xs, ys, rs, ci, h, n, bounds, R, w, ny, nz, k0, vol);
        return;
      case 7:
        DepositRows<7>(xs, ys, rs, ci, h, n, bounds, R, w, ny, nz, k0, vol);
        return;
      default:
        DepositRows<8>(xs, ys, rs, ci, h, n, bounds, R, w, ny, nz, k0, vol);
        return;
    }
  }
  const size_t m = this->H.size();
  for (size_t k = 0; k < m; ++k)
  {
    const Strip& sx = xs[this->I[k]];
    const Strip& sy = ys[this->J[k]];
    if (sx.Count == 0 || sy.Count == 0)
    {
      continue; // outside the grid in x or y
    }
    // Exact split of the chord between the voxel layers it crosses.
    const double hk = R * this->H[k];
    for (int l = 0; l < nl; ++l)
    {
      seg[l] = std::max(0.0, std::min(hk, bounds[l + 1]) - std::max(-hk, bounds[l])) * w;
    }
    for (int b = 0; b < sy.Count; ++b)
    {
      for (int a = 0; a < sx.Count; ++a)
      {
        const double share = sx.W[a] * sy.W[b];
        double* column =
          vol + (static_cast<long long>(sx.First + a) * ny + sy.First + b) * nz + k0;
        for (int l = 0; l < nl; ++l)
        {
          column[l] += seg[l] * share;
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
