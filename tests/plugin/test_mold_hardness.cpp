// Mold Hardness through VTK alone: a simple cubic lattice (solid fraction pi/6) against a plane,
// whose layer fraction is known exactly (a full period: pi/6; a thinner layer: a spherical cap).
#include "packings.h"

#include <vtkGreenSandMoldHardness.h>

#include <vtkCell.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkDataSetAttributes.h>
#include <vtkFieldData.h>
#include <vtkIntArray.h>
#include <vtkMath.h>
#include <vtkNew.h>
#include <vtkPoints.h>

#include <catch2/catch.hpp>

#include <cmath>

namespace
{
// A rectangle [0, sx] x [0, sy] at height z as two triangles (cell data wall = 3) and, over the
// same area, one quad cell of the flask's bottom (wall = 0).
vtkSmartPointer<vtkPolyData> Surface(double sx, double sy, double z, bool flipped)
{
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> pts;
  pts->SetDataTypeToDouble();
  for (const auto& p : { std::array<double, 2>{ 0, 0 }, { sx, 0 }, { sx, sy }, { 0, sy } })
  {
    pts->InsertNextPoint(p[0], p[1], z);
  }
  vtkNew<vtkCellArray> polys;
  const vtkIdType t0[3] = { 0, 1, 2 }, t1[3] = { 0, 2, 3 }, t0f[3] = { 0, 2, 1 }, t1f[3] = { 0, 3, 2 };
  polys->InsertNextCell(3, flipped ? t0f : t0);
  polys->InsertNextCell(3, flipped ? t1f : t1);
  const vtkIdType quad[4] = { 0, 1, 2, 3 };
  polys->InsertNextCell(4, quad);
  vtkNew<vtkIntArray> wall;
  wall->SetName("wall");
  for (int w : { 3, 3, 0 })
  {
    wall->InsertNextValue(w);
  }
  pd->SetPoints(pts);
  pd->SetPolys(polys);
  pd->GetCellData()->AddArray(wall);
  return pd;
}

double Solid(vtkGreenSandMoldHardness* f, vtkIdType cell)
{
  return f->GetOutput()->GetCellData()->GetArray("solid_fraction")->GetTuple1(cell);
}
}

TEST_CASE("mold hardness of a simple cubic lattice against a plane: pi/6 over a period, a cap's share in a thin layer")
{
  const int n = 4;
  const double r = 1e-3, side = 2 * r * n;
  const auto lattice = packings::SimpleCubic(n, r);  // fills [0, 2 r n]^3
  for (bool flipped : { false, true })
  {
    INFO("the surface's triangles facing " << (flipped ? "down" : "up"));
    vtkNew<vtkGreenSandMoldHardness> f;
    f->SetInputData(0, lattice);
    f->SetInputData(1, Surface(side, side, 0.0, flipped));
    f->SetWall(vtkGreenSandMoldHardness::ALL);  // the pattern's triangles and the bottom's quad
    f->SetCellSize(0);                          // as they are
    f->SetLayerThickness(2 * r);  // one period of the lattice
    f->SetSampleSpacing(r / 8);
    f->SetGrainDensity(2185);
    f->Update();
    CHECK(Solid(f, 0) == Approx(M_PI / 6).epsilon(3e-3));
    CHECK(Solid(f, 1) == Approx(M_PI / 6).epsilon(3e-3));
    CHECK(Solid(f, 2) == Approx(M_PI / 6).epsilon(3e-3));  // a quad cell, as two triangles
    vtkCellData* cd = f->GetOutput()->GetCellData();
    CHECK(cd->GetArray("void_fraction")->GetTuple1(0) == Approx(1 - Solid(f, 0)));
    CHECK(cd->GetArray("bulk_density_kg_per_m3")->GetTuple1(0) == Approx(2185 * Solid(f, 0)));
    CHECK(f->GetOutput()->GetFieldData()->GetArray("layer_thickness_m")->GetTuple1(0) == 2 * r);
    // A quarter of a period: the layer cuts caps of height r / 2 off the first row of spheres,
    // pi h^2 (3 r - h) / 3 in each (2 r)^2 x r / 2 prism: 5 pi / 48.
    f->SetLayerThickness(r / 2);
    f->SetSampleSpacing(r / 16);
    f->Update();
    CHECK(Solid(f, 0) == Approx(5 * M_PI / 48).epsilon(5e-3));
  }
}

TEST_CASE("mold hardness measures only the chosen wall's cells, and nothing where there is no sand")
{
  const double r = 1e-3;
  vtkNew<vtkGreenSandMoldHardness> f;
  f->SetInputData(0, packings::SimpleCubic(4, r));
  f->SetInputData(1, Surface(8 * r, 8 * r, 0.0, false));
  f->SetCellSize(0);
  f->SetWall(3);
  f->SetLayerThickness(2 * r);
  f->Update();
  CHECK(Solid(f, 0) > 0.5);
  CHECK(std::isnan(Solid(f, 2)));  // the bottom's cell: not a pattern's
  // The surface lifted far above the lattice: no sand on either side, left out and hidden.
  f->SetInputData(1, Surface(8 * r, 8 * r, 0.1, false));
  f->SetWall(vtkGreenSandMoldHardness::ALL);
  f->Update();
  CHECK(std::isnan(Solid(f, 0)));
  CHECK(std::isnan(Solid(f, 2)));
  vtkDataArray* ghosts = f->GetOutput()->GetCellData()->GetArray(vtkDataSetAttributes::GhostArrayName());
  REQUIRE(ghosts);
  CHECK(ghosts->GetTuple1(0) == vtkDataSetAttributes::HIDDENCELL);
  CHECK(std::isnan(f->GetOutput()->GetFieldData()->GetArray("mean_solid_fraction")->GetTuple1(0)));
}

TEST_CASE("mold hardness averaged over a radius is the area-weighted mean of the cells facing the same way")
{
  const double r = 1e-3;
  vtkNew<vtkGreenSandMoldHardness> f;
  f->SetInputData(0, packings::SimpleCubic(4, r));
  f->SetInputData(1, Surface(8 * r, 5 * r, 0.0, false));  // not a square: the triangles differ
  f->SetWall(vtkGreenSandMoldHardness::ALL);
  f->SetCellSize(0);
  f->SetLayerThickness(1.5 * r);
  f->SetSampleSpacing(r / 8);
  f->Update();
  const double s0 = Solid(f, 0), s1 = Solid(f, 1), s2 = Solid(f, 2);
  REQUIRE(s0 != Approx(s1).epsilon(1e-3));
  // Triangles of half the square's area each, the quad the whole square: weights 1/4, 1/4, 1/2.
  const double mean = 0.25 * s0 + 0.25 * s1 + 0.5 * s2;
  f->SetAveragingRadius(1.0);
  f->Update();
  for (vtkIdType c = 0; c < 3; ++c)
  {
    CHECK(Solid(f, c) == Approx(mean).epsilon(1e-12));
  }
  // Turned over, a cell faces away from the others: averaged alone.
  f->SetInputData(1, Surface(8 * r, 5 * r, 0.0, true));
  f->Update();
  CHECK(Solid(f, 0) == Approx(0.5 * s0 + 0.5 * s1).epsilon(1e-12));  // the two flipped triangles
  CHECK(Solid(f, 2) == Approx(s2).epsilon(1e-12));
}

TEST_CASE("mold hardness of a plate of long thin triangles inside a lattice: pi/6 on both sides, at a cost of the plate's area")
{
  // A simple cubic lattice of 8^3 spheres (radius r) fills [0, 16 r]^3; a pattern's plate at
  // z = 8 r (between two rows of spheres) over [2 r, 14 r]^2, cut into strips r / 4 wide, each
  // two triangles 48 times longer than wide. Over a layer of one period (2 r) the lattice's solid
  // fraction is pi/6 on either side, over the plate as a whole (6 periods each way).
  const double r = 1e-3, lo = 2 * r, hi = 14 * r, z = 8 * r, strip = r / 4;
  auto plate = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> pts;
  pts->SetDataTypeToDouble();
  vtkNew<vtkCellArray> polys;
  vtkNew<vtkIntArray> wall;
  wall->SetName("wall");
  const int strips = static_cast<int>(std::lround((hi - lo) / strip));
  for (int k = 0; k < strips; ++k)
  {
    const double y0 = lo + k * strip, y1 = y0 + strip;
    const vtkIdType p0 = pts->InsertNextPoint(lo, y0, z), p1 = pts->InsertNextPoint(hi, y0, z);
    const vtkIdType p2 = pts->InsertNextPoint(hi, y1, z), p3 = pts->InsertNextPoint(lo, y1, z);
    const vtkIdType t0[3] = { p0, p1, p2 }, t1[3] = { p0, p2, p3 };
    polys->InsertNextCell(3, t0);
    polys->InsertNextCell(3, t1);
    wall->InsertNextValue(3);
    wall->InsertNextValue(3);
  }
  // And a flask bottom far below, which the default (the patterns, when there are any) leaves out.
  const vtkIdType b0 = pts->InsertNextPoint(0, 0, -0.1), b1 = pts->InsertNextPoint(16 * r, 0, -0.1);
  const vtkIdType b2 = pts->InsertNextPoint(16 * r, 16 * r, -0.1);
  const vtkIdType bottom[3] = { b0, b1, b2 };
  polys->InsertNextCell(3, bottom);
  wall->InsertNextValue(0);
  plate->SetPoints(pts);
  plate->SetPolys(polys);
  plate->GetCellData()->AddArray(wall);

  vtkNew<vtkGreenSandMoldHardness> f;
  f->SetInputData(0, packings::SimpleCubic(8, r));
  f->SetInputData(1, plate);
  f->SetLayerThickness(2 * r);
  f->SetCellSize(0); // the strips as they are
  const double h = r / 8;
  f->SetSampleSpacing(h);
  f->Update();
  vtkFieldData* fd = f->GetOutput()->GetFieldData();
  // To 1 %: the sampling's error at a spacing of r / 8 (16 samples through the layer).
  CHECK(fd->GetArray("mean_solid_fraction")->GetTuple1(0) == Approx(M_PI / 6).epsilon(1e-2));
  const vtkIdType cells = 2 * strips;
  CHECK(std::isnan(Solid(f, cells)));  // the bottom: not a pattern's
  CHECK(f->GetOutput()->GetCellData()->GetArray(vtkDataSetAttributes::GhostArrayName())->GetTuple1(cells) ==
    vtkDataSetAttributes::HIDDENCELL);
  // The cost: four points per h^2 of the plate's area (rounded up, a triangle at a time), where
  // a grid of m x m sub-triangles with m from the longest edge would be (length / h)^2 = 9216 a
  // triangle.
  const double area = (hi - lo) * (hi - lo);
  const double points = fd->GetArray("surface_sample_points")->GetTuple1(0);
  CHECK(points >= 4 * area / (h * h));
  CHECK(points <= 4 * area / (h * h) + cells + 1);
  CHECK(points < 0.1 * cells * std::pow((hi - lo) / h, 2));
}

TEST_CASE("mold hardness cuts the surface into cells no longer than CellSize, each with its cell's data")
{
  const double r = 1e-3, side = 8 * r;
  vtkNew<vtkGreenSandMoldHardness> f;
  f->SetInputData(0, packings::SimpleCubic(4, r));
  f->SetInputData(1, Surface(side, side, 0.0, false));  // two pattern triangles and a bottom quad
  f->SetWall(vtkGreenSandMoldHardness::ALL);
  f->SetLayerThickness(2 * r);
  f->SetSampleSpacing(r / 8);
  f->SetCellSize(r);
  f->Update();
  vtkPolyData* out = f->GetOutput();
  REQUIRE(out->GetNumberOfCells() > 3);
  vtkDataArray* wall = out->GetCellData()->GetArray("wall");
  double area[4] = { 0, 0, 0, 0 }, longest = 0, solid = 0;
  for (vtkIdType c = 0; c < out->GetNumberOfCells(); ++c)
  {
    vtkCell* cell = out->GetCell(c);
    REQUIRE(cell->GetNumberOfPoints() == 3);
    double p[3][3];
    for (int k = 0; k < 3; ++k)
    {
      out->GetPoint(cell->GetPointId(k), p[k]);
    }
    for (int k = 0; k < 3; ++k)
    {
      const double* a = p[k];
      const double* b = p[(k + 1) % 3];
      longest = std::max(longest, std::sqrt(vtkMath::Distance2BetweenPoints(a, b)));
    }
    double u[3], v[3], n[3];
    vtkMath::Subtract(p[1], p[0], u);
    vtkMath::Subtract(p[2], p[0], v);
    vtkMath::Cross(u, v, n);
    CHECK(n[2] > 0);  // the cells' winding kept: they face up as the surface does
    const double a = 0.5 * vtkMath::Norm(n);
    area[static_cast<int>(wall->GetTuple1(c))] += a;
    solid += a * Solid(f, c);
  }
  CHECK(longest <= r * (1 + 1e-12));
  CHECK(area[3] == Approx(side * side).epsilon(1e-12));  // the pattern's two triangles, cut up
  CHECK(area[0] == Approx(side * side).epsilon(1e-12));  // the bottom's quad
  // Cut up, the cells still sample the lattice: over the whole square, pi/6.
  CHECK(solid / (2 * side * side) == Approx(M_PI / 6).epsilon(1e-2));  // the sampling at r / 8
}
