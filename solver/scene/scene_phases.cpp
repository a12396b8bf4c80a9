// The scene's phases: a fill, then squeezes, holds and releases, each ending at its target or
// its time limit.
#include "scene/scene_sections.hpp"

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

}  // namespace

void read_phases(MapReader& top, Scene& s) {
  const YAML::Node ph = top.child("phases");
  if (!ph || ph.IsNull() || !ph.IsSequence() || ph.size() == 0) top.fail("phases", "required: a list of phases (fill, squeeze, hold, release)");
  for (size_t k = 0; k < ph.size(); ++k) {
    MapReader r = top.element("phases", k);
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

}  // namespace gsdem
