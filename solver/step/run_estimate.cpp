#include "step/run_estimate.hpp"

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>

#include "scene/effects.hpp"
#include "step/diagnostics.hpp"
#include "step/walls.hpp"
#include "step/simulation.hpp"

namespace gsdem {

double squeezed_void_fraction(double plate_pressure_Pa) {
  return std::max(0.15, kFillVoidFraction - 0.31 * plate_pressure_Pa / 0.98e6);
}

std::vector<PhaseEstimate> expected_phases(const Scene& s, const TimeStepInfo& dt, double start_top_m) {
  const double area_m2 = cross_section_m2(s.flask);
  const double solid_m3 = total_volume_m3(s.classes);
  double fixed_m3 = 0, carried_m3 = 0;  // the patterns' volumes in the bed: standing, and under the plate
  for (const Pattern& p : s.patterns) (p.motion == Pattern::Motion::kWithPlate ? carried_m3 : fixed_m3) += p.volume_m3;
  const auto bed_height_m = [&](double void_fraction, double patterns_m3) {
    return (solid_m3 / (1 - void_fraction) + patterns_m3) / area_m2;
  };
  // The bed as the phases leave it: its top and void fraction (a packing's: from its top).
  double top_m = start_top_m;
  double bed_void = std::clamp(1 - (solid_m3 + fixed_m3) / (area_m2 * std::max(top_m, 1e-9)), 0.0, 1.0);
  const double shortest = dt.dt_s, longest = dt.adaptive ? dt.max_dt_s : dt.dt_s;
  const double between = std::sqrt(shortest * longest);
  std::vector<PhaseEstimate> out;
  for (const Phase& ph : s.phases) {
    PhaseEstimate e{ph.type, ph.max_time_s, between};
    if (ph.type == PhaseType::kFill) {
      const double bed_m = bed_height_m(kFillVoidFraction, fixed_m3);
      const double g = (s.effects & kGravity) ? s.gravity_m_per_s2 : 0.0;
      if (g > 0) e.duration_s = std::clamp(2 * std::sqrt(2 * std::max(top_m - bed_m, 0.0) / g), ph.min_time_s, ph.max_time_s);
      e.dt_s = longest;
      top_m = bed_m;
      bed_void = kFillVoidFraction;
    } else if (ph.type == PhaseType::kSqueeze) {
      bed_void = std::min(bed_void, squeezed_void_fraction(ph.target_pressure_Pa));
      const double squeezed_m = bed_height_m(bed_void, fixed_m3 + carried_m3);
      const double travel_m = std::max(top_m + ph.start_gap_m + carried_depth_m(s) - squeezed_m, 0.0);
      if (ph.speed_m_per_s > 0) e.duration_s = std::min(travel_m / ph.speed_m_per_s, ph.max_time_s);
      top_m = squeezed_m;
    } else if (ph.type == PhaseType::kHold) {
      e.dt_s = shortest;
    }
    out.push_back(e);
  }
  return out;
}

double remaining_steps(const std::vector<PhaseEstimate>& phases, std::size_t phase, double time_in_phase_s) {
  double steps = 0;
  for (std::size_t k = phase; k < phases.size(); ++k)
    steps += (k == phase ? std::max(phases[k].duration_s - time_in_phase_s, 0.0) : phases[k].duration_s) / phases[k].dt_s;
  return steps;
}

double expected_steps(const std::vector<PhaseEstimate>& phases) { return remaining_steps(phases, 0, 0.0); }

double expected_wall_s(const Scene& s, const std::vector<PhaseEstimate>& phases, const StepCost& cost, long elements) {
  const double dense = kDenseOverStartCost * (s.patterns.empty() ? 1.0 : kPatternCost);
  return expected_steps(phases) * static_cast<double>(elements) * cost.element_step_s * dense;
}

double expected_memory_bytes(const Scene& s) {
  const double n = total_count(s.classes);
  // Per element: ~25 doubles of state (with the list build's copies of the positions and radii),
  // ~12 neighbour entries (an index and the contact history), the walls' contact history,
  // force/torque buffers per thread. bench/scale.md measures about 540 bytes.
  const double history_bytes = 8.0 * contact_history_doubles(s.effects);
  double bytes = n * (25.0 * 8 + 12 * (4 + history_bytes) + flask_walls(s.flask).size() * history_bytes +
                      omp_get_max_threads() * 48.0);
  // The grids: the bed surface's probes (a double each, at a quarter of the smallest radius), the
  // neighbour cells (a few ints per element); the patterns' triangles (vertices, normals, their
  // grid: about 300 bytes each).
  double d_min = INFINITY;
  for (const ElementClass& c : s.classes) d_min = std::min(d_min, c.diameter_m);
  const double probe_m = probe_grid_spacing_m(s.flask, d_min / 8);
  const Eigen::Vector2d half = footprint_half_size_m(s.flask);
  bytes += 8 * 4 * half.x() * half.y() / (probe_m * probe_m) + 4 * (8.0 * n + 4096);
  for (const Pattern& p : s.patterns) bytes += 300.0 * p.mesh.triangles.size();
  return bytes;
}

StepCost measure_step_cost(const Scene& s, Particles start, double budget_s) {
  Simulation sim(s, std::move(start));
  sim.step();  // the first neighbour list and the threads' start-up, which a run pays once
  using Clock = std::chrono::steady_clock;
  const Clock::time_point t0 = Clock::now();
  double wall_s = 0;
  long steps = 0;
  while (steps < 20 || wall_s < budget_s) {
    sim.step();
    ++steps;
    wall_s = std::chrono::duration<double>(Clock::now() - t0).count();
  }
  return {wall_s / (static_cast<double>(steps) * std::max<long>(sim.element_count(), 1)), steps, sim.step_threads()};
}

}  // namespace gsdem
