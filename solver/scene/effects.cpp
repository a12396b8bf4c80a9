#include "scene/effects.hpp"

#include <stdexcept>

namespace gsdem {

namespace {
struct EffectName {
  Effect effect;
  const char* name;
};
constexpr EffectName kNames[] = {{kHcss, "hcss"},         {kDamping, "damping"}, {kFriction, "friction"},
                                 {kCohesion, "cohesion"}, {kRolling, "rolling"}, {kGravity, "gravity"},
                                 {kDrag, "drag"}};
}  // namespace

const std::vector<std::string>& all_effect_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> v;
    for (const auto& e : kNames) v.emplace_back(e.name);
    return v;
  }();
  return names;
}

unsigned parse_effects(const std::vector<std::string>& names) {
  unsigned effects = 0;
  for (const auto& n : names) {
    unsigned found = 0;
    for (const auto& e : kNames)
      if (n == e.name) found = e.effect;
    if (!found) {
      std::string known;
      for (const auto& e : kNames) known += (known.empty() ? "" : ", ") + std::string(e.name);
      throw std::invalid_argument("unknown effect '" + n + "' (known: " + known + ")");
    }
    if (effects & found) throw std::invalid_argument("'" + n + "' is listed twice");
    effects |= found;
  }
  if (!(effects & kHcss))
    throw std::invalid_argument("'hcss' (the normal contact law) is required");
  if ((effects & kRolling) && !(effects & kFriction))
    throw std::invalid_argument("'rolling' needs 'friction' (rolling resistance acts on rolling contacts)");
  return effects;
}

std::vector<std::string> effect_names(unsigned effects) {
  std::vector<std::string> v;
  for (const auto& e : kNames)
    if (effects & e.effect) v.emplace_back(e.name);
  return v;
}

}  // namespace gsdem
