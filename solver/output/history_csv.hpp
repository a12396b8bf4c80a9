// history.csv of the output contract: one row per sample, flushed as written, so a run that stops
// early keeps every row up to that point; a row the disk had no room for is cut off again, so the
// file never ends in half a row.
#pragma once
#include <cstdint>
#include <fstream>
#include <stdexcept>
#include <string>

namespace gsdem {

struct Sample;

class HistoryCsv {
 public:
  explicit HistoryCsv(const std::string& path);
  // Continues the file of a restored run: its first `keep_bytes` (the rows up to the checkpoint)
  // are kept, the rest cut off. Refuses (ForeignHistory, before it cuts anything) a file shorter
  // than that, or whose first `keep_bytes` do not have the checkpoint's CRC-32 `keep_crc`: the
  // checkpoint was written after other rows, by another run.
  HistoryCsv(const std::string& path, std::uintmax_t keep_bytes, std::uint32_t keep_crc);
  void write(const Sample& s);
  std::uintmax_t bytes() const { return whole_bytes_; }
  std::uint32_t crc() const { return crc_; }  // CRC-32 (zlib) of the first bytes()
  const std::string& path() const { return path_; }
  static std::string header();  // time_s, phase, then sample_quantities' names

 private:
  void write_row(const std::string& row);
  static std::uint32_t crc_of(std::uint32_t crc, const std::string& bytes);  // crc continued over bytes
  std::ofstream out_;
  std::string path_;
  std::uintmax_t whole_bytes_ = 0;  // the file's size after the last whole row
  std::uint32_t crc_ = 0;
};

// A history.csv that is not the one a checkpoint was written with.
class ForeignHistory : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace gsdem
