#include "output/history_csv.hpp"

#include <stdexcept>

#include "step/simulation.hpp"

namespace gsdem {

const char* HistoryCsv::header() {
  return "time_s,phase,plate_z_m,plate_pressure_Pa,side_pressure_Pa,bottom_pressure_Pa,void_fraction,"
         "kinetic_energy_J,contacts,mean_coordination";
}

HistoryCsv::HistoryCsv(const std::string& path) : out_(path), path_(path) {
  if (!out_) throw std::runtime_error("cannot write " + path);
  out_ << header() << '\n';
  out_.precision(10);
}

void HistoryCsv::write(const Sample& s) {
  out_ << s.time_s << ',' << phase_name(s.phase) << ',' << s.plate_z_m << ',' << s.plate_pressure_Pa << ','
       << s.side_pressure_Pa << ',' << s.bottom_pressure_Pa << ',' << s.void_fraction << ','
       << s.kinetic_energy_J << ',' << s.contacts << ',' << s.mean_coordination << '\n';
  out_.flush();
  if (!out_) throw std::runtime_error("cannot write " + path_);
}

}  // namespace gsdem
