#include "scene/surface_mesh.hpp"

#include <algorithm>
#include <filesystem>
#include <map>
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

SurfaceMesh read_surface_mesh(const std::string& path) {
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

std::vector<std::array<int, 2>> open_edges(const SurfaceMesh& m) {
  std::map<std::array<int, 2>, int> uses;
  for (const auto& t : m.triangles)
    for (int k = 0; k < 3; ++k) ++uses[{std::min(t[k], t[(k + 1) % 3]), std::max(t[k], t[(k + 1) % 3])}];
  std::vector<std::array<int, 2>> open;
  for (const auto& [edge, count] : uses)
    if (count == 1) open.push_back(edge);
  return open;
}

int first_degenerate_triangle(const SurfaceMesh& m, double min_area_m2) {
  for (std::size_t t = 0; t < m.triangles.size(); ++t) {
    const auto& v = m.triangles[t];
    const Eigen::Vector3d& a = m.vertices[v[0]];
    if (0.5 * (m.vertices[v[1]] - a).cross(m.vertices[v[2]] - a).norm() < min_area_m2) return static_cast<int>(t);
  }
  return -1;
}

double enclosed_volume_m3(const SurfaceMesh& m) {
  double six_v = 0;
  for (const auto& t : m.triangles) six_v += m.vertices[t[0]].dot(m.vertices[t[1]].cross(m.vertices[t[2]]));
  return six_v / 6;
}

}  // namespace gsdem
