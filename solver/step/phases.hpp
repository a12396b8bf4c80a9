// What each phase type does to a run, one class per type: its start (the plate lowered, its speed
// set), what it does before each step (the hold's servo), the condition that ends it before its
// max_time_s, and its end (the fill's layers, the plate stopped). The time loop
// (Simulation::run_phase) calls these through phase_kind() and knows no phase by name; the scene
// reads each type's keys in scene/scene_phases.cpp.
#pragma once
#include <string>
#include <vector>

#include "scene/scene.hpp"
#include "step/particles.hpp"
#include "step/rank_exchange.hpp"
#include "step/walls.hpp"

namespace gsdem {

// What a phase keeps of itself from step to step and reports at its end (run.json's row of the
// phase); saved with the run. Begun anew at each phase's start.
struct PhaseRecord {
  double event_start_s = 0;            // ram: when the current drop began
  double bed_height_before_m = 0;      // ram: the bed's height before the first drop
  std::vector<double> drop_heights_m;  // ram: the bed's height after each drop
  template <class Archive>
  void archive(Archive& a) {
    a(event_start_s, bed_height_before_m, drop_heights_m);
  }
};

// What a phase sees of the run and may move.
struct PhaseView {
  const Phase& phase;
  Plate& plate;
  Particles& particles;
  const Scene& scene;
  PhaseRecord& record;
  const double& time_s;                      // now
  const double& phase_start_s;
  const double& plate_pressure_filtered_Pa;  // the plate pressure low-pass filtered with the phase's filter
  const double& plate_load_N;                // the last step's upward force of the bed on the plate
  const double& dt_s;                        // the next step's
  // On a rank of a run on several, the other ranks (its own elements are the first of `particles`,
  // own_elements); none on one process.
  const RankExchange* ranks = nullptr;
};

// The bed's top (m) over the ranks' elements; bed_top_m of the particles on one process.
double bed_top_m(const PhaseView& v);

// At a history sample: the kinetic energy per element now and its peak over the phase so far.
struct PhaseSample {
  double kinetic_energy_per_element_J;
  double peak_energy_per_element_J;
};

class PhaseKind {
 public:
  virtual ~PhaseKind() = default;
  virtual void start(PhaseView&) const {}
  virtual void before_step(PhaseView&) const {}
  // After a step: why the phase ends now ("settled", "target pressure"), or nullptr. sampled: the
  // step's history sample, when the step took one.
  virtual const char* ended(const PhaseView&, const PhaseSample* /*sampled*/) const { return nullptr; }
  virtual void end(PhaseView&) const {}
  // Whether ending by its condition means the run reached its target (run.json's
  // target_pressure_reached).
  virtual bool reaches_target() const { return false; }
};

const PhaseKind& phase_kind(PhaseType type);

}  // namespace gsdem
