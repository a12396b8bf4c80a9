#include "scene/psd.hpp"

#include <algorithm>
#include <cstdio>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numeric>
#include <sstream>
#include <stdexcept>

namespace gsdem {

namespace {
constexpr double kPi = 3.14159265358979323846;

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r\n");
  const auto e = s.find_last_not_of(" \t\r\n");
  return b == std::string::npos ? std::string() : s.substr(b, e - b + 1);
}

std::vector<std::string> split_csv(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream ss(line);
  std::string cell;
  while (std::getline(ss, cell, ',')) cells.push_back(trim(cell));
  return cells;
}
}  // namespace

std::vector<ElementClass> identify_elements(const std::vector<SieveClass>& sieve, int element_count,
                                            double solid_volume_m3, const ElementLaw& law) {
  if (sieve.empty()) throw std::invalid_argument("sieve analysis: no classes");
  if (element_count < 1) throw std::invalid_argument("elements: must be at least 1");
  if (!(solid_volume_m3 > 0)) throw std::invalid_argument("solid volume: must be positive");
  if (!(law.core_ratio > 0 && law.core_ratio <= 1))
    throw std::invalid_argument("core_ratio: must be in (0, 1]");
  for (const auto& c : sieve) {
    if (!(c.sieve_mm > 0))
      throw std::invalid_argument("sieve_mm: must be positive, got " + std::to_string(c.sieve_mm));
    if (!(c.mass_percent >= 0))
      throw std::invalid_argument("mass_percent: must not be negative, got " +
                                  std::to_string(c.mass_percent));
  }

  // eq. 6: the element number fractions equal the sand's, which go as mass% / d^3.
  std::vector<double> weight(sieve.size());
  for (size_t i = 0; i < sieve.size(); ++i) weight[i] = sieve[i].mass_percent / std::pow(sieve[i].sieve_mm, 3);
  const double weight_sum = std::accumulate(weight.begin(), weight.end(), 0.0);
  if (!(weight_sum > 0)) throw std::invalid_argument("sieve analysis: all mass percentages are zero");

  // Largest-remainder rounding: the counts sum to N exactly.
  std::vector<double> exact(sieve.size());
  std::vector<int> count(sieve.size());
  int assigned = 0;
  for (size_t i = 0; i < sieve.size(); ++i) {
    exact[i] = element_count * weight[i] / weight_sum;
    count[i] = static_cast<int>(std::floor(exact[i]));
    assigned += count[i];
  }
  std::vector<size_t> order(sieve.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) {
    return exact[a] - count[a] > exact[b] - count[b];
  });
  for (int k = 0; k < element_count - assigned; ++k) ++count[order[k]];

  // eq. 4-5: one scale s for every class, so that the element volume equals the solid volume.
  double sieve_volume_mm3 = 0;
  for (size_t i = 0; i < sieve.size(); ++i) sieve_volume_mm3 += count[i] * kPi / 6 * std::pow(sieve[i].sieve_mm, 3);
  const double scale_m_per_mm = std::cbrt(solid_volume_m3 / sieve_volume_mm3);

  std::vector<ElementClass> classes;
  for (size_t i = 0; i < sieve.size(); ++i) {
    if (count[i] == 0) continue;
    ElementClass c;
    c.count = count[i];
    c.sieve_mm = sieve[i].sieve_mm;
    c.diameter_m = scale_m_per_mm * sieve[i].sieve_mm;
    c.core_diameter_m = law.core_ratio * c.diameter_m;
    c.shell_m = (c.diameter_m - c.core_diameter_m) / 2;
    c.core_stiffness_N_per_m = law.core_stiffness_coeff * std::sqrt(c.diameter_m);
    c.shell_stiffness_N_per_m = law.shell_to_core_stiffness * c.core_stiffness_N_per_m;
    classes.push_back(c);
  }
  return classes;
}

std::vector<std::string> element_table_warnings(const std::vector<ElementClass>& classes,
                                                const std::vector<SieveClass>& sieve) {
  std::vector<std::string> out;
  std::string empty;
  for (const SieveClass& k : sieve) {
    if (k.mass_percent <= 0) continue;
    bool has = false;
    for (const ElementClass& c : classes) has = has || std::abs(c.sieve_mm - k.sieve_mm) < 1e-9;
    if (!has) {
      char b[64];
      std::snprintf(b, sizeof b, "%s%g mm (%g %%)", empty.empty() ? "" : ", ", k.sieve_mm, k.mass_percent);
      empty += b;
    }
  }
  if (!empty.empty())
    out.push_back("no element comes from the sieve" + std::string(empty.find(',') == std::string::npos ? " " : "s ") +
                  empty + ": too small a share of the elements at this count; their mass is spread over the other "
                  "classes (more elements would give them some)");
  double d_min = 0, d_max = 0;
  for (const ElementClass& c : classes) {
    if (c.count <= 0) continue;
    d_min = d_min > 0 ? std::min(d_min, c.diameter_m) : c.diameter_m;
    d_max = std::max(d_max, c.diameter_m);
  }
  if (d_min > 0 && d_max / d_min > kSizeRatioWarning) {
    char b[320];
    std::snprintf(b, sizeof b,
                  "the largest element is %.3g times the smallest (%.3g mm against %.3g mm): the smallest set the "
                  "time step (it shrinks with the diameter), so the run is the longer; merging the finest sieves "
                  "into the next coarser one in the sieve file shortens it (sizes within %g:1 are the paper's)",
                  d_max / d_min, d_max * 1e3, d_min * 1e3, kSizeRatioWarning);
    out.push_back(b);
  }
  return out;
}

double total_volume_m3(const std::vector<ElementClass>& classes) {
  double v = 0;
  for (const auto& c : classes) v += c.count * kPi / 6 * std::pow(c.diameter_m, 3);
  return v;
}

int total_count(const std::vector<ElementClass>& classes) {
  int n = 0;
  for (const auto& c : classes) n += c.count;
  return n;
}

std::vector<SieveClass> read_sieve_csv(const std::string& path) {
  // A sieve analysis is a few lines: anything else (a device, a huge file) is refused before reading.
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw std::invalid_argument("sieve file '" + path + "': " + (std::filesystem::exists(path, ec) ? "not a regular file" : "no such file"));
  if (std::filesystem::file_size(path, ec) > (1u << 20))
    throw std::invalid_argument("sieve file '" + path + "': larger than 1 MB, not a sieve analysis");
  std::ifstream in(path);
  if (!in) throw std::invalid_argument("sieve file '" + path + "': cannot open");
  std::string line;
  int line_no = 0;
  int col_sieve = -1, col_mass = -1, pan_line = 0;
  std::vector<SieveClass> sieve;
  while (std::getline(in, line)) {
    ++line_no;
    if (trim(line).empty() || trim(line)[0] == '#') continue;
    const auto cells = split_csv(line);
    if (col_sieve < 0) {
      for (size_t k = 0; k < cells.size(); ++k) {
        if (cells[k] == "sieve_mm") col_sieve = static_cast<int>(k);
        if (cells[k] == "mass_percent") col_mass = static_cast<int>(k);
      }
      if (col_sieve < 0 || col_mass < 0)
        throw std::invalid_argument("sieve file '" + path + "' line " + std::to_string(line_no) +
                                    ": header must name columns sieve_mm and mass_percent");
      continue;
    }
    const size_t need = static_cast<size_t>(std::max(col_sieve, col_mass));
    if (cells.size() <= need)
      throw std::invalid_argument("sieve file '" + path + "' line " + std::to_string(line_no) +
                                  ": expected " + std::to_string(need + 1) + " columns");
    SieveClass c;
    try {
      size_t used = 0;
      c.sieve_mm = std::stod(cells[col_sieve], &used);
      if (used != cells[col_sieve].size()) throw std::invalid_argument("");
      c.mass_percent = std::stod(cells[col_mass], &used);
      if (used != cells[col_mass].size()) throw std::invalid_argument("");
    } catch (const std::exception&) {
      throw std::invalid_argument("sieve file '" + path + "' line " + std::to_string(line_no) +
                                  ": not a number in sieve_mm or mass_percent");
    }
    // 0 is the pan: what passed the finest sieve (every foundry sieve analysis has one).
    if (!(c.sieve_mm >= 0))
      throw std::invalid_argument("sieve file '" + path + "' line " + std::to_string(line_no) +
                                  ": sieve_mm must be positive, or 0 for the pan");
    if (c.sieve_mm == 0 && pan_line)
      throw std::invalid_argument("sieve file '" + path + "' line " + std::to_string(line_no) +
                                  ": a second pan row (sieve_mm 0; the first is on line " + std::to_string(pan_line) + ")");
    if (c.sieve_mm == 0) pan_line = line_no;
    if (!(c.mass_percent >= 0))
      throw std::invalid_argument("sieve file '" + path + "' line " + std::to_string(line_no) +
                                  ": mass_percent must not be negative");
    sieve.push_back(c);
  }
  if (col_sieve < 0) throw std::invalid_argument("sieve file '" + path + "': empty");
  if (sieve.empty()) throw std::invalid_argument("sieve file '" + path + "': no data rows");
  std::sort(sieve.begin(), sieve.end(), [](const SieveClass& a, const SieveClass& b) { return a.sieve_mm > b.sieve_mm; });
  // The pan's grains are finer than the finest sieve: they get the next opening of the sqrt(2)
  // series below it (docs/psd.md).
  if (pan_line) {
    if (sieve.size() < 2)
      throw std::invalid_argument("sieve file '" + path + "' line " + std::to_string(pan_line) +
                                  ": a pan row (sieve_mm 0) needs at least one sieve above it");
    sieve.back().sieve_mm = sieve[sieve.size() - 2].sieve_mm / std::sqrt(2.0);
  }
  // Mass retained per sieve, in percent of the sample: the rows sum to 100 (a sieve analysis
  // loses a little; more is a mistake). Cumulative percentages (passing or retained) run up to
  // 100 row by row and sum to far more.
  double sum = 0, largest = 0;
  bool rising = true, falling = true;
  for (std::size_t k = 0; k < sieve.size(); ++k) {
    sum += sieve[k].mass_percent;
    largest = std::max(largest, sieve[k].mass_percent);
    if (k && sieve[k].mass_percent < sieve[k - 1].mass_percent) rising = false;
    if (k && sieve[k].mass_percent > sieve[k - 1].mass_percent) falling = false;
  }
  if (std::abs(sum - 100) > kSieveSumTolerancePercent) {
    const bool cumulative = sieve.size() > 2 && (rising || falling) && std::abs(largest - 100) <= kSieveSumTolerancePercent;
    char figure[32];
    std::snprintf(figure, sizeof figure, "%.4g", sum);
    throw std::invalid_argument(
        "sieve file '" + path + "': mass_percent sums to " + figure + " %, not 100 +- " +
        std::to_string(static_cast<int>(kSieveSumTolerancePercent)) + " %" +
        (cumulative ? ": these look like cumulative percentages (passing or retained); give the mass retained on "
                      "each sieve alone (the differences of consecutive rows)"
                    : ": give the mass retained on each sieve, in percent of the sample"));
  }
  return sieve;
}

}  // namespace gsdem
