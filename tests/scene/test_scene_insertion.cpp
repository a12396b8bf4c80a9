// The scene's insertion section (solver/scene/scene_insertion.cpp): elements placed by hand, inside
// the flask and with their cores apart, and what the echo keeps of them.
#include <catch2/catch.hpp>

#include "support.hpp"

using namespace gsdem;
using Catch::Matchers::Contains;

namespace {
std::string placed(const std::string& particles) {
  return test::base_scene("hcss, damping", "insertion: {particles: " + particles + "}\n");
}
}  // namespace

TEST_CASE("elements placed by hand: class, position, velocity (default at rest), echoed in full", "[scene]") {
  const Scene s = test::scene_from(placed("[{class: 0, position: [0, 0, 0.02]}, "
                                          "{class: 3, position: [0.01, 0, 0.05], velocity: [0, 0, -1]}]"));
  REQUIRE(s.placed.size() == 2);
  CHECK(s.placed[1].element_class == 3);
  CHECK(s.placed[1].velocity_m_per_s[2] == -1);
  const YAML::Node echo = s.resolved_yaml["insertion"]["particles"];
  REQUIRE(echo.size() == 2);
  CHECK(echo[0]["velocity"].as<std::vector<double>>() == std::vector<double>{0, 0, 0});
  CHECK(echo[1]["position"].as<std::vector<double>>() == std::vector<double>{0.01, 0, 0.05});
  CHECK(s.resolved_yaml["insertion"]["height_m"].as<double>() == 0.17);  // the flask's, by default
}

TEST_CASE("a placed element outside the flask, or cores inside each other, are refused by name", "[scene]") {
  // Table 2's largest element: d_e 10.1 mm, so its centre must be 5.05 mm from every wall.
  CHECK_THROWS_WITH(test::scene_from(placed("[{class: 0, position: [0.021, 0, 0.02]}]")),
                    Contains("insertion.particles.0.position") && Contains("not inside the flask"));
  CHECK_THROWS_WITH(test::scene_from(placed("[{class: 0, position: [0, 0, 0.02]}, {class: 0, position: [0, 0, 0.021]}]")),
                    Contains("particles 0 and 1") && Contains("cores overlap"));
  CHECK_THROWS_WITH(test::scene_from(placed("[{class: 9, position: [0, 0, 0.02]}]")),
                    Contains("insertion.particles.0.class") && Contains("0..3"));
  CHECK_THROWS_WITH(test::scene_from(placed("[{class: 0, position: [0, 0]}]")),
                    Contains("insertion.particles.0.position") && Contains("three numbers"));
}
