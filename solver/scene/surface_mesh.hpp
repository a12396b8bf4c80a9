// A surface (a pattern's, read from a file): its vertices merged where they coincide and its
// polygons as triangles, with the checks a mold's pattern needs: no degenerate triangles, closed
// but where it lies on the flask.
#pragma once
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <string>
#include <vector>

namespace gsdem {

struct SurfaceMesh {
  std::vector<Eigen::Vector3d> vertices;   // m
  std::vector<std::array<int, 3>> triangles;
};

// Reading the file is the input stage's (input/surface_file.hpp: STL, VTP and VTK files with VTK's
// readers), so that the core needs no VTK: the scene reads its patterns through this hook, which a
// program sets once as it starts (use_surface_file_reader()).
using SurfaceFileReader = SurfaceMesh (*)(const std::string& path);
SurfaceFileReader set_surface_file_reader(SurfaceFileReader reader);  // returns the one before
// Reads `path` with the reader set. Throws std::runtime_error naming the file when it is missing,
// cannot be read, holds no triangle, or no reader is set.
SurfaceMesh read_surface_mesh(const std::string& path);

// The edges used by one triangle only (the mesh is open there), as vertex pairs.
std::vector<std::array<int, 2>> open_edges(const SurfaceMesh& m);
// An edge a closed surface facing one way cannot have: used by more than two triangles (a triangle
// given twice, two surfaces touching along it), or by two that run along it the same way (one of
// them faces the other way: the surface is partly inside out). triangles == 0: none.
struct BadEdge {
  std::array<int, 2> edge{};  // its vertices
  int triangles = 0;          // how many triangles use it
};
BadEdge first_bad_edge(const SurfaceMesh& m);
// Triangle t's area (m^2).
double triangle_area_m2(const SurfaceMesh& m, int t);
// The index of the first triangle whose area is below `min_area_m2`, or -1.
int first_degenerate_triangle(const SurfaceMesh& m, double min_area_m2);
// The volume the mesh encloses (divergence theorem; positive for outward-facing triangles). For an
// open mesh standing on the bottom, the volume between it and z = 0 (the base's missing faces
// add nothing there: z = 0 on them).
double enclosed_volume_m3(const SurfaceMesh& m);

}  // namespace gsdem
