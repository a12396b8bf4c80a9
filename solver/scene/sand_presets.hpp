// The paper's five sands (Table 1) and its element tables (Tables 2, 4, 5, 7, 8) as presets.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "scene/psd.hpp"

namespace gsdem {

struct SandPreset {
  std::string name;                 // silica, M650, M950, 650, 950
  std::vector<SieveClass> sieve;    // Table 1, largest sieve first
  double solid_volume_m3;           // implied by the paper's tables (eq. 4)
  double density_kg_per_m3;         // gsdem's choice: the paper does not state it
  ElementLaw law;                   // fitted to the sand's own table
};

const std::vector<SandPreset>& sand_presets();
const SandPreset& sand_preset(const std::string& name);  // throws naming the known sands

// The paper's own table for this sand and element count, if it prints one (Tables 2, 4, 5, 7, 8).
std::optional<std::vector<ElementClass>> paper_table(const std::string& sand, int element_count);

}  // namespace gsdem
