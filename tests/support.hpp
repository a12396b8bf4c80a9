// Helpers shared by the tests: scenes from YAML text, and hand-placed particles.
#pragma once
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <string>

#include "contact/contact_table.hpp"
#include "step/particles.hpp"
#include "scene/scene.hpp"
#include "step/simulation.hpp"

namespace gsdem::test {

// A file of the source tree, by its path there (ctest sets GSDEM_SOURCE_DIR).
inline std::string source_file(const std::string& path) {
  const char* src = std::getenv("GSDEM_SOURCE_DIR");
  return std::string(src ? src : "..") + "/" + path;
}
// The gsdem program beside the test binary (both are built into build/bin), or $GSDEM_BIN.
inline std::string gsdem_program() {
  const char* bin = std::getenv("GSDEM_BIN");
  if (bin) return bin;
  return (std::filesystem::read_symlink("/proc/self/exe").parent_path() / "gsdem").string();
}

// A YAML node as text with its maps' keys sorted, scalars as written: two echoes of a scene compare
// equal when they hold the same keys and values, in whatever order.
inline std::string canonical_yaml(const YAML::Node& n) {
  if (n.IsMap()) {
    std::map<std::string, std::string> sorted;
    for (const auto& kv : n) sorted[kv.first.as<std::string>()] = canonical_yaml(kv.second);
    std::string text = "{";
    for (const auto& [key, value] : sorted) text += key + ": " + value + ", ";
    return text + "}";
  }
  if (n.IsSequence()) {
    std::string text = "[";
    for (const auto& e : n) text += canonical_yaml(e) + ", ";
    return text + "]";
  }
  return n.IsScalar() ? n.Scalar() : "~";
}

// A file under examples/.
inline std::string example(const std::string& name) { return source_file("examples/" + name); }

// A scene from YAML text (missing keys take their defaults).
inline Scene scene_from(const std::string& yaml) { return parse_scene(YAML::Load(yaml), "test scene"); }

// A particle of element class `c` of the scene at x, with velocity v.
inline void place(Particles& p, const Scene& s, int c, const Eigen::Vector3d& x,
                  const Eigen::Vector3d& v = Eigen::Vector3d::Zero()) {
  const ElementClass& ec = s.classes.at(c);
  p.add(static_cast<std::int64_t>(p.size()), c, ec.diameter_m / 2, ec.core_diameter_m / 2,
        element_mass_kg(ec, s.material.density_kg_per_m3), x);
  p.v(p.size() - 1) = v;
}

// A minimal scene: #650 Table 2 classes, the listed effects, no gravity unless listed. `extra` adds
// top-level keys; a block it gives (sand:, material:, phases:) replaces the default one.
inline std::string base_scene(const std::string& effects, const std::string& extra = "") {
  const auto given = [&](const char* key) { return extra.find(std::string("\n") + key) != std::string::npos || extra.rfind(key, 0) == 0; };
  return std::string(given("sand:") ? "" : "sand: {preset: \"650\", elements: 942}\n") +
         std::string(given("material:") ? "" : "material: {restitution: 0.5, friction: 0.5, cohesion_strength_N_per_m: 160}\n") +
         "effects: [" + effects + "]\n" +
         std::string(given("phases:") ? "" : "phases: [{type: fill, max_time_s: 0.01}]\n") + extra;
}

// A scene with the listed effects (restitution 0.5, friction 0.5, cohesion 100 N/m, rolling
// friction 0.1) and the contact table built from it, for the contact-law tests.
struct ContactSetup {
  Scene scene;
  ContactTable table;
  explicit ContactSetup(const std::string& effects,
                        const std::string& material = "{restitution: 0.5, friction: 0.5, "
                                                      "cohesion_strength_N_per_m: 100, rolling_friction: 0.1}")
      : scene(scene_from(base_scene(effects, "material: " + material + "\n"))),
        table(build_contact_table(scene.classes, scene.material, scene.wall_material, scene.effects)) {}
  const PairParams& pair() const { return table.between(2, 2); }  // two class-2 (5.07 mm) elements
};

// Every element finite, inside the flask and under the plate (pressed into a wall by no more than
// `into_wall` of its radius).
inline void require_inside_and_finite(const Simulation& sim, double into_wall = 0.5) {
  const Particles& p = sim.particles();
  const double R = sim.scene().flask.radius_m;
  for (std::size_t i = 0; i < p.size(); ++i) {
    for (int k = 0; k < 3; ++k) {
      REQUIRE(std::isfinite(p.pos[3 * i + k]));
      REQUIRE(std::isfinite(p.vel[3 * i + k]));
    }
    // Elements may overlap a wall by their deformation, never by their radius.
    REQUIRE(std::hypot(p.x(i).x(), p.x(i).y()) < R - (1 - into_wall) * p.radius[i]);
    REQUIRE(p.x(i).z() > (1 - into_wall) * p.radius[i]);
    if (sim.plate().present) REQUIRE(p.x(i).z() < sim.plate().z_m - (1 - into_wall) * p.radius[i]);
  }
}
}  // namespace gsdem::test
