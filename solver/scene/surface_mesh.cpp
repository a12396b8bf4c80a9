#include "scene/surface_mesh.hpp"

#include <algorithm>
#include <map>
#include <stdexcept>

namespace gsdem {

namespace {
SurfaceFileReader surface_file_reader = nullptr;
}  // namespace

SurfaceFileReader set_surface_file_reader(SurfaceFileReader reader) {
  const SurfaceFileReader before = surface_file_reader;
  surface_file_reader = reader;
  return before;
}

SurfaceMesh read_surface_mesh(const std::string& path) {
  if (!surface_file_reader)
    throw std::runtime_error(path + ": this build of gsdem reads no surface files (the core alone, without VTK's "
                             "readers)");
  return surface_file_reader(path);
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

BadEdge first_bad_edge(const SurfaceMesh& m) {
  // Each edge's uses in either direction: a consistently oriented surface runs each of its
  // edges once each way.
  std::map<std::array<int, 2>, std::array<int, 2>> uses;  // (low, high) -> {low to high, high to low}
  for (const auto& t : m.triangles)
    for (int k = 0; k < 3; ++k) {
      const int a = t[k], b = t[(k + 1) % 3];
      ++uses[{std::min(a, b), std::max(a, b)}][a < b ? 0 : 1];
    }
  for (const auto& [edge, way] : uses)
    if (way[0] + way[1] > 2 || way[0] == 2 || way[1] == 2) return {edge, way[0] + way[1]};
  return {};
}

double triangle_area_m2(const SurfaceMesh& m, int t) {
  const auto& v = m.triangles[t];
  const Eigen::Vector3d& a = m.vertices[v[0]];
  return 0.5 * (m.vertices[v[1]] - a).cross(m.vertices[v[2]] - a).norm();
}

int first_degenerate_triangle(const SurfaceMesh& m, double min_area_m2) {
  for (std::size_t t = 0; t < m.triangles.size(); ++t)
    if (triangle_area_m2(m, static_cast<int>(t)) < min_area_m2) return static_cast<int>(t);
  return -1;
}

double enclosed_volume_m3(const SurfaceMesh& m) {
  double six_v = 0;
  for (const auto& t : m.triangles) six_v += m.vertices[t[0]].dot(m.vertices[t[1]].cross(m.vertices[t[2]]));
  return six_v / 6;
}

}  // namespace gsdem
