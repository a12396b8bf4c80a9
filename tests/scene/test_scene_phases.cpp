// The scene's phases (solver/scene/scene_phases.cpp): each type's keys and defaults, the order
// they may come in, and the echo of each.
#include <catch2/catch.hpp>

#include "support.hpp"

using namespace gsdem;
using Catch::Matchers::Contains;

TEST_CASE("each phase reads its own keys, with its own defaults, and echoes only those", "[scene]") {
  const Scene s = test::scene_from(test::base_scene(
      "hcss, damping", "phases: [{type: fill}, {type: squeeze, speed_m_per_s: 0.1}, {type: hold}, {type: release}]\n"));
  REQUIRE(s.phases.size() == 4);
  CHECK(s.phases[0].max_time_s == 0.6);
  CHECK(s.phases[0].min_time_s == 0.2);
  CHECK(s.phases[1].max_time_s == 2.0);
  CHECK(s.phases[1].speed_m_per_s == 0.1);
  CHECK(s.phases[1].target_pressure_Pa == 0.98e6);
  CHECK(s.phases[2].max_time_s == 0.05);
  const YAML::Node echo = s.resolved_yaml["phases"];
  REQUIRE(echo.size() == 4);
  CHECK(echo[0]["type"].as<std::string>() == "fill");
  CHECK(echo[0]["min_time_s"].as<double>() == 0.2);
  CHECK_FALSE(echo[0]["speed_m_per_s"]);  // a fill has no plate
  CHECK(echo[1]["start_gap_m"].as<double>() == 0.5e-3);
  CHECK_FALSE(echo[1]["min_time_s"]);
  CHECK(echo[2]["servo_speed_m_per_s"]);
  CHECK(echo[3]["speed_m_per_s"]);
  CHECK_FALSE(echo[3]["target_pressure_Pa"]);
}

TEST_CASE("phases come in an order that makes sense, and a key of another type is unknown", "[scene]") {
  const auto with = [](const std::string& phases) { return test::base_scene("hcss, damping", "phases: " + phases + "\n"); };
  CHECK_THROWS_WITH(test::scene_from(with("[{type: fill}, {type: fill}]")),
                    Contains("phases.1.type") && Contains("fill must be the first phase"));
  CHECK_THROWS_WITH(test::scene_from(with("[{type: fill}, {type: hold}]")),
                    Contains("phases.1.type") && Contains("hold must follow a squeeze"));
  CHECK_THROWS_WITH(test::scene_from(with("[{type: fill}, {type: release}]")),
                    Contains("phases.1.type") && Contains("release must follow"));
  CHECK_THROWS_WITH(test::scene_from(with("[{type: squeeze}]")),
                    Contains("phases.0.type") && Contains("the first phase must be a fill"));
  CHECK_THROWS_WITH(test::scene_from(with("[{type: fill, speed_m_per_s: 0.1}]")),
                    Contains("phases.0.speed_m_per_s") && Contains("unknown key"));
  CHECK_THROWS_WITH(test::scene_from(with("[{type: fill}, {type: squish}]")),
                    Contains("phases.1.type") && Contains("unknown phase 'squish'"));
}

TEST_CASE("ram: the standard rammer by default, its keys checked, gravity required, followed by a squeeze or release", "[scene]") {
  const auto with = [](const std::string& phases, const std::string& effects = "hcss, damping, gravity") {
    return test::base_scene(effects, "phases: " + phases + "\n");
  };
  const Scene s = test::scene_from(with("[{type: fill}, {type: ram}, {type: ram, drops: 1}, {type: squeeze}, {type: release}]"));
  const Phase& ram = s.phases[1];
  CHECK(ram.rammer_mass_kg == 6.35);  // 14 lb
  CHECK(ram.drop_height_m == 0.0508);  // 2 in
  CHECK(ram.drops == 3);
  CHECK(ram.rest_speed_m_per_s == 0.01);
  CHECK(ram.max_time_s == 1.0);
  CHECK(s.phases[2].drops == 1);
  const YAML::Node echo = s.resolved_yaml["phases"][1];
  CHECK(echo["rammer_mass_kg"].as<double>() == 6.35);
  CHECK(echo["start_gap_m"].as<double>() == 0.5e-3);
  CHECK_FALSE(echo["speed_m_per_s"]);
  CHECK_THROWS_WITH(test::scene_from(with("[{type: fill}, {type: ram, drops: 0}]")),
                    Contains("phases.1.drops") && Contains("at least 1"));
  CHECK_THROWS_WITH(test::scene_from(with("[{type: fill}, {type: ram, rammer_mass_kg: -1}]")),
                    Contains("phases.1.rammer_mass_kg") && Contains("positive"));
  CHECK_THROWS_WITH(test::scene_from(with("[{type: fill}, {type: ram, drop_height_m: 0.01, start_gap_m: 0.02}]")),
                    Contains("phases.1.start_gap_m") && Contains("below drop_height_m"));
  CHECK_THROWS_WITH(test::scene_from(with("[{type: fill}, {type: ram}]", "hcss, damping")),
                    Contains("phases.1.type") && Contains("gravity"));
  CHECK_THROWS_WITH(test::scene_from(with("[{type: fill}, {type: ram}, {type: hold}]")),
                    Contains("phases.2.type") && Contains("hold must follow a squeeze"));
}
