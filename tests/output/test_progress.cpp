// The progress line's pieces (output/progress.hpp): a wall time as a person says it.
#include <catch2/catch.hpp>

#include "output/progress.hpp"

using namespace gsdem;

TEST_CASE("a wall time in seconds, minutes, hours or days, three or two digits", "[progress]") {
  CHECK(human_duration(0.515) == "0.515 s");
  CHECK(human_duration(7.96) == "7.96 s");
  CHECK(human_duration(59.4) == "59.4 s");
  CHECK(human_duration(90) == "1.5 min");
  CHECK(human_duration(33 * 60) == "33 min");
  CHECK(human_duration(2 * 3600 + 360) == "2.1 h");
  CHECK(human_duration(3 * 86400) == "3 days");
}
