// What each phase type does to a run, one class per type: its start (the plate lowered, its speed
// set), what it does before each step (the hold's servo), the condition that ends it before its
// max_time_s, and its end (the fill's layers, the plate stopped). The time loop
// (Simulation::run_phase) calls these through phase_kind() and knows no phase by name; the scene
// reads each type's keys in scene/scene_phases.cpp.
#pragma once
#include <string>

#include "scene/scene.hpp"
#include "step/particles.hpp"
#include "step/walls.hpp"

namespace gsdem {

// What a phase sees of the run and may move.
struct PhaseView {
  const Phase& phase;
  Plate& plate;
  Particles& particles;
  const Scene& scene;
  const double& time_s;                      // now
  const double& phase_start_s;
  const double& plate_pressure_filtered_Pa;  // the plate pressure low-pass filtered with the phase's filter
};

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
