// The time integration scheme a scene asks for (`time_step: {scheme: ...}`); the integrator that
// carries it out is the step's (step/integrator.hpp).
#pragma once
#include <string>

namespace gsdem {

enum class Scheme { kSymplecticEuler, kVelocityVerlet };

Scheme parse_scheme(const std::string& name);  // "symplectic_euler" | "velocity_verlet"
std::string scheme_name(Scheme s);

}  // namespace gsdem
