// Aggregates of a study: void fraction at the grid pressures (interpolated in the squeeze's
// history), means and standard deviations over the seeds of a group.
#include <catch2/catch.hpp>

#include <cmath>
#include <fstream>

#include "study/study_aggregate.hpp"

using namespace gsdem;

TEST_CASE("void fraction at a pressure: the squeeze's first crossing, interpolated", "[study]") {
  const std::vector<HistoryPoint> h = {{"fill", 0.09, 0, 0.60},      {"squeeze", 0.088, 0, 0.59},
                                       {"squeeze", 0.08, 1e5, 0.50}, {"squeeze", 0.07, 3e5, 0.40},
                                       {"squeeze", 0.071, 2e5, 0.41}, {"squeeze", 0.06, 9e5, 0.30},
                                       {"hold", 0.059, 9.8e5, 0.29}};
  const double nan = std::nan("");
  CHECK(void_at_pressure(h, 5e4, nan) == Approx(0.545));
  CHECK(void_at_pressure(h, 2e5, nan) == Approx(0.45));  // the first crossing, not the later dip
  CHECK(void_at_pressure(h, 9e5, nan) == Approx(0.30));
  CHECK(std::isnan(void_at_pressure(h, 9.5e5, nan)));  // reached in the hold only: not a squeeze point
  // The squeeze ended on its filtered pressure reaching 0.98 MPa, after its last row (0.9 MPa).
  CHECK(void_at_pressure(h, 9.5e5, 9.8e5) == 0.30);
  CHECK(void_at_pressure(h, 9.8e5, 9.8e5) == 0.30);
  CHECK(std::isnan(void_at_pressure(h, 9.9e5, 9.8e5)));
}

TEST_CASE("history.csv is read by its header's names", "[study]") {
  std::ofstream("history_by_name.csv") << "time_s,void_fraction,phase,plate_pressure_Pa,plate_z_m,extra\n"
                                          "0,0.6,fill,0,0.09,1\n0.1,0.5,squeeze,1e5,0.08,2\n0.2,0.4,squ";  // last row cut
  const std::vector<HistoryPoint> h = read_history("history_by_name.csv");
  REQUIRE(h.size() == 2);
  CHECK(h[1].phase == "squeeze");
  CHECK(h[1].void_fraction == 0.5);
  CHECK(h[1].plate_pressure_Pa == 1e5);
  CHECK(h[1].plate_z_m == 0.08);
}

TEST_CASE("group mean and sample standard deviation over the finished runs with a value", "[study]") {
  const double nan = std::nan("");
  const auto run = [](const char* group, const char* status, double a, double b) {
    return RunResult{group, group, status, "", {{"a", a}, {"b", b}}};
  };
  const std::vector<RunResult> runs = {run("g", "finished", 1, 10), run("h", "finished", 5, nan),
                                       run("g", "finished", 2, nan), run("g", "failed", 100, 100),
                                       run("g", "finished", 3, 30)};
  const std::vector<GroupResult> g = group_results(runs, 2);
  REQUIRE(g.size() == 2);
  CHECK(g[0].group == "g");
  CHECK(g[0].runs == 3);
  CHECK(g[0].mean[0] == Approx(2));
  CHECK(g[0].sd[0] == Approx(1));                 // sqrt(((1-2)^2 + 0 + (3-2)^2) / 2)
  CHECK(g[0].mean[1] == Approx(20));              // the run without a value left out
  CHECK(g[0].sd[1] == Approx(std::sqrt(200.0)));  // sqrt((100 + 100) / 1)
  CHECK(g[1].mean[0] == 5);
  CHECK(std::isnan(g[1].sd[0]));  // one run: no spread
  CHECK(std::isnan(g[1].mean[1]));
}
