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
  h.write(s);
  std::ifstream in(path);  // readable while the writer is still open
  std::string header, row;
  std::getline(in, header);
  std::getline(in, row);
  // The output contract's columns, in its order, then the guards' quantities and the time step.
  CHECK(header ==
        "time_s,phase,plate_z_m,plate_pressure_Pa,side_pressure_Pa,bottom_pressure_Pa,void_fraction,"
        "kinetic_energy_J,contacts,mean_coordination,max_overlap_over_shell,max_core_interpenetration,max_speed_m_per_s,max_core_in_wall,dt_s");
  CHECK(row == "0.25,squeeze,0,980000,0,0,0,0,12,0,0,0.05,1.5,0,2.5e-06");
}
