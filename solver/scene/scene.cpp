#include "scene/scene.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>

#include "scene/effects.hpp"
#include "scene/sand_presets.hpp"
#include "scene/scene_sections.hpp"

namespace gsdem {

std::string beside_scene(const Scene& s, const std::string& path) {
  const std::filesystem::path p(path);
  return (p.is_relative() ? std::filesystem::absolute(std::filesystem::path(s.source).parent_path() / p) : p)
      .lexically_normal()
      .string();
}

std::string path_relative_to(const std::string& assignment, const std::filesystem::path& base) {
  static const char* const kPathKeys[] = {"insertion.from", "sand.sieve_file", "output.directory"};
  const auto eq = assignment.find('=');
  if (eq == std::string::npos) return assignment;
  const std::string key = assignment.substr(0, eq), value = assignment.substr(eq + 1);
  const bool path_key = std::find(std::begin(kPathKeys), std::end(kPathKeys), key) != std::end(kPathKeys);
  if (!path_key || value.empty() || !std::filesystem::path(value).is_relative()) return assignment;
  return key + "=" + std::filesystem::absolute(base / value).lexically_normal().string();
}

Scene load_scene(const std::string& path, const std::vector<std::string>& overrides) {
  YAML::Node root = load_yaml_file(path, "scene");
  for (const auto& o : overrides) apply_override(root, path_relative_to(o, std::filesystem::current_path()));
  return parse_scene(root, path);
}

void set_output_directory(Scene& s, const std::string& dir) {
  s.output_dir = std::filesystem::absolute(dir).lexically_normal().string();
  s.resolved_yaml["output"]["directory"] = s.output_dir;
}

namespace {
// material.cohesion_law and its own keys; another law's key is refused, naming its law.
void read_cohesion_law(MapReader& r, Material& m) {
  const std::string name = r.get<std::string>("cohesion_law", cohesion_law_info(m.cohesion_law).name);
  const CohesionLawInfo* law = nullptr;
  std::string known;
  for (const auto& row : kCohesionLaws) {
    if (name == row.name) law = &row;
    known += (known.empty() ? "" : " or ") + std::string(row.name);
  }
  if (!law) r.fail("material.cohesion_law", "must be " + known + ", got '" + name + "'");
  m.cohesion_law = law->law;
  const auto refuse = [&](const char* key, const CohesionLawInfo& owner) {
    if (r.has(key))
      r.fail(std::string("material.") + key, std::string("belongs to the cohesion law '") + owner.name +
                                                  "', and material.cohesion_law is '" + law->name + "'");
  };
  const CohesionLawInfo& bridge = cohesion_law_info(CohesionLaw::kBridge);
  const CohesionLawInfo& sjkr = cohesion_law_info(CohesionLaw::kSjkr);
  if (m.cohesion_law == CohesionLaw::kBridge) {
    refuse(sjkr.strength_key, sjkr);
    m.cohesion_strength_N_per_m = r.non_negative(bridge.strength_key, m.cohesion_strength_N_per_m);
    m.cohesion_rupture_ratio = r.positive("cohesion_rupture_ratio", m.cohesion_rupture_ratio);
    // A bridge that reaches across many shells would make every element every other's neighbour.
    if (m.cohesion_rupture_ratio > 10)
      r.fail("material.cohesion_rupture_ratio", "must be at most 10 (the rupture gap in shell thicknesses), got " +
                                                    MapReader::num(m.cohesion_rupture_ratio));
  } else {
    refuse(bridge.strength_key, bridge);
    refuse("cohesion_rupture_ratio", bridge);
    m.cohesion_energy_density_J_per_m3 = r.non_negative(sjkr.strength_key, m.cohesion_energy_density_J_per_m3);
  }
}

// sjkr pulls k pi a^2 ~ 2 pi k R_eff delta at an overlap delta: at or above the shells' own
// stiffness no overlap in the shell range holds two elements apart, and they fall into their cores.
void check_sjkr_below_shells(MapReader& top, const Scene& s) {
  const double k = s.material.cohesion_energy_density_J_per_m3;
  double limit = std::numeric_limits<double>::infinity();
  const ElementClass* weakest = nullptr;
  for (const auto& a : s.classes)
    for (const auto& b : s.classes) {
      const double ra = a.diameter_m / 2, rb = b.diameter_m / 2;
      const double k_shell = a.shell_stiffness_N_per_m * b.shell_stiffness_N_per_m /
                             (a.shell_stiffness_N_per_m + b.shell_stiffness_N_per_m);
      const double k_max = k_shell / (2 * M_PI * ra * rb / (ra + rb));
      if (k_max < limit) limit = k_max, weakest = &a;
    }
  if (s.wall_material.cohesion)  // a rigid wall: the element's own shell and radius
    for (const auto& a : s.classes) {
      const double k_max = a.shell_stiffness_N_per_m / (2 * M_PI * a.diameter_m / 2);
      if (k_max < limit) limit = k_max, weakest = &a;
    }
  if (weakest && !(k < limit))
    top.fail("material.cohesion_energy_density_J_per_m3",
             MapReader::num(k) + " J/m^3 pulls elements together harder than their shells push them apart (2 pi k "
             "R_eff reaches the shells' stiffness, for the " + MapReader::num(weakest->diameter_m * 1e3) +
             " mm elements): give less than " + MapReader::num(limit) + " J/m^3");
}
}  // namespace

Scene parse_scene(const YAML::Node& root, const std::string& source) {
  Scene s;
  s.source = source;
  MapReader top(root, "", s.source);
  s.name = top.get<std::string>("name", "gsdem");
  s.seed = top.get<unsigned>("seed", 1);

  read_sand(top, s);
  const double default_density = s.sand == "custom" ? 2185 : sand_preset(s.sand).density_kg_per_m3;
  {
    MapReader r = top.section("material");
    Material& m = s.material;
    m.density_kg_per_m3 = r.positive("density_kg_per_m3", default_density);
    // The densest solid, osmium, is 22 590 kg/m^3: far above it is a typo, whose masses and energies
    // would overflow (a run of 1e308 ended in NaN).
    if (m.density_kg_per_m3 > kMaxDensity_kg_per_m3)
      r.fail("material.density_kg_per_m3", "must be at most " + MapReader::num(kMaxDensity_kg_per_m3) +
                                               " kg/m^3 (no solid is denser than 22 590), got " +
                                               MapReader::num(m.density_kg_per_m3));
    m.restitution = r.get<double>("restitution", m.restitution);
    m.friction = r.non_negative("friction", m.friction);
    m.tangential_stiffness_ratio = r.positive("tangential_stiffness_ratio", m.tangential_stiffness_ratio);
    m.rolling_friction = r.non_negative("rolling_friction", m.rolling_friction);
    read_cohesion_law(r, m);
    m.drag_coefficient = r.non_negative("drag_coefficient", m.drag_coefficient);
    m.air_density_kg_per_m3 = r.non_negative("air_density_kg_per_m3", m.air_density_kg_per_m3);
    r.check_all_used();
  }
  {
    MapReader r = top.section("walls");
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
    top.resolve("effects", effect_names(s.effects));
    const auto check_restitution = [&](double e_in, const std::string& key) {
      if ((s.effects & kDamping) && !(e_in > 0.1354 && e_in <= 1))
        top.fail(key, "must be in (0.1354, 1] (a clamped dash-pot cannot go lower), got " + MapReader::num(e_in));
    };
    check_restitution(s.material.restitution, "material.restitution");
    check_restitution(s.wall_material.restitution, "walls.restitution");
    if (s.effects & kCohesion) {
      const CohesionLawInfo& law = cohesion_law_info(s.material.cohesion_law);
      if (!(cohesion_strength(s.material) > 0))
        top.fail(std::string("material.") + law.strength_key, "must be positive when 'cohesion' is an effect");
      s.effects |= law.kernel_bit;
      if (s.material.cohesion_law == CohesionLaw::kSjkr) check_sjkr_below_shells(top, s);
    }
  }
  s.gravity_m_per_s2 = top.non_negative("gravity_m_per_s2", s.gravity_m_per_s2);
  double d_max = 0;
  for (const auto& c : s.classes) d_max = std::max(d_max, c.diameter_m);
  {
    MapReader r = top.section("flask");
    const std::string shape = r.get<std::string>("shape", flask_shape_name(FlaskShape::kCylinder));
    if (shape != flask_shape_name(FlaskShape::kCylinder) && shape != flask_shape_name(FlaskShape::kBox))
      r.fail("flask.shape", "must be cylinder or box (a rectangular molding box), got '" + shape + "'");
    s.flask.shape = shape == flask_shape_name(FlaskShape::kBox) ? FlaskShape::kBox : FlaskShape::kCylinder;
    if (s.flask.shape == FlaskShape::kCylinder) {
      for (const char* key : {"width_m", "depth_m"})
        if (r.has(key)) r.fail(std::string("flask.") + key, "is a box's size: give flask.shape: box, or radius_m alone");
      s.flask.radius_m = r.positive("radius_m", s.flask.radius_m);
    } else {
      if (r.has("radius_m")) r.fail("flask.radius_m", "is a cylinder's size: a box has width_m and depth_m");
      s.flask.width_m = r.positive("width_m", s.flask.width_m);
      s.flask.depth_m = r.positive("depth_m", s.flask.depth_m);
    }
    s.flask.height_m = r.positive("height_m", s.flask.height_m);
    r.check_all_used();
    // A flask is metres at most: a larger size is a slip of units (25 for 0.025), whose grids of
    // cells would not fit in memory.
    for (const auto& [key, size_m] : {std::pair{"radius_m", s.flask.radius_m}, {"width_m", s.flask.width_m},
                                      {"depth_m", s.flask.depth_m}, {"height_m", s.flask.height_m}})
      if (r.has(key) && size_m > kMaxFlaskSize_m)
        r.fail(std::string("flask.") + key, "must be at most " + MapReader::num(kMaxFlaskSize_m) + " m, got " +
                                                MapReader::num(size_m) + " m (sizes are in metres)");
    const Eigen::Vector2d half = footprint_half_size_m(s.flask);
    if (d_max >= 2 * half.minCoeff())
      r.fail(s.flask.shape == FlaskShape::kCylinder ? "flask.radius_m" : half.x() <= half.y() ? "flask.width_m" : "flask.depth_m",
             "the largest element (" + MapReader::num(d_max) + " m) does not fit in the flask");
  }
  read_patterns(top, s);
  read_insertion(top, s);
  {
    MapReader r = top.section("time_step");
    s.scheme = Scheme::kSymplecticEuler;
    const std::string scheme = r.get<std::string>("integrator", "symplectic_euler");
    try {
      s.scheme = parse_scheme(scheme);
    } catch (const std::invalid_argument& e) {
      r.fail("time_step.integrator", e.what());
    }
    r.resolve("integrator", scheme_name(s.scheme));
    if (r.has("dt_s") && r.has("fraction_of_contact_time"))
      r.fail("time_step.dt_s", "give either dt_s or fraction_of_contact_time");
    if (r.has("dt_s")) s.dt_s = r.positive("dt_s", 1);
    else s.dt_fraction = r.positive("fraction_of_contact_time", s.dt_fraction);
    // A dt_s is fixed: adaptive only where asked for, and then it is a contradiction.
    s.dt_adaptive = r.get<bool>("adaptive", s.dt_adaptive && !s.dt_s);
    if (s.dt_adaptive && s.dt_s)
      r.fail("time_step.adaptive", "an adaptive step is a fraction_of_contact_time, not a fixed dt_s");
    const std::string limit = r.get<std::string>("limit", "dense_beds");
    if (limit != "dense_beds" && limit != "single_contact")
      r.fail("time_step.limit", "must be dense_beds or single_contact, got '" + limit + "'");
    s.dt_limit_single_contact = limit == "single_contact";
    r.check_all_used();
  }
  {
    MapReader r = top.section("guards");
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
    MapReader r = top.section("neighbours");
    s.skin_m = r.positive("skin_m", s.skin_m);
    // A larger skin lists pairs far apart: the list grows as skin^3 and nothing gets more exact.
    if (s.skin_m > d_max)
      r.fail("neighbours.skin_m", "must be at most the largest element's diameter (" + MapReader::num(d_max) +
                                      " m), got " + MapReader::num(s.skin_m));
    r.check_all_used();
  }
  read_phases(top, s);
  check_moving_patterns(top, s);
  {
    MapReader r = top.section("output");
    // Written in the scene, the directory is beside the scene file, as every path a scene names; the
    // default, out/NAME, is in the current directory (where the user works, as -o).
    const auto dir = r.optional<std::string>("directory");
    s.output_dir = dir ? beside_scene(s, *dir) : std::filesystem::absolute("out/" + s.name).lexically_normal().string();
    r.resolve("directory", s.output_dir);
    s.output_every_s = r.positive("every_s", s.output_every_s);
    s.history_every_s = r.positive("history_every_s", s.history_every_s);
    s.write_particles = r.get<bool>("particles", s.write_particles);
    s.write_walls = r.get<bool>("walls", s.write_walls);
    s.snapshot_compression = r.get<std::string>("compression", s.snapshot_compression);
    if (s.snapshot_compression != "zlib" && s.snapshot_compression != "lz4" && s.snapshot_compression != "none")
      r.fail("output.compression", "must be zlib, lz4 or none, got '" + s.snapshot_compression + "'");
    s.checkpoint_every_s = r.get<double>("checkpoint_every_s", s.checkpoint_every_s);
    if (!(s.checkpoint_every_s >= 0))
      r.fail("output.checkpoint_every_s", "must be a simulated time in seconds, or 0 for checkpoints only when the run "
                                          "is stopped by a signal; got " + MapReader::num(s.checkpoint_every_s));
    s.layers = r.get<int>("layers", s.layers);
    if (s.layers < 1) r.fail("output.layers", "must be at least 1");
    s.catalyst_every_steps = r.get<int>("catalyst_every_steps", s.catalyst_every_steps);
    if (s.catalyst_every_steps < 1) r.fail("output.catalyst_every_steps", "must be at least 1 (ask the Catalyst scripts every N steps)");
    const YAML::Node scripts = r.child("catalyst");
    if (scripts && !scripts.IsNull()) {
      if (!scripts.IsSequence()) r.fail("output.catalyst", "must be a list of Catalyst script paths");
      for (const auto& n : scripts) {
        if (!n.IsScalar()) r.fail("output.catalyst", "must be a list of Catalyst script paths");
        const std::string script = beside_scene(s, n.Scalar());
        if (!std::filesystem::is_regular_file(script)) r.fail("output.catalyst", "no such Catalyst script: " + script);
        s.catalyst_scripts.push_back(script);
      }
      r.resolve("catalyst", s.catalyst_scripts);
    }
    r.check_all_used();
  }
  top.check_all_used();
  check_placed_cores(top, s);
  // The fully resolved scene, defaults included: what the readers recorded.
  s.resolved_yaml = top.record();
  return s;
}

}  // namespace gsdem
