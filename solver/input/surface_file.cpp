#include "input/surface_file.hpp"

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <vtkCellArray.h>
#include <vtkCleanPolyData.h>
#include <vtkPolyData.h>
#include <vtkPolyDataReader.h>
#include <vtkSTLReader.h>
#include <vtkSmartPointer.h>
#include <vtkTriangleFilter.h>
#include <vtkXMLPolyDataReader.h>

#include "input/xml_markup.hpp"
#include "output/vtk_messages.hpp"

namespace gsdem {

namespace fs = std::filesystem;

namespace {
template <class Reader>
vtkSmartPointer<vtkAlgorithm> reader_for(const std::string& path) {
  auto r = vtkSmartPointer<Reader>::New();
  r->SetFileName(path.c_str());
  return r;
}

// Whether an STL file is binary: as VTK's reader tells, by bytes no text has in its first 256 (a
// binary file's header may begin with "solid" too).
bool stl_is_binary(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  char head[256];
  in.read(head, sizeof head);
  for (std::streamsize k = 0; k < in.gcount(); ++k) {
    const unsigned char c = static_cast<unsigned char>(head[k]);
    if (c > 127 || (c < 32 && c != '\n' && c != '\r' && c != '\t')) return true;
  }
  return false;
}

// The triangles an STL file holds. A binary one counts them after its 80-byte header, 50 bytes
// each: a count beyond the file's size is a damaged file, for which VTK's reader would allocate
// (it reads to the end of the file, past a count below it). An ASCII one has a "facet" each.
std::uint64_t stl_triangles(const std::string& path, std::uintmax_t bytes) {
  std::ifstream in(path, std::ios::binary);
  if (stl_is_binary(path)) {
    char head[84] = {};
    in.read(head, sizeof head);
    std::uint32_t count = 0;
    std::memcpy(&count, head + 80, sizeof count);
    if (bytes < 84 || 84 + 50ull * count > bytes)
      throw std::runtime_error(path + ": a binary STL whose header counts " + std::to_string(count) + " triangles (" +
                               std::to_string(84 + 50ull * count) + " bytes), but the file has " +
                               std::to_string(bytes) + " bytes: cut short or damaged");
    return (bytes - 84) / 50;
  }
  std::uint64_t facets = 0;
  for (std::string word; in >> word;) {
    std::transform(word.begin(), word.end(), word.begin(), [](unsigned char c) { return std::tolower(c); });
    facets += word == "facet";
  }
  return facets;
}

// A legacy .vtk file names its point count (a line "POINTS n type" after its "DATASET" line)
// before the points: more than its bytes can hold is a damaged file, which VTK's reader would
// allocate for (or spin on).
void check_legacy_vtk(const std::string& path, std::uintmax_t bytes) {
  std::ifstream in(path, std::ios::binary);
  std::string line;
  bool dataset = false;
  for (int k = 0; k < 32 && std::getline(in, line); ++k) {
    std::istringstream words(line);
    std::string word;
    words >> word;
    dataset = dataset || word == "DATASET";
    if (!dataset || word != "POINTS") continue;
    double count = -1;
    words >> count;
    // At least 6 bytes a point ("0 0 0\n"); binary floats take 12.
    if (!(count >= 0) || count * 6 > static_cast<double>(bytes)) {
      std::ostringstream m;
      m << path << ": declares " << count << " points, more than its " << bytes << " bytes can hold: damaged";
      throw std::runtime_error(m.str());
    }
    return;
  }
}

// Every cell names points the data has: a damaged file may not (VTK reads it, then filters and
// lookups would run off the point array).
void check_point_ids(const std::string& path, vtkPolyData* pd) {
  const vtkIdType points = pd->GetNumberOfPoints();
  for (vtkCellArray* cells : {pd->GetVerts(), pd->GetLines(), pd->GetPolys(), pd->GetStrips()}) {
    const vtkIdType* ids = nullptr;
    vtkIdType n = 0, cell = 0;
    for (cells->InitTraversal(); cells->GetNextCell(n, ids); ++cell)
      for (vtkIdType k = 0; k < n; ++k)
        if (ids[k] < 0 || ids[k] >= points)
          throw std::runtime_error(path + ": cell " + std::to_string(cell) + " names point " + std::to_string(ids[k]) +
                                   ", but the file has " + std::to_string(points) + " points: damaged");
  }
}
}  // namespace

SurfaceMesh read_surface_file(const std::string& path) {
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);
  if (!fs::exists(status)) throw std::runtime_error("no such file: " + path + (ec ? " (" + ec.message() + ")" : ""));
  if (!fs::is_regular_file(status))
    throw std::runtime_error(path + (fs::is_directory(status) ? ": is a directory" : ": is not a regular file") +
                             ", not a surface file");
  const std::uintmax_t bytes = fs::file_size(path, ec);
  std::string ext = fs::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  vtkSmartPointer<vtkAlgorithm> reader;
  std::int64_t stl_count = -1;  // the triangles an STL file holds (its reader drops those without area)
  if (ext == ".stl") {
    stl_count = static_cast<std::int64_t>(stl_triangles(path, bytes));
    reader = reader_for<vtkSTLReader>(path);
  } else if (ext == ".vtp") {
    if (const std::string problem = xml_markup_problem(path); !problem.empty()) throw std::runtime_error(problem);
    reader = reader_for<vtkXMLPolyDataReader>(path);
  } else if (ext == ".vtk") {
    check_legacy_vtk(path, bytes);
    reader = reader_for<vtkPolyDataReader>(path);
  } else {
    throw std::runtime_error(path + ": not a surface file gsdem reads (.stl, .vtp or .vtk)");
  }
  const KeepingMessages messages;
  reader->Update();
  if (!messages.first_error().empty()) throw std::runtime_error(path + ": not readable: " + messages.first_error());
  vtkPolyData* read = vtkPolyData::SafeDownCast(reader->GetOutputDataObject(0));
  if (!read) throw std::runtime_error(path + ": not readable as polygons");
  check_point_ids(path, read);
  // Polygons as triangles; points that coincide merged (an STL repeats each vertex per triangle),
  // so that the triangles share their edges.
  auto triangles = vtkSmartPointer<vtkTriangleFilter>::New();
  triangles->SetInputData(read);
  triangles->Update();
  const vtkIdType before_merge = triangles->GetOutput()->GetNumberOfPolys();
  auto clean = vtkSmartPointer<vtkCleanPolyData>::New();
  clean->SetInputConnection(triangles->GetOutputPort());
  clean->PointMergingOn();
  clean->SetTolerance(0.0);
  clean->Update();
  vtkPolyData* pd = clean->GetOutput();
  // Merging the points turns a triangle with two equal corners into a line, which would vanish
  // from the surface unsaid (the STL reader drops it as it reads).
  const vtkIdType held = stl_count >= 0 ? static_cast<vtkIdType>(stl_count) : before_merge;
  if (pd->GetNumberOfPolys() < held)
    throw std::runtime_error(path + ": " + std::to_string(held - pd->GetNumberOfPolys()) +
                             " triangles have two equal corners (no area)");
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
