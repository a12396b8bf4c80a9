// Effect names.
#include <catch2/catch.hpp>

#include "scene/effects.hpp"

using namespace gsdem;

TEST_CASE("names round-trip and duplicates are refused", "[effects]") {
  const unsigned all = parse_effects(all_effect_names());
  CHECK(effect_names(all) == all_effect_names());
  CHECK_THROWS_WITH(parse_effects({"hcss", "damping", "damping"}), Catch::Contains("listed twice"));
}

TEST_CASE("the effects table says what each effect needs", "[effects]") {
  // The friction spring is the only contact history: 3 doubles (the tangential force).
  CHECK(contact_history_doubles(kHcss | kDamping | kCohesion | kRolling | kGravity | kDrag) == 0);
  CHECK(contact_history_doubles(parse_effects(all_effect_names())) == 3);
  // Only cohesion acts across a gap; gravity is the integrator's, not the force kernel's.
  CHECK(kAcrossGapEffects == kCohesion);
  CHECK((kForceKernelEffects & kGravity) == 0);
  CHECK((kForceKernelEffects & kHcss) == 0);  // in every kernel
  CHECK((kForceKernelEffects & kRolling) != 0);
  // Requirements: hcss always, friction for rolling.
  CHECK(runnable(kHcss | kFriction | kRolling));
  CHECK_FALSE(runnable(kHcss | kRolling));
  CHECK_FALSE(runnable(kDamping));
  // A cohesion law's bit (material.cohesion_law) shapes the kernel, and only with its effect.
  CHECK((kForceKernelEffects & kSjkr) != 0);
  CHECK(runnable(kHcss | kCohesion | kSjkr));
  CHECK_FALSE(runnable(kHcss | kSjkr));
  CHECK(effect_names(kHcss | kCohesion | kSjkr) == std::vector<std::string>{"hcss", "cohesion"});
  CHECK_THROWS_WITH(parse_effects({"hcss", "rolling"}),
                    Catch::Contains("'rolling' needs 'friction'") && Catch::Contains("rolling contacts"));
  CHECK_THROWS_WITH(parse_effects({"damping"}), Catch::Contains("'hcss'"));
}
