#include "output/history_csv.hpp"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <sstream>
#include <stdexcept>

#include <zlib.h>

#include "step/simulation.hpp"

namespace gsdem {

std::string HistoryCsv::header() {
  std::string h = "time_s,phase";
  for (const auto& [name, value] : sample_quantities(Sample{})) h += std::string(",") + name;
  return h;
}

HistoryCsv::HistoryCsv(const std::string& path) : out_(path), path_(path) {
  if (!out_) throw std::runtime_error("cannot write " + path + ": " + std::strerror(errno));
  write_row(header());
}

HistoryCsv::HistoryCsv(const std::string& path, std::uintmax_t keep_bytes, std::uint32_t keep_crc)
    : path_(path), whole_bytes_(keep_bytes) {
  std::error_code ec;
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  if (ec || size < keep_bytes)
    throw ForeignHistory("cannot continue " + path + ": it " +
                         (ec ? "is missing" : "holds " + std::to_string(size) + " bytes") + ", the checkpoint's rows take " +
                         std::to_string(keep_bytes));
  std::ifstream in(path, std::ios::binary);
  std::string kept(keep_bytes, '\0');
  in.read(kept.data(), static_cast<std::streamsize>(keep_bytes));
  crc_ = crc_of(0, kept);
  if (!in || crc_ != keep_crc)
    throw ForeignHistory("cannot continue " + path + ": its first " + std::to_string(keep_bytes) +
                         " bytes are not the rows the checkpoint was written after (another run's checkpoint?)");
  std::filesystem::resize_file(path, keep_bytes);
  out_.open(path, std::ios::app);
  if (!out_) throw std::runtime_error("cannot write " + path + ": " + std::strerror(errno));
}

void HistoryCsv::write(const Sample& s) {
  std::ostringstream row;
  row.precision(10);
  row << s.time_s << ',' << phase_name(s.phase);
  for (const auto& [name, value] : sample_quantities(s)) row << ',' << value;
  write_row(row.str());
}

void HistoryCsv::write_row(const std::string& row) {
  out_ << row << '\n';
  out_.flush();
  if (!out_) {
    const std::string why = std::strerror(errno);
    std::error_code ignored;
    std::filesystem::resize_file(path_, whole_bytes_, ignored);
    throw std::runtime_error("cannot write " + path_ + ": " + why);
  }
  whole_bytes_ += row.size() + 1;
  crc_ = crc_of(crc_, row + '\n');
}

std::uint32_t HistoryCsv::crc_of(std::uint32_t crc, const std::string& bytes) {
  // A history row or the kept rows of a run: well below zlib's 4 GB per call.
  return static_cast<std::uint32_t>(crc32(crc, reinterpret_cast<const Bytef*>(bytes.data()), static_cast<uInt>(bytes.size())));
}

}  // namespace gsdem
