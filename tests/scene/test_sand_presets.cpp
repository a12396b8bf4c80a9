// The paper's sands and tables as presets.
#include <catch2/catch.hpp>
#include <cmath>

#include "scene/sand_presets.hpp"

using namespace gsdem;

TEST_CASE("the five sands of Table 1 are presets", "[presets]") {
  for (const char* name : {"silica", "M650", "M950", "650", "950"}) CHECK(sand_preset(name).name == name);
  CHECK_THROWS_WITH(sand_preset("sand"), Catch::Contains("known: silica, M650, M950, 650, 950"));
  CHECK(sand_preset("#650").name == "650");  // as the paper writes it
  CHECK(sand_preset("#950").name == "950");
}

TEST_CASE("Table 1 mass percentages add up to about 100", "[presets]") {
  for (const auto& p : sand_presets()) {
    double sum = 0;
    for (const auto& c : p.sieve) sum += c.mass_percent;
    INFO(p.name);
    CHECK(sum == Approx(100).margin(2.0));
  }
}

TEST_CASE("paper tables: shell = (d_e - d_c) / 2 and stiffness grows as sqrt(d_e)", "[presets]") {
  for (auto [sand, n] : {std::pair{"650", 942}, std::pair{"650", 3181}, std::pair{"silica", 1017},
                         std::pair{"M650", 961}, std::pair{"M950", 2998}}) {
    const auto t = *paper_table(sand, n);
    INFO(sand << " " << n);
    for (const auto& c : t) {
      // Printed to three digits, d_e - d_c loses up to 5% of the shell (1.01e-2 - 9.00e-3).
      CHECK(c.shell_m == Approx((c.diameter_m - c.core_diameter_m) / 2).epsilon(0.05));
      const double fit = sand_preset(sand).law.core_stiffness_coeff * std::sqrt(c.diameter_m);
      // 650/3181 shares Table 2's law to within 2.5%.
      CHECK(c.core_stiffness_N_per_m == Approx(fit).epsilon(0.025));
    }
  }
  CHECK_FALSE(paper_table("650", 2029));  // Table 3 is not in the text
}
