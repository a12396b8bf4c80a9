// Bentonite cohesion.
#include <catch2/catch.hpp>

#include "contact/contact_cohesion.hpp"

using namespace gsdem;

TEST_CASE("constant pull in contact, falling linearly to zero at the rupture gap", "[cohesion]") {
  const CohesionParams c{0.2, 1e-4};
  CHECK(cohesion_pull(c, 1e-4) == 0.2);
  CHECK(cohesion_pull(c, 0) == 0.2);
  CHECK(cohesion_pull(c, -0.25e-4) == Approx(0.15));
  CHECK(cohesion_pull(c, -1e-4) == Approx(0).margin(1e-15));
  CHECK(cohesion_pull(c, -2e-4) == 0);
}
