// What a run will take, before it starts (gsdem check) and while it goes (the progress line's ETA):
// each phase's expected simulated time and steps, and the wall time at a measured cost per
// element-step. An estimate from a model of the bed, not a bound: docs/performance.md gives its
// error on the examples.
//
// The bed, phase by phase (the phases' end conditions, scene.hpp):
//   fill     settles about twice the free-fall time of the highest inserted element onto the bed,
//            the bed at the paper's fill void fraction 0.60; within [min_time_s, max_time_s]
//   squeeze  the plate travels from start_gap_m above the bed to where the bed is at the void
//            fraction of the target pressure, 0.60 - 0.31 P / 0.98 MPa (the paper's #650, Fig. 6:
//            0.60 filled, 0.29 at 0.98 MPa), at speed_m_per_s; at most max_time_s
//   hold, release   max_time_s
// The adaptive step (time_step.hpp) is the longest in the fill (shells only: the elements fall
// apart), the shortest in the hold (every core in reach at the target pressure) and their
// geometric mean in between; the examples' mean steps lie within 15 % of these.
#pragma once
#include <vector>

#include "scene/scene.hpp"
#include "step/particles.hpp"
#include "step/time_step.hpp"

namespace gsdem {

struct PhaseEstimate {
  PhaseType type;
  double duration_s;  // expected simulated time
  double dt_s;        // the step typical of it
  double steps() const { return duration_s / dt_s; }
};

// The void fraction of a filled bed (the paper's calibration target, docs/calibration.md) and the
// one a squeeze reaches at a plate pressure (the paper's #650 between the fill and 0.98 MPa).
constexpr double kFillVoidFraction = 0.60;
double squeezed_void_fraction(double plate_pressure_Pa);

// The scene's phases as expected; start_top_m: the top of the elements where the run starts (the
// insertion's, or a packing's: bed_top_m of the start).
std::vector<PhaseEstimate> expected_phases(const Scene& s, const TimeStepInfo& dt, double start_top_m);
double expected_steps(const std::vector<PhaseEstimate>& phases);
// The steps left from the scene's phase `phase`, time_in_phase_s into it: the rest of its expected
// time (none once it has run longer) and the later phases'.
double remaining_steps(const std::vector<PhaseEstimate>& phases, std::size_t phase, double time_in_phase_s);

// The wall time of one element-step (s), measured by stepping the scene from `start` for about
// budget_s (at least 20 steps) on the threads OpenMP is given: the run's start, where the elements
// fall apart. A bed in contact costs more per element-step: kDenseOverStartCost times the start's
// (the examples' runs against their first steps on this project's 2-core machine: 1.5-3.3), and
// kPatternCost times more with patterns (their triangles met by the elements near them:
// bench/pattern_cost.md, the step pattern's squeeze at 48 ns per element-step against 36 ns without it,
// its fill 1.38 and its hold 1.35 times).
struct StepCost {
  double element_step_s;
  long steps;
  int threads;
};
StepCost measure_step_cost(const Scene& s, Particles start, double budget_s);
constexpr double kDenseOverStartCost = 2.4;

// The memory a run of the scene takes beyond the program's (bytes) on the threads OpenMP is
// given: the elements' state, their neighbour lists and contact histories, the grids, the patterns.
double expected_memory_bytes(const Scene& s);
constexpr double kPatternCost = 1.31;
// The expected wall time (s) of the phases at the measured cost.
double expected_wall_s(const Scene& s, const std::vector<PhaseEstimate>& phases, const StepCost& cost, long elements);

}  // namespace gsdem
