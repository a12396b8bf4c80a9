// Coordination Number filter through VTK alone: lattices with known coordination and a
// random polydisperse set against a brute-force O(N^2) count.
#include "packings.h"

#include <vtkGreenSandCoordination.h>

#include <vtkCellData.h>
#include <vtkFieldData.h>
#include <vtkIdTypeArray.h>
#include <vtkNew.h>

#include <catch2/catch.hpp>

#include <cmath>
#include <random>

namespace
{
vtkSmartPointer<vtkPolyData> Run(vtkPolyData* in, double tol, bool network = false)
{
  vtkNew<vtkGreenSandCoordination> f;
  f->SetInputData(in);
  f->SetTolerance(tol);
  f->SetGenerateContactNetwork(network);
  f->Update();
  auto out = vtkSmartPointer<vtkPolyData>::New();
  out->ShallowCopy(f->GetOutput(0));
  if (network)
  {
    out->GetFieldData()->AddArray(f->GetOutput(1)->GetCellData()->GetArray("overlap"));
    vtkNew<vtkIdTypeArray> lines;
    lines->SetName("network_lines");
    lines->InsertNextValue(f->GetOutput(1)->GetNumberOfLines());
    out->GetFieldData()->AddArray(lines);
  }
  return out;
}

int Coord(vtkPolyData* pd, vtkIdType i)
{
  return static_cast<int>(pd->GetPointData()->GetArray("coordination")->GetComponent(i, 0));
}
}

TEST_CASE("simple cubic lattice: 6 contacts inside, 6(n-1)/n on average", "[plugin][coordination]")
{
  const int n = 8;
  auto sc = packings::SimpleCubic(n, 0.5e-3);
  auto out = Run(sc, 1e-6, true);
  for (vtkIdType i = 0; i < sc->GetNumberOfPoints(); ++i)
  {
    double p[3];
    sc->GetPoint(i, p);
    int faces = 0; // lattice faces the sphere lies on: each removes one neighbour
    for (double v : p)
    {
      faces += (std::fabs(v - 0.5e-3) < 1e-9) + (std::fabs(v - (2 * n - 1) * 0.5e-3) < 1e-9);
    }
    REQUIRE(Coord(out, i) == 6 - faces);
  }
  const double mean = out->GetFieldData()->GetArray("mean_coordination")->GetComponent(0, 0);
  CHECK(mean == Approx(6.0 * (n - 1) / n).epsilon(1e-12));
  // 3 n^2 (n - 1) pairs, one line each.
  CHECK(out->GetFieldData()->GetArray("contacts")->GetComponent(0, 0) == 3 * n * n * (n - 1));
  CHECK(out->GetFieldData()->GetArray("network_lines")->GetComponent(0, 0) == 3 * n * n * (n - 1));
  // Per class (alternating ids): both classes present with their own means.
  auto* ids = out->GetFieldData()->GetArray("class_ids");
  REQUIRE(ids != nullptr);
  CHECK(ids->GetNumberOfTuples() == 2);
  CHECK(out->GetFieldData()->GetArray("class_count")->GetComponent(0, 0) == n * n * n / 2);
}

TEST_CASE("exactly touching spheres need the tolerance", "[plugin][coordination]")
{
  auto sc = packings::SimpleCubic(3, 0.5); // spacing 1: distances exactly representable
  CHECK(Coord(Run(sc, 0.0), 13) == 0);
  CHECK(Coord(Run(sc, 1e-9), 13) == 6);
}

TEST_CASE("face-centred cubic lattice: 12 contacts inside", "[plugin][coordination]")
{
  const int n = 5;
  const double a = 2.0 * std::sqrt(2.0) * 1e-3;
  auto fcc = packings::FaceCentredCubic(n, 1e-3);
  auto out = Run(fcc, 1e-6);
  int interior = 0;
  for (vtkIdType i = 0; i < fcc->GetNumberOfPoints(); ++i)
  {
    double p[3];
    fcc->GetPoint(i, p);
    bool inside = true;
    for (double v : p)
    {
      inside = inside && v > 0.6 * a && v < (n - 1.6) * a;
    }
    if (inside)
    {
      ++interior;
      REQUIRE(Coord(out, i) == 12);
    }
  }
  CHECK(interior > 50);
}

TEST_CASE("random polydisperse spheres match a brute-force count", "[plugin][coordination]")
{
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> pos(0.0, 0.02), rad(0.4e-3, 1.2e-3);
  std::vector<std::array<double, 3>> c(3000);
  std::vector<double> r(c.size());
  for (size_t i = 0; i < c.size(); ++i)
  {
    c[i] = { pos(rng), pos(rng), pos(rng) };
    r[i] = rad(rng);
  }
  auto pd = packings::Make(c, r);
  const double tol = 0.05;
  auto out = Run(pd, tol);
  for (size_t i = 0; i < c.size(); ++i)
  {
    int brute = 0;
    for (size_t j = 0; j < c.size(); ++j)
    {
      const double dx = c[i][0] - c[j][0], dy = c[i][1] - c[j][1], dz = c[i][2] - c[j][2];
      const double reach = (r[i] + r[j]) * (1 + tol);
      brute += (i != j) && (dx * dx + dy * dy + dz * dz < reach * reach);
    }
    REQUIRE(Coord(out, static_cast<vtkIdType>(i)) == brute);
  }
}
