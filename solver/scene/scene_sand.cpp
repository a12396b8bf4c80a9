// The scene's sand section: the sand, its element table and the table's stiffness.
#include <cmath>
#include <filesystem>

#include "scene/sand_presets.hpp"
#include "scene/scene_sections.hpp"

namespace gsdem {

namespace {

// sand.stiffness_from_elements: each class keeps the stiffness per diameter of its class (the same
// sieve) in the reference table.
void scale_stiffness_per_diameter(Scene& s, MapReader& sand, const std::vector<SieveClass>& sieve, double solid_volume,
                                  const ElementLaw& law, bool paper_reference) {
  // A bed of linear springs under a pressure P strains as P d / k: it has the same stress-strain
  // curve at any element size only when k grows as d. So each class keeps the stiffness per
  // diameter of its class (same sieve) in the reference table: the paper's table for that count
  // where it prints one (unless table: identified), the identification otherwise.
  const int n_ref = s.stiffness_from_elements;
  std::optional<std::vector<ElementClass>> ref;
  if (paper_reference && s.sand != "custom") ref = paper_table(s.sand, n_ref);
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

// The element table: the paper's for this sand and count, or identified from the sieve analysis.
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
      s.sand = p.name;  // "#650" as the paper writes it is "650"
      sand.resolve("preset", p.name);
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
  const bool identified_asked = s.table == "identified";  // the reference table follows what was asked
  if (s.table == "auto") s.table = paper ? "paper" : "identified";
  sand.resolve("table", s.table);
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
    // The element law the table came from, given or the preset's (a paper table has its own).
    sand.resolve("core_ratio", law.core_ratio);
    sand.resolve("core_stiffness_coeff", law.core_stiffness_coeff);
    sand.resolve("shell_to_core_stiffness", law.shell_to_core_stiffness);
  }
  if (s.stiffness_from_elements) scale_stiffness_per_diameter(s, sand, sieve, solid_volume, law, !identified_asked);
  for (ElementClass& c : s.classes) {
    c.core_stiffness_N_per_m *= s.stiffness_scale;
    c.shell_stiffness_N_per_m *= s.stiffness_scale;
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

void read_sand(MapReader& top, Scene& s) {
  MapReader r = top.section("sand");
  if (r.has("preset") && r.has("sieve_file")) r.fail("sand.sieve_file", "give either preset or sieve_file, not both");
  if (const auto file = r.optional<std::string>("sieve_file")) {
    s.sieve_file = beside_scene(s, *file);
    r.resolve("sieve_file", s.sieve_file);
    s.sand = "custom";
  } else {
    // In YAML an unquoted # starts a comment: "preset: #650" gives the key no value at all.
    if (r.has("preset") && r.child("preset").IsNull())
      r.fail("sand.preset", "has no value: in YAML an unquoted # starts a comment, so write preset: \"#650\" "
                            "(quoted) or preset: 650 (on the command line: --set sand.preset=650)");
    s.sand = r.get<std::string>("preset", "650");
  }
  s.elements = r.get<int>("elements", 942);
  if (s.elements < 1) r.fail("sand.elements", "must be at least 1, got " + std::to_string(s.elements));
  if (s.elements > kMaxElements)
    r.fail("sand.elements", std::to_string(s.elements) + " elements is more than one machine holds (at most " +
                                std::to_string(kMaxElements) + ", about 1 KB of memory each)");
  s.table = r.get<std::string>("table", "auto");
  if (s.table != "auto" && s.table != "paper" && s.table != "identified")
    r.fail("sand.table", "must be auto, paper or identified, got '" + s.table + "'");
  if (const auto n = r.optional<int>("stiffness_from_elements")) {
    s.stiffness_from_elements = *n;
    if (s.stiffness_from_elements < 1)
      r.fail("sand.stiffness_from_elements", "must be an element count of at least 1, got " +
                                                 std::to_string(s.stiffness_from_elements));
  }
  s.stiffness_scale = r.positive("stiffness_scale", s.stiffness_scale);
  if (r.has("solid_volume_m3")) s.solid_volume_m3 = r.positive("solid_volume_m3", 1);
  if (r.has("mass_kg") || r.has("density_kg_per_m3")) {
    if (s.solid_volume_m3) r.fail("sand.mass_kg", "give either solid_volume_m3 or mass_kg with density_kg_per_m3");
    s.solid_volume_m3 = r.positive("mass_kg", 1) / r.positive("density_kg_per_m3", 1);
  }
  resolve_classes(s, r);
  r.check_all_used();
}

std::vector<std::string> element_table_warnings(const Scene& s) {
  std::vector<SieveClass> sieve;  // what the table was identified from
  if (!s.sieve_file.empty()) sieve = read_sieve_csv(s.sieve_file);
  else if (s.table == "identified") sieve = sand_preset(s.sand).sieve;
  return element_table_warnings(s.classes, sieve);
}

}  // namespace gsdem
