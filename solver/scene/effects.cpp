#include "scene/effects.hpp"

#include <stdexcept>

namespace gsdem {

const std::vector<std::string>& all_effect_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> v;
    for (const auto& e : kEffects) v.emplace_back(e.name);
    return v;
  }();
  return names;
}

namespace {
const char* name_of(unsigned effect) {
  for (const auto& e : kEffects)
    if (e.effect == effect) return e.name;
  return "?";
}
}  // namespace

unsigned parse_effects(const std::vector<std::string>& names) {
  unsigned effects = 0;
  for (const auto& n : names) {
    unsigned found = 0;
    for (const auto& e : kEffects)
      if (n == e.name) found = e.effect;
    if (!found) {
      std::string known;
      for (const auto& e : kEffects) known += (known.empty() ? "" : ", ") + std::string(e.name);
      throw std::invalid_argument("unknown effect '" + n + "' (known: " + known + ")");
    }
    if (effects & found) throw std::invalid_argument("'" + n + "' is listed twice");
    effects |= found;
  }
  if (!(effects & kHcss))
    throw std::invalid_argument("'hcss' (the normal contact law) is required");
  for (const auto& e : kEffects)
    for (unsigned bit = 1; bit; bit <<= 1)
      if ((effects & e.effect) && (e.requires & bit) && !(effects & bit))
        throw std::invalid_argument("'" + std::string(e.name) + "' needs '" + name_of(bit) + "' (" + e.why_required +
                                    ")");
  return effects;
}

std::vector<std::string> effect_names(unsigned effects) {
  std::vector<std::string> v;
  for (const auto& e : kEffects)
    if (effects & e.effect) v.emplace_back(e.name);
  return v;
}

}  // namespace gsdem
