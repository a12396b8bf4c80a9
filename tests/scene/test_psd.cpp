// Particle size distribution identification (paper eq. 4-6) against the paper's Tables 2-8.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <fstream>

#include "scene/psd.hpp"
#include "scene/sand_presets.hpp"

using namespace gsdem;

namespace {
std::vector<ElementClass> identify(const std::string& sand, int n) {
  const SandPreset& p = sand_preset(sand);
  return identify_elements(p.sieve, n, p.solid_volume_m3, p.law);
}
}  // namespace

TEST_CASE("identified counts reproduce the paper's tables within one element per class", "[psd]") {
  struct Case {
    const char* sand;
    int n;
  };
  for (const Case c : {Case{"650", 942}, Case{"650", 3181}, Case{"silica", 1017}, Case{"M650", 961}, Case{"M950", 2998}}) {
    INFO(c.sand << " " << c.n);
    const auto got = identify(c.sand, c.n);
    const auto paper = *paper_table(c.sand, c.n);
    REQUIRE(got.size() == paper.size());
    REQUIRE(total_count(got) == c.n);
    for (size_t k = 0; k < got.size(); ++k) CHECK(std::abs(got[k].count - paper[k].count) <= 1);
  }
}

TEST_CASE("the main cases come out exactly as printed", "[psd]") {
  const std::vector<int> t2 = {4, 146, 439, 353}, t4 = {13, 492, 1483, 1193}, t5 = {9, 58, 136, 694, 120};
  auto counts = [](const std::vector<ElementClass>& cs) {
    std::vector<int> v;
    for (const auto& c : cs) v.push_back(c.count);
    return v;
  };
  CHECK(counts(identify("650", 942)) == t2);
  CHECK(counts(identify("650", 3181)) == t4);
  CHECK(counts(identify("silica", 1017)) == t5);
}

TEST_CASE("element diameters keep the sieve ratios and match the tables' diameters", "[psd]") {
  for (auto [sand, n] : {std::pair{"650", 942}, std::pair{"650", 3181}, std::pair{"silica", 1017}}) {
    const auto got = identify(sand, n);
    const auto paper = *paper_table(sand, n);
    for (size_t k = 0; k < got.size(); ++k) {
      CHECK(got[k].diameter_m / got[0].diameter_m == Approx(got[k].sieve_mm / got[0].sieve_mm).epsilon(1e-12));
      // The paper prints three digits.
      CHECK(got[k].diameter_m == Approx(paper[k].diameter_m).epsilon(0.006));
      CHECK(got[k].core_diameter_m == Approx(paper[k].core_diameter_m).epsilon(0.01));
      // One k_c ~ sqrt(d_e) law per sand, fitted to Table 2; Table 4 lies 2% below it.
      CHECK(got[k].core_stiffness_N_per_m == Approx(paper[k].core_stiffness_N_per_m).epsilon(n == 3181 ? 0.025 : 0.01));
    }
  }
}

TEST_CASE("the solid volume is conserved for any element count (eq. 4)", "[psd]") {
  const SandPreset& p = sand_preset("650");
  for (int n : {100, 942, 2029, 3181, 10000}) {
    const auto cs = identify("650", n);
    CHECK(total_volume_m3(cs) == Approx(p.solid_volume_m3).epsilon(1e-12));
    CHECK(total_count(cs) == n);
  }
  // Table 3 (2029 elements) is not in the text: more elements are smaller, about (942/2029)^(1/3).
  CHECK(identify("650", 2029)[2].diameter_m / identify("650", 942)[2].diameter_m ==
        Approx(std::cbrt(942.0 / 2029.0)).epsilon(0.01));
}

TEST_CASE("the paper's tables conserve the same solid volume", "[psd]") {
  CHECK(total_volume_m3(*paper_table("650", 942)) == Approx(6.86e-5).epsilon(0.005));
  CHECK(total_volume_m3(*paper_table("650", 3181)) == Approx(6.86e-5).epsilon(0.01));
  CHECK(total_volume_m3(*paper_table("silica", 1017)) == Approx(7.34e-5).epsilon(0.005));
}

TEST_CASE("bad sieve analyses are refused with the reason", "[psd]") {
  ElementLaw law;
  CHECK_THROWS_WITH(identify_elements({}, 10, 1e-5, law), Catch::Contains("no classes"));
  CHECK_THROWS_WITH(identify_elements({{-0.1, 50}}, 10, 1e-5, law), Catch::Contains("sieve_mm"));
  CHECK_THROWS_WITH(identify_elements({{0.1, -5}}, 10, 1e-5, law), Catch::Contains("mass_percent"));
  CHECK_THROWS_WITH(identify_elements({{0.1, 50}}, 0, 1e-5, law), Catch::Contains("elements"));
  CHECK_THROWS_WITH(identify_elements({{0.1, 0}}, 10, 1e-5, law), Catch::Contains("zero"));
}

TEST_CASE("a sieve CSV is read by column name; errors name the line", "[psd]") {
  const std::string path = "test_psd_sieve.csv";
  {
    std::ofstream f(path);
    f << "# a sieve analysis\nmass_percent,sieve_mm\n40.3,0.212\n2.9,0.300\n43,0.150\n12.2,0.106\n";
  }
  const auto sieve = read_sieve_csv(path);
  REQUIRE(sieve.size() == 4);
  CHECK(sieve[0].sieve_mm == 0.300);  // sorted largest first
  CHECK(sieve[0].mass_percent == 2.9);
  const auto cs = identify_elements(sieve, 942, 6.86e-5, ElementLaw{});
  CHECK(cs[1].count == 146);
  {
    std::ofstream f(path);
    f << "sieve_mm,mass_percent\n0.3,2.9\n0.212,abc\n";
  }
  CHECK_THROWS_WITH(read_sieve_csv(path), Catch::Contains("line 3"));
  {
    std::ofstream f(path);
    f << "opening,mass\n0.3,2.9\n";
  }
  CHECK_THROWS_WITH(read_sieve_csv(path), Catch::Contains("sieve_mm and mass_percent"));
  CHECK_THROWS_WITH(read_sieve_csv("does_not_exist.csv"), Catch::Contains("no such file"));
  std::remove(path.c_str());
}

TEST_CASE("a sieve CSV: the pan row, the sum of the percentages, cumulative data refused", "[psd]") {
  const std::string path = "test_psd_pan.csv";
  const auto write = [&](const std::string& text) {
    std::ofstream f(path);
    f << "sieve_mm,mass_percent\n" << text;
  };
  // #650 with 1.6 % in the pan: the pan gets the next opening of the sqrt(2) series, 0.106 / sqrt(2).
  write("0.300,2.9\n0.212,40.3\n0.150,43.0\n0.106,12.2\n0,1.6\n");
  const auto sieve = read_sieve_csv(path);
  REQUIRE(sieve.size() == 5);
  CHECK(sieve[4].sieve_mm == Approx(0.106 / std::sqrt(2.0)).epsilon(1e-12));
  CHECK(sieve[4].mass_percent == 1.6);
  write("0.300,2.9\n0,40.3\n0,43.0\n");
  CHECK_THROWS_WITH(read_sieve_csv(path), Catch::Contains("line 4") && Catch::Contains("second pan row"));
  write("0,100\n");
  CHECK_THROWS_WITH(read_sieve_csv(path), Catch::Contains("needs at least one sieve above it"));
  // The rows must sum to 100 +- 2 %.
  write("0.300,2.9\n0.212,40.3\n");
  CHECK_THROWS_WITH(read_sieve_csv(path), Catch::Contains("sums to 43.2 %") && Catch::Contains("retained on each sieve"));
  // Cumulative passing (100 at the top sieve, falling), as a sieve report often prints it.
  write("0.300,100\n0.212,97.1\n0.150,56.8\n0.106,13.8\n");
  CHECK_THROWS_WITH(read_sieve_csv(path), Catch::Contains("sums to 267.7 %") && Catch::Contains("cumulative"));
  write("0.300,2.9\n0.212,43.2\n0.150,86.2\n0.106,98.4\n");  // cumulative retained
  CHECK_THROWS_WITH(read_sieve_csv(path), Catch::Contains("cumulative"));
  std::remove(path.c_str());
}

TEST_CASE("an element table's warnings: a sieve without elements, sizes over 4:1", "[psd]") {
  // The paper's sands at their tables' counts: sizes within 4:1, every sieve with elements.
  for (const char* sand : {"650", "950", "silica"}) {
    INFO(sand);
    CHECK(element_table_warnings(identify(sand, 942), sand_preset(sand).sieve).empty());
  }
  // 0.3 % on an 8 mm sieve is about 0.02 of an element among 942; 1 % on a 0.5 mm sieve gives
  // elements a sixth of the 3.2 mm ones' size.
  const std::vector<SieveClass> own{{8.0, 0.3}, {3.2, 50}, {1.6, 48.7}, {0.5, 1.0}};
  const std::vector<ElementClass> classes = identify_elements(own, 942, 7e-5, ElementLaw{});
  const std::vector<std::string> w = element_table_warnings(classes, own);
  REQUIRE(w.size() == 2);
  CHECK_THAT(w[0], Catch::Contains("no element comes from the sieve 8 mm (0.3 %)"));
  CHECK_THAT(w[1], Catch::Contains("the largest element is") && Catch::Contains("times the smallest"));
  double d_min = 1, d_max = 0;
  for (const ElementClass& c : classes) {
    d_min = std::min(d_min, c.diameter_m);
    d_max = std::max(d_max, c.diameter_m);
  }
  CHECK(d_max / d_min > kSizeRatioWarning);
}
