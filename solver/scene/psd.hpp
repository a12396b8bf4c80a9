// Particle size distribution identification (paper eq. 4-6, Tables 1-8).
//
// A sieve analysis (opening d_si, mass percent) and a total element count N give element classes:
//   number fraction of class i  ~ mass%_i / d_si^3            (eq. 6: P_ns,i = P_ne,i)
//   element diameter d_ei = s d_si, one scale s for all     (eq. 5: d_si/d_sav = d_ei/d_eav)
//   s chosen so that sum N_i (pi/6) d_ei^3 = solid volume   (eq. 4: total mass conserved)
#pragma once
#include <string>
#include <vector>

namespace gsdem {

struct SieveClass {
  double sieve_mm;      // sieve opening
  double mass_percent;  // mass retained on it
};

// How an element's hard core and stiffnesses follow from its diameter when no paper table applies.
// Tables 2-8: d_c ~ 0.888 d_e (ceramic) to 0.898 d_e (silica); k_c grows as sqrt(d_e); k_s / k_c fixed.
struct ElementLaw {
  double core_ratio = 0.888;             // d_c / d_e
  double core_stiffness_coeff = 3.59e6;  // k_c = coeff * sqrt(d_e [m])   [N/m^1.5]
  double shell_to_core_stiffness = 0.2;  // k_s / k_c
};

struct ElementClass {
  int count = 0;
  double diameter_m = 0;       // d_e
  double core_diameter_m = 0;  // d_c
  double shell_m = 0;          // t = (d_e - d_c) / 2
  double core_stiffness_N_per_m = 0;
  double shell_stiffness_N_per_m = 0;
  double sieve_mm = 0;         // the sieve the class came from (0 for a paper table without one)
};

// Counts by eq. 6 with largest-remainder rounding (the counts sum to N exactly), then diameters by
// eq. 4-5. Classes whose count rounds to zero are dropped. Throws std::invalid_argument on bad input.
std::vector<ElementClass> identify_elements(const std::vector<SieveClass>& sieve, int element_count,
                                            double solid_volume_m3, const ElementLaw& law);

// What a user should hear of an element table made from `sieve` (empty: the paper's own table):
// sieves that got no element (their mass is spread over the others), and a largest-to-smallest
// diameter ratio over kSizeRatioWarning (the smallest elements set the step, and with it the run's
// cost). Empty when all is well.
constexpr double kSizeRatioWarning = 4;
std::vector<std::string> element_table_warnings(const std::vector<ElementClass>& classes,
                                                const std::vector<SieveClass>& sieve = {});

double total_volume_m3(const std::vector<ElementClass>& classes);
int total_count(const std::vector<ElementClass>& classes);

// How far the mass percentages of a sieve analysis may sum from 100 (what a sieving loses).
constexpr double kSieveSumTolerancePercent = 2;

// Reads a sieve analysis CSV with a header naming the columns sieve_mm and mass_percent
// (any order, other columns ignored), the mass retained on each sieve in percent of the sample;
// sieve_mm 0 is the pan (given the next opening of the sqrt(2) series below the finest sieve).
// The percentages must sum to 100 +- kSieveSumTolerancePercent. Errors name the file and line.
std::vector<SieveClass> read_sieve_csv(const std::string& path);

}  // namespace gsdem
