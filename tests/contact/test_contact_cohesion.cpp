// Bentonite cohesion.
#include <catch2/catch.hpp>

#include "contact/contact_cohesion.hpp"

using namespace gsdem;

TEST_CASE("constant pull in contact, falling linearly to zero at the rupture gap", "[cohesion]") {
  CHECK(cohesion_pull(0.2, 1e-4, 1e-4) == 0.2);
  CHECK(cohesion_pull(0.2, 1e-4, 0) == 0.2);
  CHECK(cohesion_pull(0.2, 1e-4, -0.25e-4) == Approx(0.15));
  CHECK(cohesion_pull(0.2, 1e-4, -1e-4) == Approx(0).margin(1e-15));
  CHECK(cohesion_pull(0.2, 1e-4, -2e-4) == 0);
}

TEST_CASE("the bridge's constants: F_coh = strength R_eff, the gap a ratio of the shells", "[cohesion]") {
  const CohesionPair c = bridge_pair(160, 0.5, 1.3e-3, 0.4e-3);
  CHECK(c.strength == Approx(0.208));
  CHECK(c.range_m == Approx(0.2e-3));
}
