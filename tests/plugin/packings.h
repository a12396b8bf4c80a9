// Synthetic sphere packings for the plugin tests: lattices with known answers.
#ifndef gsdem_tests_plugin_packings_h
#define gsdem_tests_plugin_packings_h

#include <vtkCellArray.h>
#include <vtkDoubleArray.h>
#include <vtkIntArray.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkTypeInt64Array.h>

#include <array>
#include <vector>

namespace packings
{
// Polydata with one vertex per sphere, point data radius, id (0..N-1) and class.
inline vtkSmartPointer<vtkPolyData> Make(
  const std::vector<std::array<double, 3>>& centres, const std::vector<double>& radii)
{
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  auto pts = vtkSmartPointer<vtkPoints>::New();
  pts->SetDataTypeToDouble();
  auto r = vtkSmartPointer<vtkDoubleArray>::New();
  r->SetName("radius");
  auto id = vtkSmartPointer<vtkTypeInt64Array>::New();
  id->SetName("id");
  auto cls = vtkSmartPointer<vtkIntArray>::New();
  cls->SetName("class");
  auto verts = vtkSmartPointer<vtkCellArray>::New();
  for (size_t i = 0; i < centres.size(); ++i)
  {
    const vtkIdType k = pts->InsertNextPoint(centres[i].data());
    verts->InsertNextCell(1, &k);
    r->InsertNextValue(radii[i]);
    id->InsertNextValue(static_cast<long long>(i));
    cls->InsertNextValue(static_cast<int>(i % 2));
  }
  pd->SetPoints(pts);
  pd->SetVerts(verts);
  pd->GetPointData()->AddArray(r);
  pd->GetPointData()->AddArray(id);
  pd->GetPointData()->AddArray(cls);
  return pd;
}

// n^3 simple cubic lattice of touching spheres of radius r, filling [0, 2rn]^3 exactly.
inline vtkSmartPointer<vtkPolyData> SimpleCubic(int n, double r)
{
  std::vector<std::array<double, 3>> c;
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
        c.push_back({ (2 * i + 1) * r, (2 * j + 1) * r, (2 * k + 1) * r });
  return Make(c, std::vector<double>(c.size(), r));
}

// Face-centred cubic lattice of n^3 unit cells (4 spheres each) of touching spheres.
inline vtkSmartPointer<vtkPolyData> FaceCentredCubic(int n, double r)
{
  const double a = 2.0 * std::sqrt(2.0) * r; // cube edge: the face diagonal is 4r
  const double basis[4][3] = { { 0, 0, 0 }, { 0.5, 0.5, 0 }, { 0.5, 0, 0.5 }, { 0, 0.5, 0.5 } };
  std::vector<std::array<double, 3>> c;
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
        for (const auto& b : basis)
          c.push_back({ (i + b[0]) * a, (j + b[1]) * a, (k + b[2]) * a });
  return Make(c, std::vector<double>(c.size(), r));
}
}

#endif
