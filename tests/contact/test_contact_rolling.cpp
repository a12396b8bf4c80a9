// Rolling resistance torque.
#include <catch2/catch.hpp>

#include <Eigen/Core>

#include "contact/contact_rolling.hpp"

using namespace gsdem;

namespace {
Eigen::Vector3d rolling_torque(double mu_r_times_radius_m, double normal_force, const Eigen::Vector3d& w_r) {
  Eigen::Vector3d m;
  gsdem::rolling_torque(mu_r_times_radius_m, normal_force, w_r.x(), w_r.y(), w_r.z(), m.x(), m.y(), m.z());
  return m;
}
}  // namespace

TEST_CASE("the torque opposes the relative rolling with magnitude mu_r R F_n", "[rolling]") {
  const Eigen::Vector3d m = rolling_torque(0.1 * 2e-3, 5.0, Eigen::Vector3d(0, 3.0, 0));
  CHECK(m.y() == Approx(-0.1 * 2e-3 * 5.0));
  CHECK(m.x() == 0);
  CHECK(rolling_torque(0.1, 5.0, Eigen::Vector3d::Zero()).norm() == 0);
}
