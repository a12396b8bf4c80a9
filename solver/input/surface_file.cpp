#include "input/surface_file.hpp"

#include <algorithm>
#include <filesystem>
#include <stdexcept>

#include <vtkCellArray.h>
#include <vtkCleanPolyData.h>
#include <vtkPolyData.h>
#include <vtkPolyDataReader.h>
#include <vtkSTLReader.h>
#include <vtkSmartPointer.h>
#include <vtkTriangleFilter.h>
#include <vtkXMLPolyDataReader.h>

namespace gsdem {

namespace {
template <class Reader>
vtkSmartPointer<vtkAlgorithm> reader_for(const std::string& path) {
  auto r = vtkSmartPointer<Reader>::New();
  r->SetFileName(path.c_str());
  return r;
}
}  // namespace

SurfaceMesh read_surface_file(const std::string& path) {
  if (!std::filesystem::is_regular_file(path)) throw std::runtime_error("no such file: " + path);
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  vtkSmartPointer<vtkAlgorithm> reader;
  if (ext == ".stl") reader = reader_for<vtkSTLReader>(path);
  else if (ext == ".vtp") reader = reader_for<vtkXMLPolyDataReader>(path);
  else if (ext == ".vtk") reader = reader_for<vtkPolyDataReader>(path);
  else throw std::runtime_error(path + ": not a surface file gsdem reads (.stl, .vtp or .vtk)");
  // Polygons as triangles; points that coincide merged (an STL repeats each vertex per triangle),
  // so that the triangles share their edges.
  auto triangles = vtkSmartPointer<vtkTriangleFilter>::New();
  triangles->SetInputConnection(reader->GetOutputPort());
  auto clean = vtkSmartPointer<vtkCleanPolyData>::New();
  clean->SetInputConnection(triangles->GetOutputPort());
  clean->PointMergingOn();
  clean->SetTolerance(0.0);
  clean->Update();
  vtkPolyData* pd = clean->GetOutput();
  SurfaceMesh m;
  for (vtkIdType k = 0; k < pd->GetNumberOfPoints(); ++k) {
    double x[3];
    pd->GetPoint(k, x);
    m.vertices.emplace_back(x[0], x[1], x[2]);
  }
  vtkCellArray* polys = pd->GetPolys();
  const vtkIdType* ids = nullptr;
  vtkIdType n = 0;
  for (polys->InitTraversal(); polys->GetNextCell(n, ids);)
    if (n == 3) m.triangles.push_back({static_cast<int>(ids[0]), static_cast<int>(ids[1]), static_cast<int>(ids[2])});
  if (m.triangles.empty()) throw std::runtime_error(path + ": no triangles in it (not a surface, or not readable)");
  return m;
}

void use_surface_file_reader() { set_surface_file_reader(&read_surface_file); }

}  // namespace gsdem
