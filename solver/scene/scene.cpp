#include "scene/scene.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "scene/effects.hpp"
#include "scene/sand_presets.hpp"
#include "scene/yaml_reader.hpp"

namespace gsdem {

const char* phase_name(PhaseType t) {
  switch (t) {
    case PhaseType::kFill: return "fill";
    case PhaseType::kSqueeze: return "squeeze";
    case PhaseType::kHold: return "hold";
    case PhaseType::kRelease: return "release";
  }
  return "?";
}

namespace {

PhaseType parse_phase_type(MapReader& r, const std::string& type) {
  if (type == "fill") return PhaseType::kFill;
  if (type == "squeeze") return PhaseType::kSqueeze;
  if (type == "hold") return PhaseType::kHold;
  if (type == "release") return PhaseType::kRelease;
  r.fail(r.key("type"), "unknown phase '" + type + "' (known: fill, squeeze, hold, release)");
}

void resolve_classes(Scene& s, MapReader& sand) {
  ElementLaw law;
  double solid_volume = 0;
  std::vector<SieveClass> sieve;
  if (!s.sieve_file.empty()) {
    try {
      sieve = read_sieve_csv(s.sieve_file);
    } catch (const std::invalid_argument& e) {
      sand.fail(sand.key("sieve_file"), e.what());
    }
    if (!s.solid_volume_m3) sand.fail(sand.key("solid_volume_m3"), "required with sieve_file (the solid to conserve, eq. 4)");
    solid_volume = *s.solid_volume_m3;
    s.sand = "custom";
  } else {
    try {
      const SandPreset& p = sand_preset(s.sand);
      sieve = p.sieve;
      law = p.law;
      solid_volume = s.solid_volume_m3.value_or(p.solid_volume_m3);
    } catch (const std::invalid_argument& e) {
      sand.fail(sand.key("preset"), e.what());
    }
  }
  // Optional overrides of the preset's element law (needed for a sieve file's sand).
  if (sand.has("core_ratio")) {
    law.core_ratio = sand.positive("core_ratio", 1);
    if (law.core_ratio > 1) sand.fail("sand.core_ratio", "must be at most 1 (the core is inside the element)");
  }
  if (sand.has("core_stiffness_coeff")) law.core_stiffness_coeff = sand.positive("core_stiffness_coeff", 1);
  if (sand.has("shell_to_core_stiffness")) law.shell_to_core_stiffness = sand.positive("shell_to_core_stiffness", 1);
  s.law = law;
  std::optional<std::vector<ElementClass>> paper;
  if (s.sand != "custom") paper = paper_table(s.sand, s.elements);
  if (s.table == "paper" && !paper)
    sand.fail(sand.key("table"), "the paper prints no table for sand " + s.sand + " with " +
                                     std::to_string(s.elements) + " elements (it has 650/942, 650/3181, "
                                     "silica/1017, M650/961, M950/2998)");
  if (s.table == "auto") s.table = paper ? "paper" : "identified";
  if (s.table == "paper") {
    for (const char* k : {"core_ratio", "core_stiffness_coeff", "shell_to_core_stiffness"})
      if (sand.has(k))
        sand.fail(sand.key(k), "the paper's table for sand " + s.sand + " with " + std::to_string(s.elements) +
                                   " elements has its own element law; set sand.table: identified to derive the "
                                   "elements with this one (eq. 4-6)");
    s.classes = *paper;
  } else {
    try {
      s.classes = identify_elements(sieve, s.elements, solid_volume, law);
    } catch (const std::invalid_argument& e) {
      sand.fail(sand.key("elements"), e.what());
    }
  }
  if (s.stiffness_from_elements) {
    // A bed of linear springs under a pressure P strains as P d / k: it has the same stress-strain
    // curve at any element size only when k grows as d. So each class keeps the stiffness per
    // diameter of its class (same sieve) in the reference table: the paper's table for that count
    // where it prints one (unless table: identified), the identification otherwise.
    const int n_ref = s.stiffness_from_elements;
    std::optional<std::vector<ElementClass>> ref;
    if (s.table != "identified" && s.sand != "custom") ref = paper_table(s.sand, n_ref);
    if (!ref) {
      try {
        ref = identify_elements(sieve, n_ref, solid_volume, law);
      } catch (const std::invalid_argument& e) {
        sand.fail(sand.key("stiffness_from_elements"), e.what());
      }
    }
    for (ElementClass& c : s.classes) {
      const ElementClass* r = nullptr;
      for (const ElementClass& rc : *ref)
        if (std::abs(rc.sieve_mm - c.sieve_mm) < 1e-9) r = &rc;
      if (!r)
        sand.fail(sand.key("stiffness_from_elements"),
                  "the " + std::to_string(n_ref) + "-element table has no class from the " +
                      MapReader::num(c.sieve_mm) + " mm sieve to scale the stiffness of (it has " +
                      std::to_string(ref->size()) + " classes); choose a count that keeps every class");
      const double scale = c.diameter_m / r->diameter_m;
      c.core_stiffness_N_per_m = r->core_stiffness_N_per_m * scale;
      c.shell_stiffness_N_per_m = r->shell_stiffness_N_per_m * scale;
    }
  }
  // Finite inputs can still overflow in the derived stiffnesses (shell_to_core_stiffness: 1e308).
  for (const ElementClass& c : s.classes)
    if (!(std::isfinite(c.core_stiffness_N_per_m) && std::isfinite(c.shell_stiffness_N_per_m) &&
          c.shell_stiffness_N_per_m > 0 && c.diameter_m > 0))
      sand.fail(sand.key(sand.has("shell_to_core_stiffness") ? "shell_to_core_stiffness" : "core_stiffness_coeff"),
                "gives an element of diameter " + MapReader::num(c.diameter_m) + " m a core stiffness of " +
                    MapReader::num(c.core_stiffness_N_per_m) + " and a shell stiffness of " +
                    MapReader::num(c.shell_stiffness_N_per_m) + " N/m: not finite and positive");
}

}  // namespace

Scene load_scene(const std::string& path, const std::vector<std::string>& overrides) {
  YAML::Node root = load_yaml_file(path, "scene");
  for (const auto& o : overrides) apply_override(root, o);
  return parse_scene(root, path);
}

void set_output_directory(Scene& s, const std::string& dir) {
  s.output_dir = dir;
  s.resolved_yaml["output"]["directory"] = dir;
}

Scene parse_scene(const YAML::Node& root, const std::string& source) {
  Scene s;
  s.source = source;
  MapReader top(root, "", s.source);
  s.name = top.get<std::string>("name", "gsdem");
  s.seed = top.get<unsigned>("seed", 1);

  {
    MapReader r(top.child("sand"), "sand", s.source);
    if (r.has("preset") && r.has("sieve_file")) r.fail("sand.sieve_file", "give either preset or sieve_file, not both");
    s.sieve_file = r.get<std::string>("sieve_file", "");
    // A relative sieve file is found beside the scene file.
    if (!s.sieve_file.empty() && std::filesystem::path(s.sieve_file).is_relative())
      s.sieve_file = (std::filesystem::path(source).parent_path() / s.sieve_file).string();
    s.sand = r.get<std::string>("preset", s.sieve_file.empty() ? "650" : "custom");
    s.elements = r.get<int>("elements", 942);
    if (s.elements < 1) r.fail("sand.elements", "must be at least 1, got " + std::to_string(s.elements));
    if (s.elements > kMaxElements)
      r.fail("sand.elements", std::to_string(s.elements) + " elements is more than one machine holds (at most " +
                                  std::to_string(kMaxElements) + ", about 1 KB of memory each)");
    s.table = r.get<std::string>("table", "auto");
    if (s.table != "auto" && s.table != "paper" && s.table != "identified")
      r.fail("sand.table", "must be auto, paper or identified, got '" + s.table + "'");
    if (r.has("stiffness_from_elements")) {
      s.stiffness_from_elements = r.get<int>("stiffness_from_elements", 0);
      if (s.stiffness_from_elements < 1)
        r.fail("sand.stiffness_from_elements", "must be an element count of at least 1, got " +
                                                   std::to_string(s.stiffness_from_elements));
    }
    if (r.has("solid_volume_m3")) s.solid_volume_m3 = r.positive("solid_volume_m3", 1);
    if (r.has("mass_kg") || r.has("density_kg_per_m3")) {
      if (s.solid_volume_m3) r.fail("sand.mass_kg", "give either solid_volume_m3 or mass_kg with density_kg_per_m3");
      s.solid_volume_m3 = r.positive("mass_kg", 1) / r.positive("density_kg_per_m3", 1);
    }
    resolve_classes(s, r);
    r.check_all_used();
  }
  const double default_density = s.sand == "custom" ? 2185 : sand_preset(s.sand).density_kg_per_m3;
  {
    MapReader r(top.child("material"), "material", s.source);
    Material& m = s.material;
    m.density_kg_per_m3 = r.positive("density_kg_per_m3", default_density);
    m.restitution = r.get<double>("restitution", m.restitution);
    m.friction = r.non_negative("friction", m.friction);
    m.tangential_stiffness_ratio = r.positive("tangential_stiffness_ratio", m.tangential_stiffness_ratio);
    m.rolling_friction = r.non_negative("rolling_friction", m.rolling_friction);
    m.cohesion_strength_N_per_m = r.non_negative("cohesion_strength_N_per_m", m.cohesion_strength_N_per_m);
    m.cohesion_rupture_ratio = r.positive("cohesion_rupture_ratio", m.cohesion_rupture_ratio);
    // A bridge that reaches across many shells would make every element every other's neighbour.
    if (m.cohesion_rupture_ratio > 10)
      r.fail("material.cohesion_rupture_ratio", "must be at most 10 (the rupture gap in shell thicknesses), got " +
                                                    MapReader::num(m.cohesion_rupture_ratio));
    m.drag_coefficient = r.non_negative("drag_coefficient", m.drag_coefficient);
    m.air_density_kg_per_m3 = r.non_negative("air_density_kg_per_m3", m.air_density_kg_per_m3);
    r.check_all_used();
  }
  {
    MapReader r(top.child("walls"), "walls", s.source);
    s.wall_material.restitution = r.get<double>("restitution", s.wall_material.restitution);
    s.wall_material.friction = r.non_negative("friction", s.wall_material.friction);
    s.wall_material.cohesion = r.get<bool>("cohesion", s.wall_material.cohesion);
    r.check_all_used();
  }
  {
    const YAML::Node e = top.child("effects");
    if (!e || e.IsNull()) top.fail("effects", "required: list the effects to simulate, e.g. [hcss, damping, friction, cohesion, gravity]");
    if (!e.IsSequence()) top.fail("effects", "must be a list of names");
    for (const auto& n : e) {
      if (!n.IsScalar()) top.fail("effects", "must be a list of names");
      s.effect_list.push_back(n.Scalar());
    }
    try {
      s.effects = parse_effects(s.effect_list);
    } catch (const std::invalid_argument& ex) {
      top.fail("effects", ex.what());
    }
    const auto check_restitution = [&](double e_in, const std::string& key) {
      if ((s.effects & kDamping) && !(e_in > 0.1354 && e_in <= 1))
        top.fail(key, "must be in (0.1354, 1] (a clamped dash-pot cannot go lower), got " + MapReader::num(e_in));
    };
    check_restitution(s.material.restitution, "material.restitution");
    check_restitution(s.wall_material.restitution, "walls.restitution");
    if ((s.effects & kCohesion) && s.material.cohesion_strength_N_per_m <= 0)
      top.fail("material.cohesion_strength_N_per_m", "must be positive when 'cohesion' is an effect");
  }
  s.gravity_m_per_s2 = top.non_negative("gravity_m_per_s2", s.gravity_m_per_s2);
  double d_max = 0;
  for (const auto& c : s.classes) d_max = std::max(d_max, c.diameter_m);
  {
    MapReader r(top.child("flask"), "flask", s.source);
    s.flask.radius_m = r.positive("radius_m", s.flask.radius_m);
    s.flask.height_m = r.positive("height_m", s.flask.height_m);
    r.check_all_used();
    if (d_max >= 2 * s.flask.radius_m)
      r.fail("flask.radius_m", "the largest element (" + MapReader::num(d_max) + " m) does not fit in the flask");
  }
  {
    MapReader r(top.child("insertion"), "insertion", s.source);
    s.insertion_height_m = r.positive("height_m", s.flask.height_m);
    if (s.insertion_height_m > s.flask.height_m)
      r.fail("insertion.height_m", "must be at most the flask's height (" + MapReader::num(s.flask.height_m) +
                                       " m): the elements are inserted inside the flask");
    s.start_from = r.get<std::string>("from", "");
    if (!s.start_from.empty()) {
      // Like a sieve file, a relative path is found beside the scene file.
      if (std::filesystem::path(s.start_from).is_relative())
        s.start_from = (std::filesystem::path(source).parent_path() / s.start_from).string();
      if (!std::filesystem::exists(s.start_from))
        r.fail("insertion.from", "no such file or run directory: " + s.start_from);
      if (r.has("particles")) r.fail("insertion.from", "give either from or particles, not both");
    }
    const YAML::Node list = r.child("particles");
    if (list && !list.IsNull()) {
      if (!list.IsSequence()) r.fail("insertion.particles", "must be a list of {class, position, velocity}");
      for (size_t k = 0; k < list.size(); ++k) {
        MapReader e(list[k], "insertion.particles." + std::to_string(k), s.source);
        PlacedElement pe;
        pe.element_class = e.get<int>("class", 0);
        if (pe.element_class < 0 || pe.element_class >= static_cast<int>(s.classes.size()))
          e.fail(e.key("class"), "must name a row of the element table, 0.." + std::to_string(s.classes.size() - 1));
        const auto vec3 = [&](const char* key, double* out, bool required) {
          const YAML::Node v = e.child(key);
          if (!v || v.IsNull()) {
            if (required) e.fail(e.key(key), "required: [x, y, z] in m");
            return;
          }
          if (!v.IsSequence() || v.size() != 3) e.fail(e.key(key), "must be a list of three numbers");
          try {
            for (int c = 0; c < 3; ++c) out[c] = v[c].as<double>();
          } catch (const YAML::Exception&) {
            e.fail(e.key(key), "must be a list of three numbers");
          }
          for (int c = 0; c < 3; ++c)
            if (!std::isfinite(out[c])) e.fail(e.key(key), "must be a list of three finite numbers");
        };
        vec3("position", pe.position_m, true);
        vec3("velocity", pe.velocity_m_per_s, false);
        e.check_all_used();
        const double r_e = s.classes[pe.element_class].diameter_m / 2;
        if (std::hypot(pe.position_m[0], pe.position_m[1]) > s.flask.radius_m - r_e || pe.position_m[2] < r_e ||
            pe.position_m[2] > s.flask.height_m - r_e)
          e.fail(e.key("position"), "the element is not inside the flask");
        s.placed.push_back(pe);
      }
    }
    r.check_all_used();
  }
  {
    MapReader r(top.child("time_step"), "time_step", s.source);
    s.scheme = Scheme::kSymplecticEuler;
    const std::string scheme = r.get<std::string>("integrator", "symplectic_euler");
    try {
      s.scheme = parse_scheme(scheme);
    } catch (const std::invalid_argument& e) {
      r.fail("time_step.integrator", e.what());
    }
    if (r.has("dt_s")) s.dt_s = r.positive("dt_s", 1);
    s.dt_fraction = r.positive("fraction_of_contact_time", s.dt_fraction);
    const std::string limit = r.get<std::string>("limit", "dense_beds");
    if (limit != "dense_beds" && limit != "single_contact")
      r.fail("time_step.limit", "must be dense_beds or single_contact, got '" + limit + "'");
    s.dt_limit_single_contact = limit == "single_contact";
    if (r.has("dt_s") && r.has("fraction_of_contact_time"))
      r.fail("time_step.dt_s", "give either dt_s or fraction_of_contact_time");
    r.check_all_used();
  }
  {
    MapReader r(top.child("guards"), "guards", s.source);
    GuardLimits& g = s.guards;
    g.max_shell_per_step = r.positive("max_shell_per_step", g.max_shell_per_step);
    g.max_core_interpenetration = r.positive("max_core_interpenetration", g.max_core_interpenetration);
    const std::string policy = r.get<std::string>("on_core_interpenetration", "stop");
    if (policy != "stop" && policy != "warn")
      r.fail("guards.on_core_interpenetration", "must be stop or warn, got '" + policy + "'");
    g.stop_on_core_interpenetration = policy == "stop";
    r.check_all_used();
  }
  {
    MapReader r(top.child("neighbours"), "neighbours", s.source);
    s.skin_m = r.positive("skin_m", s.skin_m);
    // A larger skin lists pairs far apart: the list grows as skin^3 and nothing gets more exact.
    if (s.skin_m > d_max)
      r.fail("neighbours.skin_m", "must be at most the largest element's diameter (" + MapReader::num(d_max) +
                                      " m), got " + MapReader::num(s.skin_m));
    r.check_all_used();
  }
  {
    const YAML::Node ph = top.child("phases");
    if (!ph || ph.IsNull() || !ph.IsSequence() || ph.size() == 0) top.fail("phases", "required: a list of phases (fill, squeeze, hold, release)");
    for (size_t k = 0; k < ph.size(); ++k) {
      MapReader r(ph[k], "phases." + std::to_string(k), s.source);
      Phase p;
      if (!r.has("type")) r.fail(r.key("type"), "required (fill, squeeze, hold or release)");
      p.type = parse_phase_type(r, r.get<std::string>("type", ""));
      p.max_time_s = r.positive("max_time_s", p.type == PhaseType::kFill ? 0.6 : p.type == PhaseType::kSqueeze ? 2.0 : 0.05);
      if (p.type == PhaseType::kFill) {
        p.min_time_s = r.non_negative("min_time_s", 0.2);
        p.kinetic_energy_per_element_J = r.positive("kinetic_energy_per_element_J", p.kinetic_energy_per_element_J);
      }
      if (p.type == PhaseType::kSqueeze || p.type == PhaseType::kRelease)
        p.speed_m_per_s = r.positive("speed_m_per_s", p.speed_m_per_s);
      if (p.type == PhaseType::kSqueeze || p.type == PhaseType::kHold)
        p.target_pressure_Pa = r.positive("target_pressure_Pa", p.target_pressure_Pa);
      if (p.type == PhaseType::kSqueeze) p.start_gap_m = r.non_negative("start_gap_m", p.start_gap_m);
      if (p.type == PhaseType::kHold) p.servo_speed_m_per_s = r.positive("servo_speed_m_per_s", p.servo_speed_m_per_s);
      if (p.type == PhaseType::kSqueeze || p.type == PhaseType::kHold)
        p.pressure_filter_s = r.non_negative("pressure_filter_s", p.pressure_filter_s);
      r.check_all_used();
      if (p.type == PhaseType::kFill && k != 0) r.fail(r.key("type"), "fill must be the first phase");
      if (p.type != PhaseType::kFill && k == 0 && s.start_from.empty())
        r.fail(r.key("type"), "the first phase must be a fill (or start from a saved packing: insertion.from)");
      if (p.type == PhaseType::kHold && s.phases.back().type != PhaseType::kSqueeze && s.phases.back().type != PhaseType::kHold)
        r.fail(r.key("type"), "hold must follow a squeeze");
      if (p.type == PhaseType::kRelease && s.phases.back().type == PhaseType::kFill)
        r.fail(r.key("type"), "release must follow a squeeze or hold");
      s.phases.push_back(p);
    }
  }
  {
    MapReader r(top.child("output"), "output", s.source);
    s.output_dir = r.get<std::string>("directory", "out/" + s.name);
    s.output_every_s = r.positive("every_s", s.output_every_s);
    s.history_every_s = r.positive("history_every_s", s.history_every_s);
    s.write_particles = r.get<bool>("particles", s.write_particles);
    s.write_walls = r.get<bool>("walls", s.write_walls);
    s.layers = r.get<int>("layers", s.layers);
    if (s.layers < 1) r.fail("output.layers", "must be at least 1");
    s.catalyst_every_steps = r.get<int>("catalyst_every_steps", s.catalyst_every_steps);
    if (s.catalyst_every_steps < 1) r.fail("output.catalyst_every_steps", "must be at least 1 (ask the Catalyst scripts every N steps)");
    const YAML::Node scripts = r.child("catalyst");
    if (scripts && !scripts.IsNull()) {
      if (!scripts.IsSequence()) r.fail("output.catalyst", "must be a list of Catalyst script paths");
      for (const auto& n : scripts) {
        if (!n.IsScalar()) r.fail("output.catalyst", "must be a list of Catalyst script paths");
        std::filesystem::path script = n.Scalar();
        // A relative script is found beside the scene file.
        if (script.is_relative()) script = std::filesystem::path(source).parent_path() / script;
        if (!std::filesystem::is_regular_file(script)) r.fail("output.catalyst", "no such Catalyst script: " + script.string());
        s.catalyst_scripts.push_back(script.string());
      }
    }
    r.check_all_used();
  }
  top.check_all_used();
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

  // The fully resolved scene, defaults included.
  YAML::Node y;
  y["name"] = s.name;
  y["seed"] = s.seed;
  y["sand"]["preset"] = s.sand;
  if (!s.sieve_file.empty()) y["sand"]["sieve_file"] = s.sieve_file;
  y["sand"]["elements"] = s.elements;
  y["sand"]["table"] = s.table;
  if (s.stiffness_from_elements) y["sand"]["stiffness_from_elements"] = s.stiffness_from_elements;
  if (s.table == "identified") {  // a paper table has its own element law
    y["sand"]["core_ratio"] = s.law.core_ratio;
    y["sand"]["core_stiffness_coeff"] = s.law.core_stiffness_coeff;
    y["sand"]["shell_to_core_stiffness"] = s.law.shell_to_core_stiffness;
  }
  const Material& m = s.material;
  y["material"]["density_kg_per_m3"] = m.density_kg_per_m3;
  y["material"]["restitution"] = m.restitution;
  y["material"]["friction"] = m.friction;
  y["material"]["tangential_stiffness_ratio"] = m.tangential_stiffness_ratio;
  y["material"]["rolling_friction"] = m.rolling_friction;
  y["material"]["cohesion_strength_N_per_m"] = m.cohesion_strength_N_per_m;
  y["material"]["cohesion_rupture_ratio"] = m.cohesion_rupture_ratio;
  y["material"]["drag_coefficient"] = m.drag_coefficient;
  y["material"]["air_density_kg_per_m3"] = m.air_density_kg_per_m3;
  y["walls"]["restitution"] = s.wall_material.restitution;
  y["walls"]["friction"] = s.wall_material.friction;
  y["walls"]["cohesion"] = s.wall_material.cohesion;
  for (const auto& e : effect_names(s.effects)) y["effects"].push_back(e);
  y["gravity_m_per_s2"] = s.gravity_m_per_s2;
  y["flask"]["radius_m"] = s.flask.radius_m;
  y["flask"]["height_m"] = s.flask.height_m;
  y["insertion"]["height_m"] = s.insertion_height_m;
  if (!s.start_from.empty()) y["insertion"]["from"] = s.start_from;
  for (const auto& pe : s.placed) {
    YAML::Node n;
    n["class"] = pe.element_class;
    for (int c = 0; c < 3; ++c) n["position"].push_back(pe.position_m[c]);
    for (int c = 0; c < 3; ++c) n["velocity"].push_back(pe.velocity_m_per_s[c]);
    y["insertion"]["particles"].push_back(n);
  }
  y["time_step"]["integrator"] = scheme_name(s.scheme);
  y["time_step"]["limit"] = s.dt_limit_single_contact ? "single_contact" : "dense_beds";
  if (s.dt_s) y["time_step"]["dt_s"] = *s.dt_s;
  else y["time_step"]["fraction_of_contact_time"] = s.dt_fraction;
  y["neighbours"]["skin_m"] = s.skin_m;
  y["guards"]["max_shell_per_step"] = s.guards.max_shell_per_step;
  y["guards"]["max_core_interpenetration"] = s.guards.max_core_interpenetration;
  y["guards"]["on_core_interpenetration"] = s.guards.stop_on_core_interpenetration ? "stop" : "warn";
  for (const auto& p : s.phases) {
    YAML::Node n;
    n["type"] = phase_name(p.type);
    n["max_time_s"] = p.max_time_s;
    if (p.type == PhaseType::kFill) {
      n["min_time_s"] = p.min_time_s;
      n["kinetic_energy_per_element_J"] = p.kinetic_energy_per_element_J;
    }
    if (p.type == PhaseType::kSqueeze || p.type == PhaseType::kRelease) n["speed_m_per_s"] = p.speed_m_per_s;
    if (p.type == PhaseType::kSqueeze || p.type == PhaseType::kHold) n["target_pressure_Pa"] = p.target_pressure_Pa;
    if (p.type == PhaseType::kSqueeze) n["start_gap_m"] = p.start_gap_m;
    if (p.type == PhaseType::kHold) n["servo_speed_m_per_s"] = p.servo_speed_m_per_s;
    if (p.type == PhaseType::kSqueeze || p.type == PhaseType::kHold) n["pressure_filter_s"] = p.pressure_filter_s;
    y["phases"].push_back(n);
  }
  y["output"]["directory"] = s.output_dir;
  y["output"]["every_s"] = s.output_every_s;
  y["output"]["history_every_s"] = s.history_every_s;
  y["output"]["particles"] = s.write_particles;
  y["output"]["walls"] = s.write_walls;
  y["output"]["layers"] = s.layers;
  for (const auto& c : s.catalyst_scripts) y["output"]["catalyst"].push_back(c);
  y["output"]["catalyst_every_steps"] = s.catalyst_every_steps;
  s.resolved_yaml = y;
  return s;
}

}  // namespace gsdem
