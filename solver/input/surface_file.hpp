// Surface files with VTK's readers: STL (ASCII or binary), VTK's own .vtp and .vtk polydata; a
// pattern's mesh (scene/surface_mesh.hpp) as the scene reads it.
#pragma once
#include <string>

#include "scene/surface_mesh.hpp"

namespace gsdem {

// Reads `path` by its extension (.stl, .vtp, .vtk): polygons as triangles, coinciding points merged.
// Throws std::runtime_error naming the file when it is missing, cannot be read, or holds no triangle.
SurfaceMesh read_surface_file(const std::string& path);

// Makes read_surface_file the reader of every scene's patterns (set_surface_file_reader): a
// program that loads scenes with patterns calls it once as it starts.
void use_surface_file_reader();

}  // namespace gsdem
