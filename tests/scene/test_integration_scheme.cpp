// The integration scheme's names as a scene writes them (`time_step: {scheme: ...}`). What each
// scheme does: tests/step/test_integrator.cpp.
#include <catch2/catch.hpp>

#include "scene/integration_scheme.hpp"

using namespace gsdem;

TEST_CASE("each scheme's name reads back to it; an unknown one is refused with the known ones", "[integration_scheme]") {
  for (Scheme s : {Scheme::kSymplecticEuler, Scheme::kVelocityVerlet}) CHECK(parse_scheme(scheme_name(s)) == s);
  CHECK(scheme_name(Scheme::kSymplecticEuler) == "symplectic_euler");
  CHECK(scheme_name(Scheme::kVelocityVerlet) == "velocity_verlet");
  CHECK_THROWS_WITH(parse_scheme("rk4"), Catch::Contains("'rk4'") && Catch::Contains("symplectic_euler, velocity_verlet"));
}
