// Void Fraction filter through VTK alone: the simple cubic lattice (solid fraction pi/6),
// the voxel split against exact cap volumes, the grid total against the sphere volumes,
// and the flask region read from field data.
#include "packings.h"

#include <vtkGreenSandVoidFraction.h>

#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkImageData.h>
#include <vtkInformation.h>
#include <vtkNew.h>
#include <vtkStreamingDemandDrivenPipeline.h>
#include <vtkTable.h>

#include <catch2/catch.hpp>

#include <cmath>
#include <random>

namespace
{
double Value(vtkTable* t, const char* col, vtkIdType row = 0)
{
  return t->GetColumnByName(col)->GetVariantValue(row).ToDouble();
}

double VoxelTotal(vtkImageData* img)
{
  auto* sf = img->GetCellData()->GetArray("solid_fraction");
  const double* h = img->GetSpacing();
  double sum = 0;
  for (vtkIdType k = 0; k < sf->GetNumberOfTuples(); ++k)
  {
    sum += sf->GetComponent(k, 0);
  }
  return sum * h[0] * h[1] * h[2];
}

// Exact volume of a sphere of radius R beyond a plane at distance d from its centre.
double Cap(double R, double d)
{
  const double h = R - d;
  return M_PI * h * h * (3 * R - h) / 3;
}
}

TEST_CASE("simple cubic lattice has solid fraction pi/6", "[plugin][voidfraction]")
{
  const int n = 10;
  const double r = 0.5e-3;
  auto sc = packings::SimpleCubic(n, r);
  vtkNew<vtkGreenSandVoidFraction> f;
  f->SetInputData(sc);
  f->SetDivisions(n, n, n); // one voxel per lattice cell of the box around the spheres
  f->SetNumberOfSlices(n);
  f->Update();
  // Global: the box around the spheres is exactly the lattice.
  auto* g = vtkTable::SafeDownCast(f->GetOutputDataObject(0));
  CHECK(Value(g, "void_fraction") == Approx(1 - M_PI / 6).epsilon(1e-12));
  CHECK(Value(g, "particles_in_region") == n * n * n);
  // Voxels: each holds one whole sphere.
  auto* img = vtkImageData::SafeDownCast(f->GetOutputDataObject(1));
  int dims[3];
  img->GetDimensions(dims);
  CHECK(dims[0] == n + 1);
  auto* sf = img->GetCellData()->GetArray("solid_fraction");
  for (vtkIdType k = 0; k < sf->GetNumberOfTuples(); ++k)
  {
    REQUIRE(sf->GetComponent(k, 0) == Approx(M_PI / 6).epsilon(1e-9));
  }
  // Profile: every layer of the lattice is a slice.
  auto* prof = vtkTable::SafeDownCast(f->GetOutputDataObject(2));
  REQUIRE(prof->GetNumberOfRows() == n);
  for (vtkIdType k = 0; k < n; ++k)
  {
    REQUIRE(Value(prof, "solid_fraction", k) == Approx(M_PI / 6).epsilon(1e-12));
  }
}

TEST_CASE("voxel split of one sphere against exact cap volumes", "[plugin][voidfraction]")
{
  const double R = 1.0;
  const double V = 4.0 / 3.0 * M_PI;
  for (double d : { 0.0, 0.3, 0.55, 0.7, 0.9 })
  {
    for (int axis = 0; axis < 3; ++axis)
    {
      // Two voxels of edge 4 side by side along `axis`, the shared face at distance d.
      std::array<double, 3> c = { 2.0, 2.0, 2.0 };
      c[axis] = 4.0 - d;
      auto pd = packings::Make({ c }, { R });
      double b[6] = { 0, 4, 0, 4, 0, 4 };
      b[2 * axis + 1] = 8;
      for (int n : { 16, 64 })
      {
        vtkNew<vtkGreenSandVoidFraction> f;
        f->SetInputData(pd);
        f->SetRegionMode(vtkGreenSandVoidFraction::BOX);
        f->SetBounds(b);
        f->SetVoxelSize(4.0);
        f->SetSamplesPerDiameter(n);
        f->Update();
        auto* img = vtkImageData::SafeDownCast(f->GetOutputDataObject(1));
        REQUIRE(img->GetNumberOfCells() == 2);
        const double beyond = img->GetCellData()->GetArray("solid_fraction")->GetComponent(1, 0) * 64;
        const double err = std::fabs(beyond - Cap(R, d)) / V;
        INFO("axis " << axis << " d " << d << " n " << n << " error " << err);
        CHECK(VoxelTotal(img) == Approx(V).epsilon(1e-12));
        if (d == 0.0)
        {
          CHECK(err < 1e-12); // the mid plane: exact by symmetry
        }
        else
        {
          CHECK(err < (n == 16 ? 0.003 : 0.0002)); // converges about as 1/n^2
        }
      }
    }
  }
}

TEST_CASE("voxel total equals the sphere volume in the grid within 0.5%", "[plugin][voidfraction]")
{
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> pos(0.002, 0.018), rad(0.3e-3, 0.9e-3);
  std::vector<std::array<double, 3>> c(4000);
  std::vector<double> r(c.size());
  double total = 0;
  for (size_t i = 0; i < c.size(); ++i)
  {
    c[i] = { pos(rng), pos(rng), pos(rng) };
    r[i] = rad(rng);
    total += 4.0 / 3.0 * M_PI * r[i] * r[i] * r[i];
  }
  vtkNew<vtkGreenSandVoidFraction> f;
  f->SetInputData(packings::Make(c, r));
  f->SetRegionMode(vtkGreenSandVoidFraction::BOX);
  const double b[6] = { 0, 0.02, 0, 0.02, 0, 0.02 };
  f->SetBounds(b);
  f->SetDivisions(37, 29, 41); // voxels not aligned with anything, not cubic
  f->Update();
  auto* img = vtkImageData::SafeDownCast(f->GetOutputDataObject(1));
  const double vox = VoxelTotal(img);
  CHECK(std::fabs(vox - total) / total < 0.005);
  CHECK(std::fabs(vox - total) / total < 1e-9); // in fact exact by construction
  auto* g = vtkTable::SafeDownCast(f->GetOutputDataObject(0));
  CHECK(Value(g, "solid_volume_m3") == Approx(total).epsilon(1e-12));
}

TEST_CASE("voxel size: cubic voxels over a given cylinder, extent known before the data",
  "[plugin][voidfraction]")
{
  auto sc = packings::SimpleCubic(4, 1e-3);
  vtkNew<vtkGreenSandVoidFraction> f;
  f->SetInputData(sc);
  f->SetRegionMode(vtkGreenSandVoidFraction::CYLINDER);
  f->SetCylinderRadius(0.01);
  f->SetCylinderHeight(0.0175);
  f->SetVoxelSize(0.002);
  f->UpdateInformation();
  const int* whole = f->GetOutputInformation(1)->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT());
  CHECK(whole[1] == 10);
  CHECK(whole[5] == 9); // ceil(17.5 / 2)
  f->Update();
  auto* img = vtkImageData::SafeDownCast(f->GetOutputDataObject(1));
  CHECK(img->GetSpacing()[2] == 0.002);
  CHECK(img->GetOrigin()[0] == -0.01);
  CHECK(img->GetNumberOfCells() == 10 * 10 * 9);
}

TEST_CASE("auto region: flask radius and plate from field data", "[plugin][voidfraction]")
{
  // A column of spheres in a flask of radius 5 mm; the plate at 8 mm, the bed top at 9 mm.
  std::vector<std::array<double, 3>> c;
  for (int k = 0; k < 9; ++k)
  {
    c.push_back({ 0.0, 0.0, (k + 0.5) * 1e-3 });
  }
  auto pd = packings::Make(c, std::vector<double>(c.size(), 0.5e-3));
  auto add = [&](const char* name, double v) {
    vtkNew<vtkDoubleArray> a;
    a->SetName(name);
    a->InsertNextValue(v);
    pd->GetFieldData()->AddArray(a);
  };
  add("flask_radius_m", 5e-3);
  add("plate_z_m", 8e-3);
  vtkNew<vtkGreenSandVoidFraction> f;
  f->SetInputData(pd);
  f->Update();
  auto* g = vtkTable::SafeDownCast(f->GetOutputDataObject(0));
  CHECK(Value(g, "region_radius_m") == Approx(5e-3));
  CHECK(Value(g, "region_height_m") == Approx(8e-3));
  CHECK(Value(g, "particles_in_region") == 8);
  const double solid = 8 * 4.0 / 3.0 * M_PI * std::pow(0.5e-3, 3);
  CHECK(Value(g, "void_fraction") == Approx(1 - solid / (M_PI * 25e-6 * 8e-3)).epsilon(1e-12));
}

TEST_CASE("no particles yet: NaN, not an error", "[plugin][voidfraction]")
{
  auto pd = packings::Make({}, {});
  vtkNew<vtkGreenSandVoidFraction> f;
  f->SetInputData(pd);
  f->Update();
  auto* g = vtkTable::SafeDownCast(f->GetOutputDataObject(0));
  CHECK(std::isnan(Value(g, "void_fraction")));
  // In a flask with the plate known, the region exists and holds no solid.
  vtkNew<vtkDoubleArray> radius, plate;
  radius->SetName("flask_radius_m");
  radius->InsertNextValue(0.025);
  plate->SetName("plate_z_m");
  plate->InsertNextValue(0.1);
  pd->GetFieldData()->AddArray(radius);
  pd->GetFieldData()->AddArray(plate);
  f->Modified();
  f->Update();
  g = vtkTable::SafeDownCast(f->GetOutputDataObject(0));
  CHECK(Value(g, "void_fraction") == 1.0);
  CHECK(Value(g, "region_height_m") == Approx(0.1));
}

TEST_CASE("sphere over many small voxels: total and halves exact", "[plugin][voidfraction]")
{
  // 14 voxels a side (14 layers: the general path) and 6 (6 layers: the row-wise path).
  for (const int m : { 14, 6 })
  {
    auto pd = packings::Make({ { 1.05, 1.05, 1.05 } }, { 1.0 });
    vtkNew<vtkGreenSandVoidFraction> f;
    f->SetInputData(pd);
    f->SetRegionMode(vtkGreenSandVoidFraction::BOX);
    const double b[6] = { 0, 2.1, 0, 2.1, 0, 2.1 };
    f->SetBounds(b);
    f->SetVoxelSize(2.1 / m);
    f->Update();
    auto* img = vtkImageData::SafeDownCast(f->GetOutputDataObject(1));
    REQUIRE(img->GetNumberOfCells() == m * m * m);
    auto* sf = img->GetCellData()->GetArray("solid_fraction");
    const double cell = std::pow(2.1 / m, 3);
    double total = 0, lowX = 0, lowY = 0, lowZ = 0;
    for (int k = 0; k < m; ++k)
      for (int j = 0; j < m; ++j)
        for (int i = 0; i < m; ++i)
        {
          const double v = sf->GetComponent(i + m * (j + m * k), 0) * cell;
          total += v;
          lowX += i < m / 2 ? v : 0;
          lowY += j < m / 2 ? v : 0;
          lowZ += k < m / 2 ? v : 0;
        }
    const double V = 4.0 / 3.0 * M_PI;
    INFO("voxels per side " << m);
    CHECK(total == Approx(V).epsilon(1e-12));
    CHECK(lowX == Approx(V / 2).epsilon(1e-9));
    CHECK(lowY == Approx(V / 2).epsilon(1e-9));
    CHECK(lowZ == Approx(V / 2).epsilon(1e-9));
  }
}
