// history.csv of the output contract: one row per sample, flushed as written, so a run that stops
// early keeps every row up to that point.
#pragma once
#include <fstream>
#include <string>

namespace gsdem {

struct Sample;

class HistoryCsv {
 public:
  explicit HistoryCsv(const std::string& path);
  void write(const Sample& s);
  static std::string header();  // time_s, phase, then sample_quantities' names

 private:
  std::ofstream out_;
  std::string path_;
};

}  // namespace gsdem
