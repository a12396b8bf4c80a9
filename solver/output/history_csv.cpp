#include "output/history_csv.hpp"

#include <stdexcept>

#include "step/simulation.hpp"

namespace gsdem {

std::string HistoryCsv::header() {
  std::string h = "time_s,phase";
  for (const auto& [name, value] : sample_quantities(Sample{})) h += std::string(",") + name;
  return h;
}

HistoryCsv::HistoryCsv(const std::string& path) : out_(path), path_(path) {
  if (!out_) throw std::runtime_error("cannot write " + path);
  out_ << header() << '\n';
  out_.precision(10);
}

void HistoryCsv::write(const Sample& s) {
  out_ << s.time_s << ',' << phase_name(s.phase);
  for (const auto& [name, value] : sample_quantities(s)) out_ << ',' << value;
  out_ << '\n';
  out_.flush();
  if (!out_) throw std::runtime_error("cannot write " + path_);
}

}  // namespace gsdem
