// history.csv rows.
#include <catch2/catch.hpp>
#include <fstream>

#include "output/history_csv.hpp"
#include "step/simulation.hpp"

using namespace gsdem;

TEST_CASE("one row per sample under the contract's header, flushed at once", "[history]") {
  const std::string path = "test_history.csv";
  HistoryCsv h(path);
  Sample s;
  s.time_s = 0.25;
  s.phase = PhaseType::kSqueeze;
  s.plate_pressure_Pa = 9.8e5;
  s.contacts = 12;
  h.write(s);
  std::ifstream in(path);  // readable while the writer is still open
  std::string header, row;
  std::getline(in, header);
  std::getline(in, row);
  CHECK(header == HistoryCsv::header());
  CHECK(row == "0.25,squeeze,0,980000,0,0,0,0,12,0");
}
