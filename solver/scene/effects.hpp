// The physical effects a scene can switch on, and what each one asks of the rest of the solver.
//
// The scene lists them by name; the contact kernel is instantiated at compile time for exactly the
// chosen set (forces.cpp), so a switched-off effect has neither a branch nor storage in the inner
// loop. kEffects below is the one place that says, per effect, what it needs: the effects it cannot
// run without, the contact history it keeps, whether it acts across a gap (the neighbour list's
// reach), whether it shapes the force kernel. The scene reader, the neighbour list, the force loop
// and `gsdem check`'s memory estimate read it; adding an effect is a row here and its piece under
// contact/ (or a per-particle force in forces.cpp).
#pragma once
#include <string>
#include <vector>

namespace gsdem {

enum Effect : unsigned {
  kHcss = 1u << 0,      // Hard-Core/Soft-Shell normal elasticity (paper Fig. 1); always required
  kDamping = 1u << 1,   // normal (and tangential) dash-pot from the restitution coefficient
  kFriction = 1u << 2,  // Cundall-Strack tangential spring, dash-pot and Coulomb slider
  kCohesion = 1u << 3,  // bentonite shell cohesion
  kRolling = 1u << 4,   // rolling resistance torque
  kGravity = 1u << 5,   // body force m g
  kDrag = 1u << 6,      // air drag f_d of paper eq. 1 (zero for squeeze molding)
  // Not an effect of its own: the cohesion's law when it is sjkr (material.cohesion_law,
  // material.hpp), a bit so that the force kernel is compiled for it. Set with kCohesion.
  kSjkr = 1u << 7,
};
// The bits of the cohesion laws other than the default (material.hpp's kCohesionLaws).
inline constexpr unsigned kCohesionLawBits = kSjkr;

struct EffectInfo {
  Effect effect;
  const char* name;              // as a scene lists it
  unsigned requires;             // effects it cannot run without
  const char* why_required;      // the message's reason when one is missing
  int contact_history_doubles;   // doubles kept per contact (pair and wall) while it lasts
  bool acts_across_gap;          // pulls beyond touching: pairs are found out to the table's range_m
  bool shapes_force_kernel;      // a kernel instance with and one without it (else: not in the loop)
};

inline constexpr EffectInfo kEffects[] = {
    {kHcss, "hcss", 0, "", 0, false, false},  // in every kernel
    {kDamping, "damping", 0, "", 0, false, true},
    {kFriction, "friction", 0, "", 3, false, true},  // the tangential spring force, N
    {kCohesion, "cohesion", 0, "", 0, true, true},
    {kRolling, "rolling", kFriction, "rolling resistance acts on rolling contacts, which friction makes", 0, false,
     true},
    {kGravity, "gravity", 0, "", 0, false, false},  // the integrator's body force
    {kDrag, "drag", 0, "", 0, false, true},         // per particle, inside the force loop
};

// The union of the effects whose rows have `flag` set.
constexpr unsigned effects_where(bool EffectInfo::*flag) {
  unsigned e = 0;
  for (const auto& row : kEffects)
    if (row.*flag) e |= row.effect;
  return e;
}
inline constexpr unsigned kForceKernelEffects = effects_where(&EffectInfo::shapes_force_kernel) | kCohesionLawBits;
inline constexpr unsigned kAcrossGapEffects = effects_where(&EffectInfo::acts_across_gap);

// Doubles of history per contact for a set of effects.
constexpr int contact_history_doubles(unsigned effects) {
  int n = 0;
  for (const auto& row : kEffects)
    if (effects & row.effect) n += row.contact_history_doubles;
  return n;
}

// Whether every effect of the set has what it requires (hcss included).
constexpr bool runnable(unsigned effects) {
  if (!(effects & kHcss)) return false;
  const unsigned laws = effects & kCohesionLawBits;
  if (laws && (!(effects & kCohesion) || (laws & (laws - 1)))) return false;  // no cohesion, or two laws
  for (const auto& row : kEffects)
    if ((effects & row.effect) && (effects & row.requires) != row.requires) return false;
  return true;
}

// Parses names ("hcss", "damping", ...). Throws std::invalid_argument naming an unknown effect or
// one whose requirement is missing (rolling without friction).
unsigned parse_effects(const std::vector<std::string>& names);
std::vector<std::string> effect_names(unsigned effects);
const std::vector<std::string>& all_effect_names();

}  // namespace gsdem
