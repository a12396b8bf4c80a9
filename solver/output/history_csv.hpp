// history.csv of the output contract: one row per sample, flushed as written, so a run that stops
// early keeps every row up to that point; a row the disk had no room for is cut off again, so the
// file never ends in half a row.
#pragma once
#include <cstdint>
#include <fstream>
#include <string>

namespace gsdem {

struct Sample;

class HistoryCsv {
 public:
  explicit HistoryCsv(const std::string& path);
  // Continues the file of a restored run: its first `keep_bytes` (the rows up to the checkpoint)
  // are kept, the rest cut off. Refuses a file shorter than that.
  HistoryCsv(const std::string& path, std::uintmax_t keep_bytes);
  void write(const Sample& s);
  std::uintmax_t bytes() const { return whole_bytes_; }
  const std::string& path() const { return path_; }
  static std::string header();  // time_s, phase, then sample_quantities' names

 private:
  void write_row(const std::string& row);
  std::ofstream out_;
  std::string path_;
  std::uintmax_t whole_bytes_ = 0;  // the file's size after the last whole row
};

}  // namespace gsdem
