// The scene's patterns: surfaces read from files (STL), placed in the flask as walls. What a
// molder would get wrong is refused here, before the run: a file that is not there, a surface
// that pokes through the flask, or one left open where sand could run inside it.
#include <cmath>
#include <filesystem>
#include <sstream>

#include "scene/scene_sections.hpp"

namespace gsdem {

namespace {

constexpr double kOnWall_m = 1e-6;  // a vertex this near a flask wall lies on it (STL stores floats)

std::string point(const Eigen::Vector3d& x) {
  std::ostringstream m;
  m.precision(6);
  m << "(" << x.x() << ", " << x.y() << ", " << x.z() << ") m";
  return m.str();
}

// Whether x lies on one of the flask's walls that a pattern may stand on or lean against: the
// bottom and the side (for a pattern carried by the plate: the plate's face, z = 0 in its frame).
bool on_flask(const Flask& f, const Eigen::Vector3d& x, Pattern::Motion motion) {
  if (motion == Pattern::Motion::kWithPlate) return std::abs(x.z()) < kOnWall_m;
  return std::abs(x.z()) < kOnWall_m || !inside_footprint(f, x.x(), x.y(), kOnWall_m);
}

Pattern read_pattern(MapReader& e, const Scene& s) {
  Pattern p;
  const std::string file = e.get<std::string>("file", "");
  if (file.empty()) e.fail(e.key("file"), "required: the pattern's surface (.stl, .vtp or .vtk)");
  p.file = beside_scene(s, file);
  e.resolve("file", p.file);
  p.name = e.get<std::string>("name", std::filesystem::path(file).stem().string());
  const double scale = e.positive("scale", 1.0);  // 0.001 for a file in mm
  Eigen::Vector3d shift = Eigen::Vector3d::Zero();
  e.vec3("translate_m", shift.data());
  const std::string motion = e.get<std::string>("motion", "fixed");
  bool known = false;
  for (auto m : {Pattern::Motion::kFixed, Pattern::Motion::kWithPlate, Pattern::Motion::kVelocity})
    if (motion == motion_name(m)) p.motion = m, known = true;
  if (!known) e.fail(e.key("motion"), "must be fixed, plate (carried by the squeeze plate) or velocity, got '" + motion + "'");
  if (p.motion == Pattern::Motion::kVelocity) {
    if (!e.has("velocity_m_per_s")) e.fail(e.key("motion"), "velocity: give velocity_m_per_s: [vx, vy, vz]");
    e.vec3("velocity_m_per_s", p.velocity_m_per_s.data());
  } else if (e.has("velocity_m_per_s")) {
    e.fail(e.key("velocity_m_per_s"), "only for motion: velocity");
  }
  e.check_all_used();

  try {
    p.mesh = read_surface_mesh(p.file);
  } catch (const std::exception& ex) {
    e.fail(e.key("file"), ex.what());
  }
  for (Eigen::Vector3d& x : p.mesh.vertices) x = scale * x + shift;

  // Inside the flask (a carried pattern: below the plate's face, no deeper than the flask).
  for (const Eigen::Vector3d& x : p.mesh.vertices) {
    const bool inside = p.motion == Pattern::Motion::kWithPlate
                            ? x.z() <= kOnWall_m && x.z() >= -s.flask.height_m &&
                                  inside_footprint(s.flask, x.x(), x.y(), -kOnWall_m)
                            : x.z() >= -kOnWall_m && x.z() <= s.flask.height_m + kOnWall_m &&
                                  inside_footprint(s.flask, x.x(), x.y(), -kOnWall_m);
    if (!inside)
      e.fail(e.key("file"), "the pattern " + p.name + " intersects the flask: its vertex at " + point(x) +
                                " is outside it" +
                                (p.motion == Pattern::Motion::kWithPlate ? " (a pattern on the plate is given with z <= 0, below the plate's face)"
                                                                         : " (check scale and translate_m)"));
  }
  if (const int t = first_degenerate_triangle(p.mesh, 1e-18); t >= 0)
    e.fail(e.key("file"), "the pattern " + p.name + "'s triangle " + std::to_string(t) + " at " +
                              point(p.mesh.vertices[p.mesh.triangles[t][0]]) + " has no area");
  // Closed: every edge is two triangles', but where the pattern stands on the flask (an open base).
  for (const auto& edge : open_edges(p.mesh)) {
    const Eigen::Vector3d &a = p.mesh.vertices[edge[0]], &b = p.mesh.vertices[edge[1]];
    if (!on_flask(s.flask, a, p.motion) || !on_flask(s.flask, b, p.motion))
      e.fail(e.key("file"), "the pattern " + p.name + " is not closed: its edge from " + point(a) + " to " + point(b) +
                                " belongs to one triangle only, and does not lie on the flask (sand would run inside)");
  }
  if (const BadEdge bad = first_bad_edge(p.mesh); bad.triangles > 0) {
    const std::string edge = "its edge from " + point(p.mesh.vertices[bad.edge[0]]) + " to " +
                             point(p.mesh.vertices[bad.edge[1]]);
    e.fail(e.key("file"), "the pattern " + p.name + " is not one surface: " + edge +
                              (bad.triangles > 2 ? " belongs to " + std::to_string(bad.triangles) +
                                                       " triangles (a triangle given twice, or surfaces touching there)"
                                                 : " is run the same way by both its triangles (one of them faces "
                                                   "inward: the surface is partly inside out)"));
  }
  p.volume_m3 = std::abs(enclosed_volume_m3(p.mesh));
  return p;
}

}  // namespace

const char* motion_name(Pattern::Motion m) {
  switch (m) {
    case Pattern::Motion::kFixed: return "fixed";
    case Pattern::Motion::kWithPlate: return "plate";
    case Pattern::Motion::kVelocity: return "velocity";
  }
  return "fixed";
}

double insertion_floor_m(const Scene& s) {
  double floor_m = 0;
  for (const Pattern& p : s.patterns)
    if (p.motion != Pattern::Motion::kWithPlate)
      for (const Eigen::Vector3d& x : p.mesh.vertices) floor_m = std::max(floor_m, x.z());
  return floor_m;
}

void check_moving_patterns(MapReader& top, const Scene& s) {
  const double end_s = phases_max_time_s(s);
  for (std::size_t k = 0; k < s.patterns.size(); ++k) {
    const Pattern& p = s.patterns[k];
    if (p.motion != Pattern::Motion::kVelocity) continue;
    // Inside at the start and at the end is inside all along: it moves on a line, the flask is
    // convex.
    for (const Eigen::Vector3d& x0 : p.mesh.vertices) {
      const Eigen::Vector3d x = x0 + end_s * p.velocity_m_per_s;
      if (x.z() < -kOnWall_m || x.z() > s.flask.height_m + kOnWall_m || !inside_footprint(s.flask, x.x(), x.y(), -kOnWall_m))
        top.fail("patterns." + std::to_string(k) + ".velocity_m_per_s",
                 "the pattern " + p.name + " would leave the flask before the phases end (" + MapReader::num(end_s) +
                     " s of max_time_s): its vertex at " + point(x0) + " reaches " + point(x));
    }
  }
}

double carried_depth_m(const Scene& s) {
  double depth_m = 0;
  for (const Pattern& p : s.patterns)
    if (p.motion == Pattern::Motion::kWithPlate)
      for (const Eigen::Vector3d& x : p.mesh.vertices) depth_m = std::max(depth_m, -x.z());
  return depth_m;
}

void read_patterns(MapReader& top, Scene& s) {
  const YAML::Node list = top.child("patterns");
  if (!list || list.IsNull()) return;
  if (!list.IsSequence()) top.fail("patterns", "must be a list of {file, scale, translate_m, motion}");
  for (std::size_t k = 0; k < list.size(); ++k) {
    MapReader e = top.element("patterns", k);
    Pattern p = read_pattern(e, s);
    // The same surface twice, in the same place: two walls where one is meant (twice the
    // stiffness, twice the volume left out of the bed).
    for (std::size_t j = 0; j < s.patterns.size(); ++j)
      if (s.patterns[j].mesh.vertices == p.mesh.vertices && s.patterns[j].mesh.triangles == p.mesh.triangles &&
          s.patterns[j].motion == p.motion && s.patterns[j].velocity_m_per_s == p.velocity_m_per_s)
        e.fail(e.key("file"), "the pattern " + p.name + " is patterns." + std::to_string(j) + " again, in the same place");
    s.patterns.push_back(std::move(p));
  }
}

}  // namespace gsdem
