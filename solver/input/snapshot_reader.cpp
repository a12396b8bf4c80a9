#include "input/snapshot_reader.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <stdexcept>

#include <vtkDataArray.h>
#include <vtkNew.h>
#include <vtkSmartPointer.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkXMLPPolyDataReader.h>
#include <vtkXMLPolyDataReader.h>

#include "contact/contact_table.hpp"
#include "input/xml_markup.hpp"
#include "step/simulation.hpp"

namespace gsdem {

namespace fs = std::filesystem;

std::string snapshot_file(const std::string& path) {
  fs::path p(path);
  if (fs::is_directory(p)) p /= "particles.pvd";
  if (!fs::exists(p)) throw std::runtime_error(p.string() + ": no such file");
  if (p.extension() != ".pvd") return p.string();
  std::ifstream in(p);
  std::stringstream text;
  text << in.rdbuf();
  const std::string s = text.str();
  // The collection gsdem writes: one <DataSet ... file="particles/particles_NNNNNN.vtp"/> per time.
  static const std::regex entry(R"re(<DataSet[^>]*\bfile="([^"]+)")re");
  std::string last;
  for (auto it = std::sregex_iterator(s.begin(), s.end(), entry); it != std::sregex_iterator(); ++it) last = (*it)[1];
  if (last.empty()) throw std::runtime_error(p.string() + ": a collection without any DataSet entry");
  return (p.parent_path() / last).string();
}

Particles read_particles_snapshot(const std::string& path, const std::vector<ElementClass>& classes,
                                  double density_kg_per_m3) {
  const std::string file = snapshot_file(path);
  // A run on several ranks wrote its snapshots in pieces (a .pvtp index and one .vtp per rank).
  const bool pieces = fs::path(file).extension() == ".pvtp";
  vtkSmartPointer<vtkXMLReader> reader;
  if (pieces) reader = vtkSmartPointer<vtkXMLPPolyDataReader>::New();
  else reader = vtkSmartPointer<vtkXMLPolyDataReader>::New();
  if (!fs::is_regular_file(file)) throw std::runtime_error(file + ": not a regular file");
  if (!reader->CanReadFile(file.c_str()))
    throw std::runtime_error(file + (pieces ? ": not a VTK XML index of polydata pieces" : ": not a VTK XML polydata file"));
  if (const std::string problem = xml_markup_problem(file); !problem.empty()) throw std::runtime_error(problem);
  reader->SetFileName(file.c_str());
  reader->Update();
  vtkPolyData* pd = vtkPolyData::SafeDownCast(reader->GetOutputDataObject(0));
  if (!pd || pd->GetNumberOfPoints() == 0) throw std::runtime_error(file + ": no particles in it");
  vtkPointData* d = pd->GetPointData();
  const auto array = [&](const char* name, int components) {
    vtkDataArray* a = d->GetArray(name);
    if (!a) throw std::runtime_error(file + ": point data '" + name + "' is missing (not a gsdem particles file?)");
    if (a->GetNumberOfComponents() != components)
      throw std::runtime_error(file + ": point data '" + name + "' has " + std::to_string(a->GetNumberOfComponents()) +
                               " components, expected " + std::to_string(components));
    return a;
  };
  vtkDataArray *id = array("id", 1), *cls = array("class", 1), *radius = array("radius", 1),
               *vel = array("velocity", 3), *omega = array("angular_velocity", 3), *layer = array("layer", 1),
               *initial = array("initial_position", 3);
  Particles p;
  for (vtkIdType i = 0; i < pd->GetNumberOfPoints(); ++i) {
    const int c = static_cast<int>(cls->GetTuple1(i));
    const auto gid = static_cast<std::int64_t>(id->GetTuple1(i));
    if (c < 0 || c >= static_cast<int>(classes.size()))
      throw std::runtime_error(file + ": element id " + std::to_string(gid) + " has class " + std::to_string(c) +
                               ", this scene's element table has classes 0.." + std::to_string(classes.size() - 1));
    const ElementClass& e = classes[c];
    const double r = e.diameter_m / 2;
    if (std::abs(radius->GetTuple1(i) - r) > 1e-9 * r) {
      std::ostringstream m;
      m << file << ": element id " << gid << " of class " << c << " has radius " << radius->GetTuple1(i)
        << " m, this scene's class " << c << " has " << r << " m (was it written with the same sand and element count?)";
      throw std::runtime_error(m.str());
    }
    double x[3];
    pd->GetPoint(i, x);
    p.add(gid, c, r, e.core_diameter_m / 2, element_mass_kg(e, density_kg_per_m3), Eigen::Vector3d(x));
    p.v(i) = Eigen::Vector3d(vel->GetTuple3(i));
    p.w(i) = Eigen::Vector3d(omega->GetTuple3(i));
    p.layer[i] = static_cast<int>(layer->GetTuple1(i));
    for (int k = 0; k < 3; ++k) p.initial_pos[3 * i + k] = initial->GetComponent(i, k);
  }
  if (pieces) {
    // The pieces hold the elements rank by rank: in id order the packing is the same whatever the
    // rank count that wrote it (and a run started from it the same for any rank count).
    std::vector<int> by_id(p.size());
    std::iota(by_id.begin(), by_id.end(), 0);
    std::sort(by_id.begin(), by_id.end(), [&](int a, int b) { return p.id[a] < p.id[b]; });
    p.permute(by_id);
  }
  return p;
}

Particles read_start_packing(const Scene& scene) {
  try {
    return read_particles_snapshot(scene.start_from, scene.classes, scene.material.density_kg_per_m3);
  } catch (const std::runtime_error& e) {
    throw SceneError("scene '" + scene.source + "': insertion.from: " + e.what());
  }
}

Particles start_packing(const Scene& scene) {
  return scene.start_from.empty() ? initial_packing(scene) : read_start_packing(scene);
}

}  // namespace gsdem
