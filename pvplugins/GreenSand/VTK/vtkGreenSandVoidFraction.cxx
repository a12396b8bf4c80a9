#include "vtkGreenSandVoidFraction.h"

#include "GreenSandRanks.h"
#include "GreenSandSphereVoxels.h"
#include "GreenSandUtilities.h"

#include "vtkCellData.h"
#include "vtkDataObject.h"
#include "vtkDoubleArray.h"
#include "vtkExtentTranslator.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkTable.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#ifdef _OPENMP
#include <omp.h>
#endif

vtkStandardNewMacro(vtkGreenSandVoidFraction);

namespace
{
// The region the void fraction is measured in: a vertical cylinder around the z axis, or a box.
struct Region
{
  bool Cylinder = false;
  double R = 0;                          // cylinder radius (m)
  double B[6] = { 0, -1, 0, -1, 0, -1 }; // bounding box (m)

  bool ContainsXY(const double* p) const
  {
    if (this->Cylinder)
    {
      return p[0] * p[0] + p[1] * p[1] <= this->R * this->R;
    }
    return p[0] >= B[0] && p[0] <= B[1] && p[1] >= B[2] && p[1] <= B[3];
  }
  bool Contains(const double* p) const
  {
    return this->ContainsXY(p) && p[2] >= B[4] && p[2] <= B[5];
  }
  double Area() const
  {
    return this->Cylinder ? M_PI * R * R : (B[1] - B[0]) * (B[3] - B[2]);
  }
  double Excluded = 0; // m^3 of the region that is not the bed's (the patterns in the flask)
  double Volume() const { return this->Area() * (B[5] - B[4]) - this->Excluded; }
};

vtkSmartPointer<vtkDoubleArray> Scalar(const char* name, double v)
{
  auto a = vtkSmartPointer<vtkDoubleArray>::New();
  a->SetName(name);
  a->InsertNextValue(v);
  return a;
}

// Values every rank must measure alike, taken from the ranks that know them (NaN where a rank
// does not: one whose piece holds no particles, or not the walls).
void Agree(const greensand::Ranks& ranks, double* values, int count)
{
  const double unknown = -std::numeric_limits<double>::max();
  for (int k = 0; k < count; ++k)
  {
    values[k] = std::isnan(values[k]) ? unknown : values[k];
  }
  ranks.Max(values, count);
  for (int k = 0; k < count; ++k)
  {
    values[k] = values[k] == unknown ? std::numeric_limits<double>::quiet_NaN() : values[k];
  }
}

// The block of the voxel grid (point extent) a rank shows: the one ParaView asks of the rank's
// piece (VTK's block split). Every rank shows its own block, so that the pipeline, which runs the
// filter again on a rank whose image lacks the extent asked for, runs it on all ranks or none.
void RankBlock(const greensand::Ranks& ranks, const int dims[3], int block[6])
{
  int whole[6] = { 0, dims[0], 0, dims[1], 0, dims[2] };
  vtkNew<vtkExtentTranslator> split;
  split->PieceToExtentThreadSafe(
    ranks.Rank(), ranks.Count(), 0, whole, block, vtkExtentTranslator::BLOCK_MODE, 0);
}

// The voxels' solid volumes (m^3, z fastest, the whole grid) as the image's cells within `block`
// (a point extent): solid and void fraction.
void FillVoxels(vtkImageData* voxels, const greensand::VoxelGrid& g, const std::vector<double>& vol,
  int block[6])
{
  voxels->SetOrigin(g.Origin);
  voxels->SetSpacing(g.Spacing);
  voxels->SetExtent(block);
  const vtkIdType cells = voxels->GetNumberOfCells();
  vtkNew<vtkDoubleArray> sf;
  sf->SetName("solid_fraction");
  sf->SetNumberOfTuples(cells);
  vtkNew<vtkDoubleArray> vf;
  vf->SetName("void_fraction");
  vf->SetNumberOfTuples(cells);
  const double cell = g.Spacing[0] * g.Spacing[1] * g.Spacing[2];
  const int ny = g.Dims[1], nz = g.Dims[2];
  const vtkIdType mx = block[1] - block[0], my = block[3] - block[2];
  for (int ix = block[0]; ix < block[1]; ++ix)
  {
    for (int iy = block[2]; iy < block[3]; ++iy)
    {
      const double* column = &vol[(static_cast<size_t>(ix) * ny + iy) * nz];
      for (int iz = block[4]; iz < block[5]; ++iz)
      {
        // Deposit's z-fastest order to VTK's x-fastest cell order.
        const vtkIdType k = (ix - block[0]) + mx * ((iy - block[2]) + my * (iz - block[4]));
        sf->SetValue(k, column[iz] / cell);
        vf->SetValue(k, 1.0 - column[iz] / cell);
      }
    }
  }
  voxels->GetCellData()->AddArray(sf);
  voxels->GetCellData()->AddArray(vf);
  voxels->GetCellData()->SetActiveScalars("void_fraction");
}
}

vtkGreenSandVoidFraction::vtkGreenSandVoidFraction()
{
  this->SetNumberOfInputPorts(2);
  this->SetNumberOfOutputPorts(3);
  this->SetRadiusArrayName("radius");
}

vtkGreenSandVoidFraction::~vtkGreenSandVoidFraction()
{
  this->SetRadiusArrayName(nullptr);
}

int vtkGreenSandVoidFraction::FillInputPortInformation(int port, vtkInformation* info)
{
  if (port == 0)
  {
    // Any data object: a vtkPolyData or a composite (the run reader's multiblock); the
    // particles are found inside it by their radius array.
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkDataObject");
  }
  else
  {
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkDataObject");
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  }
  return 1;
}

int vtkGreenSandVoidFraction::FillOutputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkDataObject::DATA_TYPE_NAME(), port == 1 ? "vtkImageData" : "vtkTable");
  return 1;
}

void vtkGreenSandVoidFraction::VoxelCounts(int dims[3], bool& fromSize) const
{
  double len[3] = { 0, 0, 0 };
  fromSize = false;
  if (this->VoxelSize > 0 && this->RegionMode == CYLINDER && this->CylinderHeight > 0)
  {
    len[0] = len[1] = 2 * this->CylinderRadius;
    len[2] = this->CylinderHeight;
    fromSize = len[0] > 0;
  }
  else if (this->VoxelSize > 0 && this->RegionMode == BOX && this->Bounds[1] > this->Bounds[0] &&
    this->Bounds[3] > this->Bounds[2] && this->Bounds[5] > this->Bounds[4])
  {
    for (int a = 0; a < 3; ++a)
    {
      len[a] = this->Bounds[2 * a + 1] - this->Bounds[2 * a];
    }
    fromSize = true;
  }
  for (int a = 0; a < 3; ++a)
  {
    // Enough voxels of the requested size to cover the region (round-off tolerant).
    dims[a] = fromSize ? std::max(1, static_cast<int>(std::ceil(len[a] / this->VoxelSize - 1e-9)))
                       : std::max(1, this->Divisions[a]);
  }
}

int vtkGreenSandVoidFraction::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  // Downstream filters size their requests on the image's whole extent, before any data
  // exist: the voxel counts must follow from the properties (the geometry may come later).
  int dims[3];
  bool fromSize = false;
  this->VoxelCounts(dims, fromSize);
  const int extent[6] = { 0, dims[0], 0, dims[1], 0, dims[2] };
  outputVector->GetInformationObject(1)->Set(
    vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent, 6);
  return 1;
}

int vtkGreenSandVoidFraction::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkDataObject* input = vtkDataObject::GetData(inputVector[0]);
  vtkDataObject* wallsInput =
    inputVector[1]->GetNumberOfInformationObjects() ? vtkDataObject::GetData(inputVector[1]) : nullptr;
  vtkTable* global = vtkTable::GetData(outputVector, 0);
  vtkImageData* voxels = vtkImageData::GetData(outputVector, 1);
  vtkTable* profile = vtkTable::GetData(outputVector, 2);

  // On ranks each holds its piece of the bed: the sums below are over all of them, and a piece
  // without particles (more ranks than a run's pieces) takes part with none.
  const greensand::Ranks ranks;
  vtkPolyData* particles = greensand::FindParticles(input, this->RadiusArrayName);
  if (!ranks.Any(particles != nullptr))
  {
    vtkErrorMacro("No particles with a point-data array '"
      << (this->RadiusArrayName ? this->RadiusArrayName : "") << "' in the input.");
    return 0;
  }
  vtkNew<vtkPolyData> none;
  if (!particles)
  {
    auto* piece = vtkPolyData::SafeDownCast(input); // the run reader's empty piece: its field data
    particles = piece ? piece : none.Get();
  }
  // The tables, of the whole bed, are the first rank's (ParaView appends the ranks' rows when it
  // gathers them: the others give none).
  const bool first = ranks.Rank() == 0;
  vtkPolyData* walls = wallsInput ? greensand::FindWalls(wallsInput) : greensand::FindWalls(input);

  std::vector<double> x, r;
  greensand::FlattenPoints(particles, x);
  greensand::FlattenRadius(particles, this->RadiusArrayName, r);
  const vtkIdType n = static_cast<vtkIdType>(r.size());
  const long long total = ranks.Sum(static_cast<long long>(n));

  // Extent of the spheres themselves (the default box) and the top of the bed, over all ranks.
  double lo[3], hi[3];
  std::fill(lo, lo + 3, std::numeric_limits<double>::max());
  std::fill(hi, hi + 3, -std::numeric_limits<double>::max());
  for (vtkIdType i = 0; i < n; ++i)
  {
    for (int a = 0; a < 3; ++a)
    {
      lo[a] = std::min(lo[a], x[3 * i + a] - r[i]);
      hi[a] = std::max(hi[a], x[3 * i + a] + r[i]);
    }
  }
  ranks.Min(lo, 3);
  ranks.Max(hi, 3);
  double ext[6] = { 0, 0, 0, 0, 0, 0 };
  for (int a = 0; a < 3 && total > 0; ++a)
  {
    ext[2 * a] = lo[a];
    ext[2 * a + 1] = hi[a];
  }
  const double bedTop = ext[5];

  // Plate height and flask radius from the data: particles' field data first (the run reader
  // puts them there), then the walls.
  const double nan = std::numeric_limits<double>::quiet_NaN();
  double plateZ = greensand::FieldValue(particles->GetFieldData(), "plate_z_m", nan);
  double flaskR = greensand::FieldValue(particles->GetFieldData(), "flask_radius_m", nan);
  if (walls)
  {
    if (std::isnan(plateZ))
    {
      plateZ = greensand::FieldValue(walls->GetFieldData(), "plate_z_m", nan);
    }
    if (std::isnan(flaskR))
    {
      flaskR = greensand::FieldValue(walls->GetFieldData(), "flask_radius_m", nan);
    }
    if (std::isnan(flaskR) && walls->GetNumberOfPoints() > 0)
    {
      double wb[6];
      walls->GetBounds(wb);
      flaskR = 0.5 * std::min(wb[1] - wb[0], wb[3] - wb[2]);
    }
  }
  // A box flask (run.json's flask: shape box): its width along x and depth along y.
  vtkFieldData* fields = particles->GetFieldData();
  double known[] = { plateZ, flaskR, greensand::FieldValue(fields, "flask_width_m", nan),
    greensand::FieldValue(fields, "flask_depth_m", nan),
    greensand::FieldValue(fields, "flask_height_m", nan),
    greensand::FieldValue(fields, "pattern_volume_m3", nan) };
  Agree(ranks, known, 6);
  plateZ = known[0];
  flaskR = known[1];
  const double flaskW = known[2], flaskD = known[3];
  // No bed yet (the first outputs of a fill): up to the plate, else the flask's top.
  const double emptyTop = std::isnan(plateZ) ? (std::isnan(known[4]) ? 0.0 : known[4]) : plateZ;
  const double autoTop =
    total == 0 ? emptyTop : (std::isnan(plateZ) ? bedTop : std::min(plateZ, bedTop));

  Region region;
  if (this->RegionMode == AUTO && !std::isnan(flaskW) && !std::isnan(flaskD))
  {
    const double b[6] = { -flaskW / 2, flaskW / 2, -flaskD / 2, flaskD / 2, 0.0, autoTop };
    std::copy(b, b + 6, region.B);
  }
  else if (this->RegionMode == CYLINDER || (this->RegionMode == AUTO && !std::isnan(flaskR)))
  {
    region.Cylinder = true;
    region.R = this->RegionMode == CYLINDER ? this->CylinderRadius : flaskR;
    const double bottom = this->RegionMode == CYLINDER ? this->CylinderBottom : 0.0;
    const double top = (this->RegionMode == CYLINDER && this->CylinderHeight > 0)
      ? bottom + this->CylinderHeight
      : autoTop;
    const double b[6] = { -region.R, region.R, -region.R, region.R, bottom, top };
    std::copy(b, b + 6, region.B);
  }
  else
  {
    const bool userBox = this->RegionMode == BOX && this->Bounds[1] > this->Bounds[0] &&
      this->Bounds[3] > this->Bounds[2] && this->Bounds[5] > this->Bounds[4];
    std::copy(userBox ? this->Bounds : ext, (userBox ? this->Bounds : ext) + 6, region.B);
  }
  if (this->RegionMode == AUTO)
  {
    // The patterns standing in the flask take their volume from it, as the solver counts.
    region.Excluded = std::isnan(known[5]) ? 0.0 : known[5];
  }
  if (!(region.Volume() > 0))
  {
    if (total > 0)
    {
      vtkErrorMacro("The void-fraction region is empty (check the radius, height or bounds).");
      return 0;
    }
    // Nothing to measure yet: NaN values, an all-zero grid of the announced size.
    if (first)
    {
      global->AddColumn(Scalar("void_fraction", nan));
    }
    if (this->ComputeVoxels)
    {
      int dims[3];
      bool fromSize = false;
      this->VoxelCounts(dims, fromSize);
      int block[6];
      RankBlock(ranks, dims, block);
      voxels->SetExtent(block);
      vtkNew<vtkDoubleArray> sf;
      sf->SetName("solid_fraction");
      sf->SetNumberOfTuples(voxels->GetNumberOfCells());
      sf->Fill(0.0);
      voxels->GetCellData()->AddArray(sf);
    }
    return 1;
  }

  // (a) Global: spheres whose centre is inside the region, as the solver counts them.
  double solid = 0;
  vtkIdType inside = 0;
#pragma omp parallel for reduction(+ : solid, inside)
  for (vtkIdType i = 0; i < n; ++i)
  {
    if (region.Contains(&x[3 * i]))
    {
      solid += 4.0 / 3.0 * M_PI * r[i] * r[i] * r[i];
      ++inside;
    }
  }
  solid = ranks.Sum(solid);
  inside = static_cast<vtkIdType>(ranks.Sum(static_cast<long long>(inside)));
  const double regionVolume = region.Volume();
  const double voidFraction = 1.0 - solid / regionVolume;
  double time = nan;
  if (particles->GetInformation()->Has(vtkDataObject::DATA_TIME_STEP()))
  {
    time = particles->GetInformation()->Get(vtkDataObject::DATA_TIME_STEP());
  }
  else if (input->GetInformation()->Has(vtkDataObject::DATA_TIME_STEP()))
  {
    time = input->GetInformation()->Get(vtkDataObject::DATA_TIME_STEP());
  }
  Agree(ranks, &time, 1);

  vtkNew<vtkFieldData> fd;
  fd->AddArray(Scalar("void_fraction", voidFraction));
  fd->AddArray(Scalar("solid_volume_m3", solid));
  fd->AddArray(Scalar("region_volume_m3", regionVolume));
  fd->AddArray(Scalar("region_height_m", region.B[5] - region.B[4]));
  const double values[] = { time, voidFraction, 1.0 - voidFraction, solid, regionVolume,
    region.B[5] - region.B[4], region.Cylinder ? region.R : 0.0, static_cast<double>(inside) };
  const char* names[] = { "time_s", "void_fraction", "solid_fraction", "solid_volume_m3",
    "region_volume_m3", "region_height_m", "region_radius_m", "particles_in_region" };
  for (int k = 0; k < 8 && first; ++k)
  {
    global->AddColumn(Scalar(names[k], values[k]));
  }
  global->SetFieldData(fd);

  // (b) Voxels over the region's bounding box.
  if (this->ComputeVoxels)
  {
    greensand::VoxelGrid g;
    bool fromSize = false;
    this->VoxelCounts(g.Dims, fromSize);
    if (this->VoxelSize > 0 && !fromSize)
    {
      vtkWarningMacro("VoxelSize needs a Cylinder region with a height or a Box with bounds "
                      "(the voxel counts must be known before the data); using Divisions.");
    }
    double hmin = std::numeric_limits<double>::max();
    for (int a = 0; a < 3; ++a)
    {
      g.Origin[a] = region.B[2 * a];
      g.Spacing[a] = fromSize ? this->VoxelSize : (region.B[2 * a + 1] - region.B[2 * a]) / g.Dims[a];
      hmin = std::min(hmin, g.Spacing[a]);
    }
    const long long nv = g.Size();
    std::vector<double> vol(static_cast<size_t>(nv), 0.0);
    // Columns no wider than a voxel, so a column strip meets at most two voxels.
    const double rmax = ranks.Max(n > 0 ? *std::max_element(r.begin(), r.end()) : 0.0);
    const int samples = std::min(256, std::max(this->SamplesPerDiameter,
      static_cast<int>(std::ceil(2.0 * rmax / hmin))));
    greensand::SphereColumns columns(samples);
    // One private grid per thread (spheres next to each other write the same voxels), added
    // up in thread order so that the result does not depend on which thread finished first.
    int threads = 1;
#ifdef _OPENMP
    threads = omp_get_max_threads();
#endif
    std::vector<std::vector<double>> partial(static_cast<size_t>(threads - 1));
#pragma omp parallel num_threads(threads)
    {
      int tid = 0;
#ifdef _OPENMP
      tid = omp_get_thread_num();
#endif
      double* mine = vol.data();
      if (tid > 0)
      {
        partial[tid - 1].assign(static_cast<size_t>(nv), 0.0);
        mine = partial[tid - 1].data();
      }
#pragma omp for schedule(static)
      for (vtkIdType i = 0; i < n; ++i)
      {
        columns.Deposit(g, &x[3 * i], r[i], mine);
      }
    }
    for (const auto& p : partial)
    {
      for (long long k = 0; k < nv; ++k)
      {
        vol[k] += p[k];
      }
    }
    ranks.Sum(vol.data(), nv); // a sphere's volume lands in the voxels whatever piece holds it
    int block[6];
    RankBlock(ranks, g.Dims, block);
    FillVoxels(voxels, g, vol, block);
    voxels->SetFieldData(fd);
  }

  // (c) Height profile: exact slab volumes of the spheres centred in the cross-section.
  if (this->ComputeProfile)
  {
    const int ns = this->NumberOfSlices;
    const double z0 = region.B[4], dz = (region.B[5] - region.B[4]) / ns;
    std::vector<double> slab(static_cast<size_t>(ns), 0.0);
    for (vtkIdType i = 0; i < n; ++i)
    {
      const double* p = &x[3 * i];
      if (!region.ContainsXY(p))
      {
        continue;
      }
      const int k0 = std::max(0, static_cast<int>(std::floor((p[2] - r[i] - z0) / dz)));
      const int k1 = std::min(ns - 1, static_cast<int>(std::floor((p[2] + r[i] - z0) / dz)));
      for (int k = k0; k <= k1; ++k)
      {
        slab[k] += greensand::SlabVolume(p[2], r[i], z0 + k * dz, z0 + (k + 1) * dz);
      }
    }
    ranks.Sum(slab.data(), ns);
    const char* cols[] = { "z_m", "z_bottom_m", "z_top_m", "solid_fraction", "void_fraction" };
    std::vector<vtkSmartPointer<vtkDoubleArray>> arrays;
    for (const char* c : cols)
    {
      auto a = vtkSmartPointer<vtkDoubleArray>::New();
      a->SetName(c);
      a->SetNumberOfTuples(first ? ns : 0);
      arrays.push_back(a);
      profile->AddColumn(a);
    }
    const double sliceVolume = region.Area() * dz;
    for (int k = 0; k < (first ? ns : 0); ++k)
    {
      arrays[0]->SetValue(k, z0 + (k + 0.5) * dz);
      arrays[1]->SetValue(k, z0 + k * dz);
      arrays[2]->SetValue(k, z0 + (k + 1) * dz);
      arrays[3]->SetValue(k, slab[k] / sliceVolume);
      arrays[4]->SetValue(k, 1.0 - slab[k] / sliceVolume);
    }
    profile->SetFieldData(fd);
  }
  return 1;
}

void vtkGreenSandVoidFraction::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "RegionMode: " << this->RegionMode << "\n";
  os << indent << "CylinderRadius: " << this->CylinderRadius << "\n";
  os << indent << "CylinderBottom: " << this->CylinderBottom << "\n";
  os << indent << "CylinderHeight: " << this->CylinderHeight << "\n";
  os << indent << "VoxelSize: " << this->VoxelSize << "\n";
  os << indent << "Divisions: " << this->Divisions[0] << " " << this->Divisions[1] << " "
     << this->Divisions[2] << "\n";
  os << indent << "SamplesPerDiameter: " << this->SamplesPerDiameter << "\n";
  os << indent << "NumberOfSlices: " << this->NumberOfSlices << "\n";
}
