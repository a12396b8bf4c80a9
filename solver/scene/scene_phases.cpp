// The scene's phases: a fill, then squeezes, holds, releases and rams, each ending at its target
// or its time limit. Each type is a row of phase_types(): its name, its own keys (read, checked and
// echoed), which phase it may follow; what it does to a run is its class in step/phases.cpp.
#include <algorithm>

#include "scene/scene_sections.hpp"

namespace gsdem {

namespace {

void read_fill(MapReader& r, Phase& p) {
  p.min_time_s = r.non_negative("min_time_s", 0.2);
  p.kinetic_energy_per_element_J = r.positive("kinetic_energy_per_element_J", p.kinetic_energy_per_element_J);
}
void read_squeeze(MapReader& r, Phase& p) {
  p.speed_m_per_s = r.positive("speed_m_per_s", p.speed_m_per_s);
  p.target_pressure_Pa = r.positive("target_pressure_Pa", p.target_pressure_Pa);
  p.start_gap_m = r.non_negative("start_gap_m", p.start_gap_m);
  p.pressure_filter_s = r.non_negative("pressure_filter_s", p.pressure_filter_s);
}
void read_hold(MapReader& r, Phase& p) {
  p.target_pressure_Pa = r.positive("target_pressure_Pa", p.target_pressure_Pa);
  p.servo_speed_m_per_s = r.positive("servo_speed_m_per_s", p.servo_speed_m_per_s);
  p.pressure_filter_s = r.non_negative("pressure_filter_s", p.pressure_filter_s);
}
void read_release(MapReader& r, Phase& p) { p.speed_m_per_s = r.positive("speed_m_per_s", p.speed_m_per_s); }
void read_ram(MapReader& r, Phase& p) {
  p.rammer_mass_kg = r.positive("rammer_mass_kg", p.rammer_mass_kg);
  p.drop_height_m = r.positive("drop_height_m", p.drop_height_m);
  p.drops = r.get<int>("drops", p.drops);
  if (p.drops < 1) r.fail(r.key("drops"), "must be at least 1, got " + std::to_string(p.drops));
  p.rest_speed_m_per_s = r.positive("rest_speed_m_per_s", p.rest_speed_m_per_s);
  p.start_gap_m = r.non_negative("start_gap_m", p.start_gap_m);
  // The rammer is released start_gap_m above the bed with the speed of its fall from
  // drop_height_m: the rest of the fall, through air, is a closed form.
  if (!(p.start_gap_m < p.drop_height_m))
    r.fail(r.key("start_gap_m"), "must be below drop_height_m (" + MapReader::num(p.drop_height_m) + " m), got " +
                                     MapReader::num(p.start_gap_m));
}

struct PhaseTypeInfo {
  PhaseType type;
  const char* name;
  double default_max_time_s;
  void (*read)(MapReader&, Phase&);  // its own keys
  // The types it may follow (none: it must be first), and what the refusal says.
  std::vector<PhaseType> follows;
  const char* order_rule;
};

constexpr PhaseType kAnyPhase[] = {PhaseType::kFill, PhaseType::kSqueeze, PhaseType::kHold, PhaseType::kRelease,
                                    PhaseType::kRam};

const std::vector<PhaseTypeInfo>& phase_types() {
  static const std::vector<PhaseTypeInfo> types = {
      {PhaseType::kFill, "fill", 0.6, read_fill, {}, "fill must be the first phase"},
      {PhaseType::kSqueeze, "squeeze", 2.0, read_squeeze, {std::begin(kAnyPhase), std::end(kAnyPhase)}, ""},
      {PhaseType::kHold, "hold", 0.05, read_hold, {PhaseType::kSqueeze, PhaseType::kHold}, "hold must follow a squeeze"},
      {PhaseType::kRelease, "release", 0.05, read_release,
       {PhaseType::kSqueeze, PhaseType::kHold, PhaseType::kRelease, PhaseType::kRam},
       "release must follow a squeeze, hold or ram"},
      {PhaseType::kRam, "ram", 1.0, read_ram, {std::begin(kAnyPhase), std::end(kAnyPhase)}, ""},
  };
  return types;
}

const PhaseTypeInfo& info(PhaseType t) {
  for (const auto& row : phase_types())
    if (row.type == t) return row;
  return phase_types().front();
}

}  // namespace

const char* phase_name(PhaseType t) { return info(t).name; }

double phases_max_time_s(const Scene& s) {
  double t = 0;
  for (const Phase& p : s.phases) t += p.max_time_s;
  return t;
}

void read_phases(MapReader& top, Scene& s) {
  std::string known;
  for (const auto& row : phase_types()) known += (known.empty() ? "" : ", ") + std::string(row.name);
  const YAML::Node ph = top.child("phases");
  if (!ph || ph.IsNull() || !ph.IsSequence() || ph.size() == 0) top.fail("phases", "required: a list of phases (" + known + ")");
  for (size_t k = 0; k < ph.size(); ++k) {
    MapReader r = top.element("phases", k);
    if (!r.has("type")) r.fail(r.key("type"), "required (" + known + ")");
    const std::string name = r.get<std::string>("type", "");
    const PhaseTypeInfo* type = nullptr;
    for (const auto& row : phase_types())
      if (name == row.name) type = &row;
    if (!type) r.fail(r.key("type"), "unknown phase '" + name + "' (known: " + known + ")");
    Phase p;
    p.type = type->type;
    p.max_time_s = r.positive("max_time_s", type->default_max_time_s);
    type->read(r, p);
    r.check_all_used();
    if (p.type == PhaseType::kRam && (!(s.effects & kGravity) || !(s.gravity_m_per_s2 > 0)))
      r.fail(r.key("type"), "a ram needs the gravity effect and gravity_m_per_s2 > 0: the rammer falls by it and "
                            "rests by its weight");
    if (k == 0) {
      if (p.type != PhaseType::kFill && s.start_from.empty())
        r.fail(r.key("type"), "the first phase must be a fill (or start from a saved packing: insertion.from)");
    } else {
      const auto& may = type->follows;
      if (std::find(may.begin(), may.end(), s.phases.back().type) == may.end()) r.fail(r.key("type"), type->order_rule);
    }
    s.phases.push_back(p);
  }
}

}  // namespace gsdem
