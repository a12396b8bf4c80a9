#include "step/phases.hpp"

#include <algorithm>
#include <cmath>

#include "step/diagnostics.hpp"

namespace gsdem {

double bed_top_m(const PhaseView& v) {
  if (!v.ranks) return bed_top_m(v.particles);
  std::vector<double> top{bed_top_m(v.particles, own_elements(v.particles, v.ranks))};
  v.ranks->max(top);
  return top[0];
}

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
  void end(PhaseView& v) const override {
    if (v.ranks) assign_layers(v.particles, own_elements(v.particles, v.ranks), v.scene.layers, *v.ranks);
    else assign_layers(v.particles, v.scene.layers);
  }
};

// Where a plate lowered onto the bed starts: start_gap_m above it, and the patterns it carries
// too (they hang below its face), but no higher than the flask.
double plate_start_m(const PhaseView& v) {
  return std::min(bed_top_m(v) + v.phase.start_gap_m + carried_depth_m(v.scene), v.scene.flask.height_m);
}

// The plate lowered to start_gap_m above the bed (unless it is down already) and moving down at
// speed_m_per_s until the filtered plate pressure reaches the target.
class Squeeze : public PhaseKind {
 public:
  void start(PhaseView& v) const override {
    if (!v.plate.present) {
      v.plate.present = true;
      v.plate.z_m = plate_start_m(v);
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

// The rammer: a free body of rammer_mass_kg whose lower face is the plate, under gravity and the
// bed's load, dropped `drops` times. Each drop releases it start_gap_m above the bed at the speed
// of a free fall from drop_height_m, v = sqrt(2 g (h - gap)); the bed, elastic, throws it back
// and it bounces until it rests on the bed (at_rest). Then the bed's height (the resting rammer's
// face) is recorded and the rammer released again. Its motion is symplectic Euler,
// v += (F/m - g) dt then z += v dt (Simulation::step): with the elements' kicks of the same
// force, the momentum of rammer and bed is conserved over an impact (exactly at a fixed step).
class Ram : public PhaseKind {
 public:
  void start(PhaseView& v) const override {
    v.record.bed_height_before_m = bed_top_m(v);
    release(v);
  }
  void before_step(PhaseView& v) const override {
    if (at_rest(v)) {
      v.record.drop_heights_m.push_back(v.plate.z_m);
      release(v);
    }
    // The last step's load belongs to where the plate was before the rammer was released.
    if (v.time_s == v.record.event_start_s) return;
    v.plate.vz_m_per_s += (v.plate_load_N / v.phase.rammer_mass_kg - v.scene.gravity_m_per_s2) * v.dt_s;
  }
  const char* ended(const PhaseView& v, const PhaseSample*) const override {
    const bool last = static_cast<int>(v.record.drop_heights_m.size()) + 1 >= v.phase.drops;
    return last && at_rest(v) ? "rammed" : nullptr;
  }
  void end(PhaseView& v) const override {
    // Cut short by max_time_s, the drop under way is not a drop done.
    if (at_rest(v)) v.record.drop_heights_m.push_back(v.plate.z_m);
    v.plate.vz_m_per_s = 0;
  }

 private:
  // Resting on the bed: slower than rest_speed_m_per_s and carried by it, the bed's load within
  // 25 % of the rammer's weight (at the deepest point of an impact it is slow too, but the load
  // is many times the weight; at the top of a bounce the load is 0). The bed's dash-pots, sized
  // by the elements' masses, damp a heavy rammer's ringing on it slowly: the bounds say when the
  // ringing is small enough to read the height to about 0.1 mm.
  static bool at_rest(const PhaseView& v) {
    const double weight_N = v.phase.rammer_mass_kg * v.scene.gravity_m_per_s2;
    return v.time_s > v.record.event_start_s && std::abs(v.plate.vz_m_per_s) < v.phase.rest_speed_m_per_s &&
           std::abs(v.plate_load_N - weight_N) <= 0.25 * weight_N;
  }
  static void release(PhaseView& v) {
    const Phase& ph = v.phase;
    v.plate.present = true;
    v.plate.z_m = plate_start_m(v);
    v.plate.vz_m_per_s = -std::sqrt(2 * v.scene.gravity_m_per_s2 * (ph.drop_height_m - ph.start_gap_m));
    v.record.event_start_s = v.time_s;
  }
};

}  // namespace

const PhaseKind& phase_kind(PhaseType type) {
  static const Fill fill;
  static const Squeeze squeeze;
  static const Hold hold;
  static const Release release;
  static const Ram ram;
  switch (type) {
    case PhaseType::kFill: return fill;
    case PhaseType::kSqueeze: return squeeze;
    case PhaseType::kHold: return hold;
    case PhaseType::kRelease: return release;
    case PhaseType::kRam: return ram;
  }
  return fill;
}

}  // namespace gsdem
