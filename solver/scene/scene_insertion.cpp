// The scene's insertion section: where the elements start (inserted at random below a height, a
// saved packing, or placed by hand).
#include <cmath>
#include <filesystem>

#include "scene/scene_sections.hpp"

namespace gsdem {

namespace {

// insertion.particles.K: {class, position, velocity}, inside the flask.
PlacedElement read_placed(MapReader& e, const Scene& s) {
  PlacedElement pe;
  pe.element_class = e.get<int>("class", 0);
  if (pe.element_class < 0 || pe.element_class >= static_cast<int>(s.classes.size()))
    e.fail(e.key("class"), "must name a row of the element table, 0.." + std::to_string(s.classes.size() - 1));
  e.vec3("position", pe.position_m, true);
  e.vec3("velocity", pe.velocity_m_per_s);
  e.check_all_used();
  const double r_e = s.classes[pe.element_class].diameter_m / 2;
  if (!inside_footprint(s.flask, pe.position_m[0], pe.position_m[1], r_e) || pe.position_m[2] < r_e ||
      pe.position_m[2] > s.flask.height_m - r_e)
    e.fail(e.key("position"), "the element is not inside the flask");
  return pe;
}

}  // namespace

void read_insertion(MapReader& top, Scene& s) {
  MapReader r = top.section("insertion");
  s.insertion_height_m = r.positive("height_m", s.flask.height_m);
  if (s.insertion_height_m > s.flask.height_m)
    r.fail("insertion.height_m", "must be at most the flask's height (" + MapReader::num(s.flask.height_m) +
                                     " m): the elements are inserted inside the flask");
  if (const double floor_m = insertion_floor_m(s); s.insertion_height_m <= floor_m)
    r.fail("insertion.height_m", "must be above the patterns' top (" + MapReader::num(floor_m) +
                                     " m): the elements are inserted between it and this height");
  if (const auto from = r.optional<std::string>("from"); from && !from->empty()) {
    s.start_from = beside_scene(s, *from);
    if (!std::filesystem::exists(s.start_from)) r.fail("insertion.from", "no such file or run directory: " + s.start_from);
    if (r.has("particles")) r.fail("insertion.from", "give either from or particles, not both");
    r.resolve("from", s.start_from);
  }
  const YAML::Node list = r.child("particles");
  if (list && !list.IsNull()) {
    if (!list.IsSequence()) r.fail("insertion.particles", "must be a list of {class, position, velocity}");
    for (std::size_t k = 0; k < list.size(); ++k) {
      MapReader e = r.element("particles", k);
      s.placed.push_back(read_placed(e, s));
    }
  }
  r.check_all_used();
}

void check_placed_cores(MapReader& top, const Scene& s) {
  // Elements placed by hand with their cores inside each other would fly apart at the first step
  // (or stop the run at the core guard): refused here, naming both.
  for (std::size_t a = 0; a < s.placed.size(); ++a)
    for (std::size_t b = a + 1; b < s.placed.size(); ++b) {
      const PlacedElement &pa = s.placed[a], &pb = s.placed[b];
      const double rc_a = s.classes[pa.element_class].core_diameter_m / 2, rc_b = s.classes[pb.element_class].core_diameter_m / 2;
      const double d = std::hypot(pa.position_m[0] - pb.position_m[0], pa.position_m[1] - pb.position_m[1],
                                  pa.position_m[2] - pb.position_m[2]);
      const double overlap = (rc_a + rc_b - d) / std::min(rc_a, rc_b);
      if (overlap > s.guards.max_core_interpenetration)
        top.fail("insertion", "particles " + std::to_string(a) + " and " + std::to_string(b) + ": their cores overlap by " +
                                  MapReader::num(overlap) + " of the smaller core radius, more than guards.max_core_interpenetration (" +
                                  MapReader::num(s.guards.max_core_interpenetration) + ")");
    }
}

}  // namespace gsdem
