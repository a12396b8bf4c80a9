// The physical effects a scene can switch on. The scene lists them by name; the contact kernel is
// instantiated at compile time for exactly the chosen set (forces.cpp), so a switched-off effect has
// neither a branch nor storage in the inner loop.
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
};

// The effects that change the pair kernel; the others act per particle.
constexpr unsigned kContactEffects = kDamping | kFriction | kCohesion | kRolling;

// Parses names ("hcss", "damping", ...). Throws std::invalid_argument naming an unknown effect or
// an incompatible combination (e.g. rolling without friction).
unsigned parse_effects(const std::vector<std::string>& names);
std::vector<std::string> effect_names(unsigned effects);
const std::vector<std::string>& all_effect_names();

}  // namespace gsdem
