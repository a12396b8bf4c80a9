#include "scene/integration_scheme.hpp"

#include <stdexcept>

namespace gsdem {

Scheme parse_scheme(const std::string& name) {
  if (name == "symplectic_euler") return Scheme::kSymplecticEuler;
  if (name == "velocity_verlet") return Scheme::kVelocityVerlet;
  throw std::invalid_argument("integrator: unknown scheme '" + name +
                              "' (known: symplectic_euler, velocity_verlet)");
}

std::string scheme_name(Scheme s) {
  return s == Scheme::kSymplecticEuler ? "symplectic_euler" : "velocity_verlet";
}

}  // namespace gsdem
