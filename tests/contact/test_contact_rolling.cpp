// Rolling resistance torque.
#include <catch2/catch.hpp>

#include "contact/contact_rolling.hpp"

using namespace gsdem;

TEST_CASE("the torque opposes the relative rolling with magnitude mu_r R F_n", "[rolling]") {
  const Eigen::Vector3d m = rolling_torque(0.1 * 2e-3, 5.0, Eigen::Vector3d(0, 3.0, 0));
  CHECK(m.y() == Approx(-0.1 * 2e-3 * 5.0));
  CHECK(m.x() == 0);
  CHECK(rolling_torque(0.1, 5.0, Eigen::Vector3d::Zero()).norm() == 0);
}
