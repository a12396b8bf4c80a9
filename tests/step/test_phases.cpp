// Each phase type's part in a run (step/phases.cpp): what it does at its start, before each step
// and at its end, and the condition that ends it early, on a bed of two elements.
#include <catch2/catch.hpp>

#include "step/diagnostics.hpp"
#include "step/phases.hpp"
#include "step/simulation.hpp"
#include "support.hpp"

using namespace gsdem;

namespace {
struct Bed {
  Scene scene = test::scene_from(test::base_scene("hcss, gravity"));
  Particles particles;
  Plate plate;
  PhaseRecord record;
  double time_s = 0.3, start_s = 0.1, pressure_Pa = 0, load_N = 0, dt_s = 1e-5;
  Bed() {
    test::place(particles, scene, 2, Eigen::Vector3d(0, 0, 0.01));
    test::place(particles, scene, 0, Eigen::Vector3d(0.01, 0, 0.03));
  }
  PhaseView view(const Phase& p) { return {p, plate, particles, scene, record, time_s, start_s, pressure_Pa, load_N, dt_s}; }
};
Phase of(PhaseType t) {
  Phase p;
  p.type = t;
  return p;
}
}  // namespace

TEST_CASE("fill: no plate; settled after min_time_s once the energy has risen and fallen below the threshold", "[phases]") {
  Bed b;
  Phase p = of(PhaseType::kFill);
  p.min_time_s = 0.15;
  p.kinetic_energy_per_element_J = 1e-7;
  b.plate.present = true;
  PhaseView v = b.view(p);
  const PhaseKind& fill = phase_kind(PhaseType::kFill);
  fill.start(v);
  CHECK_FALSE(b.plate.present);
  const PhaseSample calm{5e-8, 1e-6}, moving{2e-7, 1e-6}, never_fell{5e-8, 8e-8};
  CHECK(std::string(fill.ended(v, &calm)) == "settled");
  CHECK(fill.ended(v, &moving) == nullptr);
  CHECK(fill.ended(v, &never_fell) == nullptr);  // inserted at rest: not settled yet
  CHECK(fill.ended(v, nullptr) == nullptr);       // only a sample can tell
  b.time_s = 0.2;                                 // 0.1 s into the phase, before min_time_s
  CHECK(fill.ended(v, &calm) == nullptr);
  // Its end gives the elements their layers by height.
  fill.end(v);
  CHECK(b.particles.layer[0] < b.particles.layer[1]);
}

TEST_CASE("squeeze: the plate start_gap_m above the bed, moving down, until the target pressure", "[phases]") {
  Bed b;
  Phase p = of(PhaseType::kSqueeze);
  p.start_gap_m = 1e-3;
  p.speed_m_per_s = 0.05;
  p.target_pressure_Pa = 0.98e6;
  PhaseView v = b.view(p);
  const PhaseKind& squeeze = phase_kind(PhaseType::kSqueeze);
  squeeze.start(v);
  REQUIRE(b.plate.present);
  CHECK(b.plate.z_m == Approx(bed_top_m(b.particles) + 1e-3));
  CHECK(b.plate.vz_m_per_s == -0.05);
  b.pressure_Pa = 0.97e6;
  CHECK(squeeze.ended(v, nullptr) == nullptr);
  b.pressure_Pa = 0.98e6;
  CHECK(std::string(squeeze.ended(v, nullptr)) == "target pressure");
  CHECK(squeeze.reaches_target());
  squeeze.end(v);
  CHECK(b.plate.vz_m_per_s == 0);
  // A plate already down stays where it is; one that would start above the flask starts at its top.
  b.plate.z_m = 0.02;
  squeeze.start(v);
  CHECK(b.plate.z_m == 0.02);
  b.plate.present = false;
  p.start_gap_m = 1.0;
  squeeze.start(v);
  CHECK(b.plate.z_m == b.scene.flask.height_m);
  // A pattern the plate carries, reaching 20 mm below its face, starts above the bed too.
  Pattern hanging;
  hanging.motion = Pattern::Motion::kWithPlate;
  hanging.mesh.vertices = {{0, 0, -0.02}, {0.01, 0, 0}, {0, 0.01, 0}};
  b.scene.patterns.push_back(hanging);
  b.plate.present = false;
  p.start_gap_m = 1e-3;
  squeeze.start(v);
  CHECK(b.plate.z_m == Approx(bed_top_m(b.particles) + 1e-3 + 0.02));
}

TEST_CASE("hold: the servo's speed is 4 x the relative pressure error times servo_speed_m_per_s, limited to it", "[phases]") {
  Bed b;
  Phase p = of(PhaseType::kHold);
  p.target_pressure_Pa = 1e6;
  p.servo_speed_m_per_s = 0.05;
  PhaseView v = b.view(p);
  const PhaseKind& hold = phase_kind(PhaseType::kHold);
  b.pressure_Pa = 0.9e6;  // 10 % short: down at 0.4 x 0.05
  hold.before_step(v);
  CHECK(b.plate.vz_m_per_s == Approx(-0.02));
  b.pressure_Pa = 1.05e6;  // 5 % over: up at 0.2 x 0.05
  hold.before_step(v);
  CHECK(b.plate.vz_m_per_s == Approx(0.01));
  b.pressure_Pa = 0;  // far short: the servo's limit
  hold.before_step(v);
  CHECK(b.plate.vz_m_per_s == Approx(-0.05));
  CHECK(hold.ended(v, nullptr) == nullptr);  // a hold ends at its max_time_s
  CHECK_FALSE(hold.reaches_target());
}

TEST_CASE("release: the plate lifted at speed_m_per_s, stopped at the end", "[phases]") {
  Bed b;
  Phase p = of(PhaseType::kRelease);
  p.speed_m_per_s = 0.02;
  PhaseView v = b.view(p);
  const PhaseKind& release = phase_kind(PhaseType::kRelease);
  release.start(v);
  CHECK(b.plate.vz_m_per_s == 0.02);
  release.end(v);
  CHECK(b.plate.vz_m_per_s == 0);
}

TEST_CASE("ram: the rammer released start_gap_m above the bed falls freely: the closed form of its steps", "[phases]") {
  Bed b;
  Phase p = of(PhaseType::kRam);
  p.drop_height_m = 0.0508;
  p.start_gap_m = 0.01;
  PhaseView v = b.view(p);
  const PhaseKind& ram = phase_kind(PhaseType::kRam);
  const double g = b.scene.gravity_m_per_s2, dt = b.dt_s;
  const double top = bed_top_m(b.particles);
  ram.start(v);
  REQUIRE(b.plate.present);
  const double z0 = top + p.start_gap_m, v0 = -std::sqrt(2 * g * (p.drop_height_m - p.start_gap_m));
  CHECK(b.plate.z_m == Approx(z0).epsilon(1e-15));
  CHECK(b.plate.vz_m_per_s == Approx(v0).epsilon(1e-15));
  CHECK(b.record.bed_height_before_m == top);
  // Simulation::step: before_step (the rammer's kick), then z += v dt. The first step after the
  // release keeps the release speed (the last load is of another plate).
  const int n = 1000;
  for (int k = 0; k < n; ++k) {
    ram.before_step(v);
    b.plate.z_m += b.plate.vz_m_per_s * dt;
    b.time_s += dt;
  }
  // Symplectic Euler under constant g: v_n = v0 - (n - 1) g dt, z_n = z0 + n v0 dt - g dt^2 n (n - 1) / 2.
  CHECK(b.plate.vz_m_per_s == Approx(v0 - (n - 1) * g * dt).epsilon(1e-12));
  CHECK(b.plate.z_m == Approx(z0 + n * v0 * dt - g * dt * dt * n * (n - 1) / 2.0).epsilon(1e-12));
  // ... which is the free fall z0 + v0 t - g t^2 / 2 to within g t dt.
  const double t = n * dt;
  CHECK(std::abs(b.plate.z_m - (z0 + v0 * t - g * t * t / 2)) < g * t * dt);
  // The speed at the bed's top is that of a fall from drop_height_m, sqrt(2 g h), to O(dt).
  const double fallen = z0 - b.plate.z_m;
  CHECK(b.plate.vz_m_per_s * b.plate.vz_m_per_s == Approx(2 * g * (p.drop_height_m - p.start_gap_m + fallen)).epsilon(1e-3));
  // A load of m g holds it: no acceleration.
  b.load_N = p.rammer_mass_kg * g;
  const double held = b.plate.vz_m_per_s;
  ram.before_step(v);
  CHECK(b.plate.vz_m_per_s == Approx(held).epsilon(1e-12));
}

TEST_CASE("ram: a drop ends with the rammer at rest on the bed, its height recorded and the rammer released again", "[phases]") {
  Bed b;
  Phase p = of(PhaseType::kRam);
  p.drops = 2;
  p.rest_speed_m_per_s = 0.01;
  PhaseView v = b.view(p);
  const PhaseKind& ram = phase_kind(PhaseType::kRam);
  const double weight_N = p.rammer_mass_kg * b.scene.gravity_m_per_s2;
  ram.start(v);
  const double released_at = b.plate.z_m;
  // After the release's step: at the deepest point of the impact (slow, but the bed pushes back
  // with five times the weight), at the top of a bounce (slow, the bed not touched), ringing on the
  // bed too fast: none is at rest.
  b.time_s += b.dt_s;
  b.plate.z_m = 0.02;
  for (const auto& [speed, load] : {std::pair{0.0, 5 * weight_N}, {0.0, 0.0}, {0.02, weight_N}}) {
    b.plate.vz_m_per_s = speed;
    b.load_N = load;
    CHECK(ram.ended(v, nullptr) == nullptr);
    ram.before_step(v);
    b.plate.z_m = 0.02;
  }
  CHECK(b.record.drop_heights_m.empty());
  // At rest: slower than rest_speed_m_per_s, the load within 25 % of the weight. The height is
  // recorded and the rammer released again, the bed's last load ignored for the release's step.
  b.plate.vz_m_per_s = 0.005;
  b.load_N = 1.2 * weight_N;
  CHECK(ram.ended(v, nullptr) == nullptr);  // the first of two drops
  ram.before_step(v);
  REQUIRE(b.record.drop_heights_m.size() == 1);
  CHECK(b.record.drop_heights_m[0] == 0.02);
  CHECK(b.plate.z_m == released_at);
  CHECK(b.plate.vz_m_per_s == -std::sqrt(2 * b.scene.gravity_m_per_s2 * (p.drop_height_m - p.start_gap_m)));
  CHECK(b.record.event_start_s == b.time_s);
  CHECK(ram.ended(v, nullptr) == nullptr);
  // The second drop, the last, ends the phase at rest.
  b.time_s += b.dt_s;
  b.plate.z_m = 0.019;
  b.plate.vz_m_per_s = -0.001;
  b.load_N = 0.8 * weight_N;
  CHECK(std::string(ram.ended(v, nullptr)) == "rammed");
  ram.end(v);
  CHECK(b.record.drop_heights_m == std::vector<double>{0.02, 0.019});
  CHECK(b.plate.vz_m_per_s == 0);
  CHECK_FALSE(ram.reaches_target());
  // Cut short by max_time_s within a drop: that drop is not recorded.
  b.record = PhaseRecord{};  // as the time loop begins each phase
  ram.start(v);
  b.time_s += b.dt_s;
  b.plate.vz_m_per_s = -0.5;
  ram.end(v);
  CHECK(b.record.drop_heights_m.empty());
}

TEST_CASE("ram: an impact on a free element conserves the momentum of rammer and element", "[phases]") {
  // One element in the air, no damping (the shells elastic): the rammer (twice its mass) hits it
  // and both fly on. Over the steps after the release, gravity alone changes their momentum:
  // the bed's load kicks the rammer as the contact's force kicks the element.
  Scene scene = test::scene_from(test::base_scene(
      "hcss, gravity",
      "insertion: {particles: [{class: 2, position: [0, 0, 0.1]}]}\n"
      "time_step: {adaptive: false}\n"
      "phases: [{type: fill, max_time_s: 1.0e-5},\n"
      "         {type: ram, rammer_mass_kg: 1.0e-3, drop_height_m: 0.0520, start_gap_m: 0.001, max_time_s: 0.004}]\n"));
  const double m = initial_packing(scene).mass[0], M = 2 * m;
  scene.phases[1].rammer_mass_kg = M;
  Simulation sim(scene);
  struct Watch : RunObserver {
    std::vector<double> t, rammer_v, element_v;
    void on_step(const Simulation& s, PhaseType ph) override {
      if (ph != PhaseType::kRam) return;
      t.push_back(s.time_s());
      rammer_v.push_back(s.plate().vz_m_per_s);
      element_v.push_back(s.particles().vel[2]);
    }
  } w;
  sim.run(w);
  REQUIRE(w.t.size() > 100);
  REQUIRE(sim.phases_done().back().ended_by == "max_time_s");  // no bed to rest on
  const double g = scene.gravity_m_per_s2;
  const std::size_t last = w.t.size() - 1;
  const double u_before = w.element_v[0] - w.rammer_v[0], u_after = w.element_v[last] - w.rammer_v[last];
  REQUIRE(u_before > 0.9);  // closing at about 1 m/s
  CHECK(u_after == Approx(-u_before).epsilon(1e-3));  // and parting at the same speed: elastic
  const double p_before = M * w.rammer_v[0] + m * w.element_v[0], p_after = M * w.rammer_v[last] + m * w.element_v[last];
  CHECK(p_after - p_before == Approx(-(M + m) * g * (w.t[last] - w.t[0])).epsilon(1e-9));
  // The two-body collision's closed form: the element leaves at v + 2 M / (M + m) u_before.
  CHECK(w.element_v[last] - w.element_v[0] + g * (w.t[last] - w.t[0]) == Approx(-2 * M / (M + m) * u_before).epsilon(1e-3));
}
