#include "step/phases.hpp"

#include <algorithm>

#include "step/diagnostics.hpp"

namespace gsdem {

namespace {

// The free fall: no plate; settled once, after min_time_s, the kinetic energy per element, having
// risen in the fall, is down again below the threshold (elements inserted at rest start below it,
// which is not "settled"). Its end gives each element its layer by height.
class Fill : public PhaseKind {
 public:
  void start(PhaseView& v) const override { v.plate.present = false; }
  const char* ended(const PhaseView& v, const PhaseSample* s) const override {
    const Phase& ph = v.phase;
    const bool settled = s && v.time_s - v.phase_start_s >= ph.min_time_s &&
                         s->kinetic_energy_per_element_J < ph.kinetic_energy_per_element_J &&
                         s->peak_energy_per_element_J > ph.kinetic_energy_per_element_J;
    return settled ? "settled" : nullptr;
  }
  void end(PhaseView& v) const override { assign_layers(v.particles, v.scene.layers); }
};

// The plate lowered to start_gap_m above the bed (unless it is down already) and moving down at
// speed_m_per_s until the filtered plate pressure reaches the target.
class Squeeze : public PhaseKind {
 public:
  void start(PhaseView& v) const override {
    if (!v.plate.present) {
      v.plate.present = true;
      v.plate.z_m = std::min(bed_top_m(v.particles) + v.phase.start_gap_m, v.scene.flask.height_m);
    }
    v.plate.vz_m_per_s = -v.phase.speed_m_per_s;
  }
  const char* ended(const PhaseView& v, const PhaseSample*) const override {
    return v.plate_pressure_filtered_Pa >= v.phase.target_pressure_Pa ? "target pressure" : nullptr;
  }
  void end(PhaseView& v) const override { v.plate.vz_m_per_s = 0; }
  bool reaches_target() const override { return true; }
};

// The plate held at the target pressure by a servo: its speed proportional to the relative
// pressure error, limited to servo_speed_m_per_s.
class Hold : public PhaseKind {
 public:
  void before_step(PhaseView& v) const override {
    const Phase& ph = v.phase;
    const double error = (ph.target_pressure_Pa - v.plate_pressure_filtered_Pa) / ph.target_pressure_Pa;
    v.plate.vz_m_per_s = -ph.servo_speed_m_per_s * std::clamp(4 * error, -1.0, 1.0);
  }
};

// The plate lifted at speed_m_per_s.
class Release : public PhaseKind {
 public:
  void start(PhaseView& v) const override { v.plate.vz_m_per_s = v.phase.speed_m_per_s; }
  void end(PhaseView& v) const override { v.plate.vz_m_per_s = 0; }
};

}  // namespace

const PhaseKind& phase_kind(PhaseType type) {
  static const Fill fill;
  static const Squeeze squeeze;
  static const Hold hold;
  static const Release release;
  switch (type) {
    case PhaseType::kFill: return fill;
    case PhaseType::kSqueeze: return squeeze;
    case PhaseType::kHold: return hold;
    case PhaseType::kRelease: return release;
  }
  return fill;
}

}  // namespace gsdem
