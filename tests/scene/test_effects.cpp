// Effect names.
#include <catch2/catch.hpp>

#include "scene/effects.hpp"

using namespace gsdem;

TEST_CASE("names round-trip and duplicates are refused", "[effects]") {
  const unsigned all = parse_effects(all_effect_names());
  CHECK(effect_names(all) == all_effect_names());
  CHECK_THROWS_WITH(parse_effects({"hcss", "damping", "damping"}), Catch::Contains("listed twice"));
  CHECK((kContactEffects & kGravity) == 0);
}
