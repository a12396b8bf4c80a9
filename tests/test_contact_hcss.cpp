// Hard-Core/Soft-Shell normal elasticity.
#include <catch2/catch.hpp>

#include "contact_hcss.hpp"

using namespace gsdem;

TEST_CASE("series combination of two springs", "[hcss]") {
  CHECK(series_stiffness(51075, 51075) == Approx(25537.5));
  CHECK(series_stiffness(72227, 42931) == Approx(72227.0 * 42931 / (72227.0 + 42931)));
  // Two springs in a row are softer than either.
  CHECK(series_stiffness(1e5, 2e5) < 1e5);
}

TEST_CASE("force inside and beyond the shell range, continuous at t_ij", "[hcss]") {
  const HcssPair p{25537.5, 127687.0, 5.66e-4};
  CHECK(hcss_force(p, 0) == 0);
  CHECK(hcss_force(p, 1e-4) == Approx(2.55375));                      // k_s delta
  CHECK(hcss_force(p, 5.66e-4) == Approx(25537.5 * 5.66e-4));          // at the shell range
  CHECK(hcss_force(p, 7.66e-4) == Approx(25537.5 * 5.66e-4 + 127687.0 * 2e-4));  // cores take the rest
  const double eps = 1e-12;
  CHECK(hcss_force(p, p.shell_range + eps) - hcss_force(p, p.shell_range - eps) == Approx(0).margin(1e-6));
  // Slopes: k_s below, k_c above.
  CHECK((hcss_force(p, 3e-4) - hcss_force(p, 2e-4)) / 1e-4 == Approx(p.k_shell));
  CHECK((hcss_force(p, 9e-4) - hcss_force(p, 8e-4)) / 1e-4 == Approx(p.k_core));
  CHECK_FALSE(in_core_range(p, 5.0e-4));
  CHECK(in_core_range(p, 6.0e-4));
}
