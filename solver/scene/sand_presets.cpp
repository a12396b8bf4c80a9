#include "scene/sand_presets.hpp"

#include <stdexcept>

namespace gsdem {

namespace {
// Solid volume of the sample implied by the paper's tables (sum N (pi/6) d_e^3):
// Table 2 gives 6.86e-5 m^3 for the ceramic sands, Table 5 gives 7.34e-5 m^3 for silica.
constexpr double kCeramicSolid_m3 = 6.86e-5;
constexpr double kSilicaSolid_m3 = 7.34e-5;
// Densities are not in the paper. Ceramic: 2185 kg/m^3, as the peer decks in bench/peers use, so
// both simulate the same masses. Silica: quartz, 2650 kg/m^3 (the paper: silica compacts further,
// "influenced by the densities of sands").
constexpr double kCeramicDensity = 2185;
constexpr double kSilicaDensity = 2650;

// ElementLaw per sand, fitted to the sand's own table: k_c / sqrt(d_e), k_s / k_c, d_c / d_e.
constexpr ElementLaw kLaw650{0.888, 3.588e6, 0.20};     // Table 2
constexpr ElementLaw kLawSilica{0.898, 2.633e6, 0.111};  // Table 5
constexpr ElementLaw kLawM650{0.888, 3.513e6, 0.20};    // Table 7
constexpr ElementLaw kLawM950{0.888, 3.396e6, 0.35};    // Table 8; also used for #950 (no table)
}  // namespace

const std::vector<SandPreset>& sand_presets() {
  // Table 1. Silica and #650/#950 use the printed sieve openings. The mono-size sands' Tables 7 and 8
  // list the #650 element diameters (7.16, 5.07, 3.58 and 5.07, 3.58, 2.53, 1.79 mm): the paper
  // identified them on the standard sqrt(2) sieve series 0.212/0.150/0.106 and 0.150/0.106/0.075/
  // 0.053 mm, which is what reproduces their counts (Table 1(a)'s 0.128/0.091 would give 318, not
  // 322, elements of 2.53 mm for M950). docs/psd.md has the comparison.
  static const std::vector<SandPreset> presets = {
      {"silica", {{0.363, 11.6}, {0.256, 26.0}, {0.181, 21.4}, {0.128, 38.6}, {0.091, 2.4}},
       kSilicaSolid_m3, kSilicaDensity, kLawSilica},
      {"M650", {{0.212, 14.1}, {0.150, 83.2}, {0.106, 2.6}}, kCeramicSolid_m3, kCeramicDensity, kLawM650},
      {"M950", {{0.150, 5.4}, {0.106, 90.4}, {0.075, 4.0}, {0.053, 0.2}}, kCeramicSolid_m3,
       kCeramicDensity, kLawM950},
      {"650", {{0.300, 2.9}, {0.212, 40.3}, {0.150, 43.0}, {0.106, 12.2}}, kCeramicSolid_m3,
       kCeramicDensity, kLaw650},
      {"950", {{0.300, 1.3}, {0.212, 14.5}, {0.150, 20.3}, {0.106, 44.2}, {0.075, 17.8}},
       kCeramicSolid_m3, kCeramicDensity, kLawM950},
  };
  return presets;
}

const SandPreset& sand_preset(const std::string& name) {
  // "#650" as the paper writes it, or "650".
  const std::string bare = !name.empty() && name[0] == '#' ? name.substr(1) : name;
  for (const auto& p : sand_presets())
    if (p.name == bare) return p;
  std::string known;
  for (const auto& p : sand_presets()) known += (known.empty() ? "" : ", ") + p.name;
  throw std::invalid_argument("sand '" + name + "' is not a preset (known: " + known + ")");
}

namespace {
struct PaperTable {
  const char* sand;
  int elements;
  std::vector<ElementClass> classes;  // largest first
};

// {count, d_e, d_c, t, k_c, k_s, sieve}
const std::vector<PaperTable>& paper_tables() {
  static const std::vector<PaperTable> tables = {
      {"650", 942,  // Table 2
       {{4, 1.01e-2, 9.00e-3, 5.67e-4, 361135, 72227, 0.300},
        {146, 7.16e-3, 6.36e-3, 4.00e-4, 303590, 60718, 0.212},
        {439, 5.07e-3, 4.50e-3, 2.83e-4, 255374, 51075, 0.150},
        {353, 3.58e-3, 3.18e-3, 2.00e-4, 214656, 42931, 0.106}}},
      {"650", 3181,  // Table 4 (printed under "Table 3" in the text)
       {{13, 6.76e-3, 6.00e-3, 3.78e-4, 288982, 101144, 0.300},
        {492, 4.77e-3, 4.24e-3, 2.67e-4, 242922, 85023, 0.212},
        {1483, 3.38e-3, 3.00e-3, 1.89e-4, 204341, 71519, 0.150},
        {1193, 2.39e-3, 2.12e-3, 1.33e-4, 171772, 60120, 0.106}}},
      {"silica", 1017,  // Table 5 (printed smallest first)
       {{9, 1.21e-2, 1.09e-2, 6.24e-4, 289883, 32209, 0.363},
        {58, 8.56e-3, 7.68e-3, 4.40e-4, 243437, 27049, 0.256},
        {136, 6.05e-3, 5.43e-3, 3.11e-4, 204691, 22744, 0.181},
        {694, 4.28e-3, 3.84e-3, 2.20e-4, 172136, 19126, 0.128},
        {120, 3.04e-3, 2.73e-3, 1.56e-4, 145145, 16127, 0.091}}},
      {"M650", 961,  // Table 7
       {{51, 7.16e-3, 6.36e-3, 4.00e-4, 297319, 59464, 0.212},
        {836, 5.07e-3, 4.50e-3, 2.83e-4, 250099, 50020, 0.150},
        {74, 3.58e-3, 3.18e-3, 2.00e-4, 210222, 42044, 0.106}}},
      {"M950", 2998,  // Table 8
       {{54, 5.07e-3, 4.50e-3, 2.83e-4, 241785, 84625, 0.150},
        {2576, 3.58e-3, 3.18e-3, 2.00e-4, 203233, 71132, 0.106},
        {322, 2.53e-3, 2.25e-3, 1.42e-4, 170951, 59833, 0.075},
        {46, 1.79e-3, 1.59e-3, 1.00e-4, 143708, 50298, 0.053}}},
  };
  return tables;
}
}  // namespace

std::optional<std::vector<ElementClass>> paper_table(const std::string& sand, int element_count) {
  for (const auto& t : paper_tables())
    if (sand == t.sand && element_count == t.elements) return t.classes;
  return std::nullopt;
}

}  // namespace gsdem
