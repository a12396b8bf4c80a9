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
  s.max_core_interpenetration = 0.05;
  s.max_speed_m_per_s = 1.5;
  s.dt_s = 2.5e-6;
  s.plate_speed_m_per_s = -0.05;
  h.write(s);
  std::ifstream in(path);  // readable while the writer is still open
  std::string header, row;
  std::getline(in, header);
  std::getline(in, row);
  // The output contract's columns, in its order: the guards' quantities, the time step, then the
  // plate's motion (columns added later come last, so a reader by position keeps working).
  CHECK(header ==
        "time_s,phase,plate_z_m,plate_pressure_Pa,side_pressure_Pa,bottom_pressure_Pa,void_fraction,"
        "kinetic_energy_J,contacts,mean_coordination,max_overlap_over_shell,max_core_interpenetration,max_speed_m_per_s,max_core_in_wall,dt_s,"
        "plate_speed_m_per_s,rammed_height_m");
  CHECK(row == "0.25,squeeze,0,980000,0,0,0,0,12,0,0,0.05,1.5,0,2.5e-06,-0.05,0");
}

TEST_CASE("a continued history keeps the rows up to the checkpoint and appends after them", "[history]") {
  const std::string path = "test_history_continued.csv";
  Sample s;
  std::uintmax_t at_checkpoint = 0;
  std::uint32_t crc_at_checkpoint = 0;
  {
    HistoryCsv h(path);
    for (int k = 1; k <= 5; ++k) {
      s.time_s = 0.001 * k;
      h.write(s);
      if (k == 3) at_checkpoint = h.bytes(), crc_at_checkpoint = h.crc();
    }
  }
  // Another run's checkpoint of the same length: its rows are not these, and nothing is cut.
  const auto size_before = std::filesystem::file_size(path);
  CHECK_THROWS_AS(HistoryCsv(path, at_checkpoint, crc_at_checkpoint ^ 1u), ForeignHistory);
  CHECK_THROWS_WITH(HistoryCsv(path, at_checkpoint, crc_at_checkpoint ^ 1u),
                    Catch::Contains("are not the rows the checkpoint was written after"));
  CHECK(std::filesystem::file_size(path) == size_before);
  {
    HistoryCsv h(path, at_checkpoint, crc_at_checkpoint);  // the rows of t = 0.004 and 0.005 are cut off
    CHECK(h.bytes() == at_checkpoint);
    CHECK(h.crc() == crc_at_checkpoint);
    s.time_s = 0.0045;
    h.write(s);
  }
  std::ifstream in(path);
  std::vector<std::string> times;
  for (std::string row; std::getline(in, row);) times.push_back(row.substr(0, row.find(',')));
  CHECK(times == std::vector<std::string>{"time_s", "0.001", "0.002", "0.003", "0.0045"});
  // A file shorter than the checkpoint's rows is not continued (it would leave a gap).
  CHECK_THROWS_WITH(HistoryCsv(path, 1u << 20, 0), Catch::Contains(path) && Catch::Contains("the checkpoint's rows take"));
  CHECK_THROWS_WITH(HistoryCsv("no_such_history.csv", 10, 0), Catch::Contains("is missing"));
}
