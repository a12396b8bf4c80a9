// Sphere volume deposited on a voxel grid, and exact slab volumes of a sphere.
//
// Method ("converged column sampling"): a sphere's footprint in x-y is cut into an n x n grid
// of square columns of side 2R/n; each column's chord through the sphere is exact in z, so it is
// split exactly between the voxel layers it crosses, and a column cut by an x or y voxel face is
// shared between the voxels in proportion to its area on each side. The column weights are
// normalised once (per n) so that the columns of a sphere add up to exactly 4/3 pi R^3: the grid
// total is exact (to round-off) for spheres inside the grid. The remaining error is the volume
// put on the wrong side of a voxel face: below 0.3% of the sphere's volume at n = 16, 0.08% at
// n = 32, 0.013% at n = 64 (about 1/n^2; measured against exact caps in the plugin tests).
#ifndef GreenSandSphereVoxels_h
#define GreenSandSphereVoxels_h

#include <vector>

namespace greensand
{
struct VoxelGrid
{
  double Origin[3] = { 0, 0, 0 };
  double Spacing[3] = { 1, 1, 1 };
  int Dims[3] = { 1, 1, 1 }; // voxels (cells) along x, y, z
  long long Size() const { return static_cast<long long>(Dims[0]) * Dims[1] * Dims[2]; }
};

class SphereColumns
{
public:
  explicit SphereColumns(int samplesPerDiameter);
  // Adds the volume (m^3) of the sphere (centre c, radius R) to vol[iz + nz (iy + ny ix)]
  // (z fastest: a column's layers are contiguous in memory); parts outside the grid are
  // dropped. Columns should be no wider than a voxel (2R/n <= voxel edge): a column strip
  // then meets at most two voxels per axis (the filter raises n to ensure it).
  void Deposit(const VoxelGrid& g, const double c[3], double R, double* vol) const;

private:
  int N = 2;                   // columns per diameter (at most 256)
  std::vector<int> I, J;       // column indices of the columns inside the unit disk
  std::vector<double> H;       // their half chords on the unit sphere
  std::vector<int> RowStart;   // row j's columns are RowStart[j] .. RowStart[j + 1] - 1
  double Weight = 0;           // normalised column area on the unit sphere
};

// Exact volume (m^3) of the sphere (centre height zc, radius R) between heights a < b.
double SlabVolume(double zc, double R, double a, double b);
}

#endif
