// Restitution <-> damping ratio for the clamped linear dash-pot (Schwager & Poeschel 2007).
#include <catch2/catch.hpp>
#include <cmath>

#include "contact/contact_damping.hpp"

using namespace gsdem;

TEST_CASE("zeta from restitution inverts e(zeta)", "[damping]") {
  for (double e : {0.2, 0.3, 0.5, 0.7, 0.9, 0.99}) CHECK(restitution_from_zeta(zeta_from_restitution(e)) == Approx(e).epsilon(1e-10));
  CHECK(zeta_from_restitution(1.0) == 0);
}

TEST_CASE("small damping: the clamp matters little and the textbook formula holds", "[damping]") {
  const double e = 0.99, ln = std::log(e);
  CHECK(zeta_from_restitution(e) == Approx(-ln / std::sqrt(M_PI * M_PI + ln * ln)).epsilon(0.01));
}

TEST_CASE("e = 0.5: the clamp needs more damping than the textbook zeta", "[damping]") {
  const double ln = std::log(0.5), textbook = -ln / std::sqrt(M_PI * M_PI + ln * ln);
  CHECK(restitution_from_zeta(textbook) == Approx(0.550).epsilon(0.01));
  CHECK(zeta_from_restitution(0.5) > textbook);
}

TEST_CASE("contact time: pi / omega undamped, shorter with damping", "[damping]") {
  CHECK(clamped_contact_time(0, 2.0) == Approx(M_PI / 2.0));
  CHECK(clamped_contact_time(0.3, 1.0) < M_PI / std::sqrt(1 - 0.09));
  // At zeta = 1/sqrt(2) the force vanishes a quarter period in.
  const double z = 1 / std::sqrt(2.0);
  CHECK(clamped_contact_time(z, 1.0) == Approx(M_PI / 2 / std::sqrt(1 - z * z)));
}

TEST_CASE("restitution out of reach is refused", "[damping]") {
  CHECK_THROWS_WITH(zeta_from_restitution(0.1), Catch::Contains("restitution"));
  CHECK_THROWS_WITH(zeta_from_restitution(1.2), Catch::Contains("restitution"));
}
