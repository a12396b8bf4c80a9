// Cundall-Strack tangential spring, dash-pot and slider.
#include <catch2/catch.hpp>

#include "contact_tangential.hpp"

using namespace gsdem;
using V = Eigen::Vector3d;

TEST_CASE("the spring stretches with the tangential velocity", "[tangential]") {
  const TangentialParams p{1000, 0, 0.5};
  V xi = V::Zero();
  const V f = tangential_force(p, V(0, 0, 1), V(0.1, 0, 0), 10, 1e-3, xi);
  CHECK(xi.x() == Approx(1e-4));
  CHECK(f.x() == Approx(-0.1));  // -k xi
  CHECK(f.y() == 0);
}

TEST_CASE("the slider caps |F_t| at mu F_n and resets the spring", "[tangential]") {
  const TangentialParams p{1000, 0, 0.5};
  V xi(0.05, 0, 0);  // would give 50 N
  const V f = tangential_force(p, V(0, 0, 1), V::Zero(), 10, 1e-3, xi);
  CHECK(f.norm() == Approx(5.0));
  CHECK(f.x() == Approx(-5.0));
  CHECK(xi.x() == Approx(5.0 / 1000));  // exactly the slip force, no stored over-stretch
}

TEST_CASE("history turns into the new tangent plane keeping its length", "[tangential]") {
  const TangentialParams p{1000, 0, 10};
  V xi(1e-4, 0, 1e-4);  // has a normal part for n = z
  tangential_force(p, V(0, 0, 1), V::Zero(), 10, 1e-3, xi);
  CHECK(xi.z() == Approx(0).margin(1e-18));
  CHECK(xi.norm() == Approx(std::sqrt(2.0) * 1e-4));
}

TEST_CASE("the dash-pot opposes the sliding velocity", "[tangential]") {
  const TangentialParams p{0, 2.0, 10};
  V xi = V::Zero();
  const V f = tangential_force(p, V(0, 0, 1), V(0, 0.3, 0), 100, 1e-6, xi);
  CHECK(f.y() == Approx(-0.6));
}
