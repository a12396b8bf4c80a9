// Mold Hardness through VTK alone: a simple cubic lattice (solid fraction pi/6) against a plane,
// whose layer fraction is known exactly (a full period: pi/6; a thinner layer: a spherical cap).
#include "packings.h"

#include <vtkGreenSandMoldHardness.h>

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkIntArray.h>
#include <vtkNew.h>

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
  f->SetWall(3);
  f->SetLayerThickness(2 * r);
  f->Update();
  CHECK(Solid(f, 0) > 0.5);
  CHECK(std::isnan(Solid(f, 2)));  // the bottom's cell: not a pattern's
  // The surface lifted far above the lattice: no sand on either side.
  f->SetInputData(1, Surface(8 * r, 8 * r, 0.1, false));
  f->SetWall(-1);
  f->Update();
  CHECK(Solid(f, 0) == 0);
  CHECK(Solid(f, 2) == 0);
}

TEST_CASE("mold hardness averaged over a radius is the area-weighted mean of the cells facing the same way")
{
  const double r = 1e-3;
  vtkNew<vtkGreenSandMoldHardness> f;
  f->SetInputData(0, packings::SimpleCubic(4, r));
  f->SetInputData(1, Surface(8 * r, 5 * r, 0.0, false));  // not a square: the triangles differ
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
