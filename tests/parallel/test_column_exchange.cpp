// A run's step on several ranks (solver/parallel/column_exchange.hpp, Simulation's rank
// constructor): each rank steps its column's elements with ghosts of the others', and together
// they take the one-rank run's steps. On however many ranks the program was started on (ctest: 1,
// 2, 3 and 4, label mpi); collective, so CHECK, never REQUIRE, past the first step.
#include <catch2/catch.hpp>

#include <algorithm>
#include <map>
#include <numeric>
#include <random>

#include "parallel/column_exchange.hpp"
#include "parallel/columns.hpp"
#include "step/simulation.hpp"
#include "support.hpp"

using namespace gsdem;

namespace {
// A dense block of class-2 and -3 elements on the flask's bottom (every element in contact),
// moving at random, a few shot sideways fast through the others (they cross column faces).
Particles dense_block(const Scene& s) {
  Particles p;
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1, 1);
  const double d = s.classes[2].diameter_m, spacing = 0.96 * d;
  for (int z = 0; z < 4; ++z)
    for (int y = 0; y < 8; ++y)
      for (int x = 0; x < 8; ++x) {
        const int c = (x + y + z) % 2 ? 2 : 3;
        const Eigen::Vector3d at((x - 3.5) * spacing, (y - 3.5) * spacing, 0.5 * d + z * spacing);
        test::place(p, s, c, at + 0.03 * d * Eigen::Vector3d(u(rng), u(rng), u(rng)),
                    Eigen::Vector3d(u(rng), u(rng), u(rng)) * 0.02);
      }
  for (int k : {40, 100, 170, 230}) p.v(k) = Eigen::Vector3d(k % 3 ? 1.5 : -1.5, k % 2 ? 0.8 : -0.8, 0);
  return p;
}

double top_of(const Particles& p) {
  double top = 0;
  for (std::size_t i = 0; i < p.size(); ++i) top = std::max(top, p.pos[3 * i + 2] + p.radius[i]);
  return top;
}

double smallest_radius(const Particles& p) { return *std::min_element(p.radius.begin(), p.radius.end()); }

// The plate pressing down on a bed whose top is at top_m.
void press(Simulation& sim, double top_m) {
  sim.plate().present = true;
  sim.plate().z_m = top_m - 0.002;
  sim.plate().vz_m_per_s = -0.2;
}

// Every rank's own elements' positions and velocities by id, on every rank.
std::map<std::int64_t, std::array<double, 6>> gathered(const Simulation& sim, const Communicator& world) {
  const Particles& p = sim.particles();
  std::vector<double> mine;
  for (int i = 0; i < sim.owned(); ++i) {
    mine.push_back(static_cast<double>(p.id[i]));
    mine.insert(mine.end(), {p.pos[3 * i], p.pos[3 * i + 1], p.pos[3 * i + 2], p.vel[3 * i], p.vel[3 * i + 1], p.vel[3 * i + 2]});
  }
  std::map<std::int64_t, std::array<double, 6>> all;
  const std::vector<double> m = world.gather_all(mine);
  for (std::size_t at = 0; at + 7 <= m.size(); at += 7) {
    std::array<double, 6> v;
    std::copy_n(m.begin() + at + 1, 6, v.begin());
    if (!all.emplace(static_cast<std::int64_t>(m[at]), v).second) all[-1 - static_cast<std::int64_t>(m[at])] = v;  // twice
  }
  return all;
}
}  // namespace

TEST_CASE("a squeeze on several ranks takes the one-rank run's steps, every element within round-off", "[parallel][mpi]") {
  const Communicator world = Communicator::world();
  // Both integrators: velocity Verlet moves the elements before the forces, so its ghosts are
  // refreshed inside the step's parallel region.
  const std::string integrator = GENERATE(as<std::string>(), "symplectic_euler", "velocity_verlet");
  const Scene s = test::scene_from(test::base_scene("hcss, damping, friction, cohesion, rolling, gravity",
                                                    "time_step: {integrator: " + integrator + "}\n"));
  const Particles block = dense_block(s);
  const double top = top_of(block), r_min = smallest_radius(block);
  Simulation alone(s, block);
  const ContactTable table = build_contact_table(s.classes, s.material, s.wall_material, s.effects);
  ColumnExchange exchange(world, Columns(block.pos, block.id, world.size()), ghost_reach_m(s, table));
  Simulation ranked(s, block, exchange);
  CHECK(world.sum(static_cast<long>(ranked.owned())) == static_cast<long>(block.size()));
  if (world.size() > 1) CHECK(world.sum(static_cast<long>(exchange.ghosts().count())) > 0);
  for (Simulation* sim : {&alone, &ranked}) press(*sim, top);
  // 500 steps: 88 list builds, elements migrating on 2, 3 and 4 ranks. The difference is the sums'
  // order, amplified as the elements collide: 1e-15 of the smallest radius after 250 steps, 1e-13
  // after 500, 1e-9 after 1000, 1e-6 after 2000, as between one thread and two (docs/scale.md).
  constexpr int kSteps = 500;
  for (int k = 0; k < kSteps; ++k) {
    alone.step();
    ranked.step();
  }
  // The same adaptive steps, to the round-off of the sums that set them.
  CHECK(ranked.time_s() == Approx(alone.time_s()).epsilon(1e-12));
  CHECK(ranked.plate().z_m == Approx(alone.plate().z_m).epsilon(1e-12));
  CHECK(ranked.loads().plate_N == Approx(alone.loads().plate_N).epsilon(1e-9));
  CHECK(ranked.loads().bottom_N == Approx(alone.loads().bottom_N).epsilon(1e-9));
  CHECK(alone.loads().plate_N > 1);
  CHECK(ranked.neighbours().builds() == alone.neighbours().builds());
  CHECK(alone.neighbours().builds() > 3);
  if (world.size() > 1) CHECK(world.sum(exchange.migrated()) > 0);

  const auto all = gathered(ranked, world);
  CHECK(all.size() == block.size());  // every id once (one seen twice would add a negative key)
  CHECK((all.begin()->first == 0 && all.rbegin()->first == static_cast<std::int64_t>(block.size()) - 1));
  const Particles& p = alone.particles();
  double worst_x = 0, worst_v = 0, largest_v = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const auto it = all.find(p.id[i]);
    if (it == all.end()) continue;
    for (int c = 0; c < 3; ++c) {
      worst_x = std::max(worst_x, std::abs(it->second[c] - p.pos[3 * i + c]));
      worst_v = std::max(worst_v, std::abs(it->second[3 + c] - p.vel[3 * i + c]));
      largest_v = std::max(largest_v, std::abs(p.vel[3 * i + c]));
    }
  }
  INFO(integrator << ", " << world.size() << " ranks, after " << kSteps << " steps: positions within " << worst_x << " m, velocities within "
                    << worst_v << " m/s");
  CHECK(worst_x <= 1e-9 * r_min);
  CHECK(worst_v <= 1e-9 * largest_v);

  // The samples over the ranks are the whole bed's: each pair across a face counted once.
  const Sample a = alone.sample(PhaseType::kSqueeze), r = ranked.sample(PhaseType::kSqueeze);
  CHECK(r.contacts == a.contacts);
  CHECK(a.contacts > 100);
  CHECK(r.mean_coordination == Approx(a.mean_coordination).epsilon(1e-12));
  CHECK(r.void_fraction == Approx(a.void_fraction).epsilon(1e-12));
  CHECK(r.kinetic_energy_J == Approx(a.kinetic_energy_J).epsilon(1e-9));
  CHECK(r.max_speed_m_per_s == Approx(a.max_speed_m_per_s).epsilon(1e-9));
  CHECK(r.max_overlap_over_shell == Approx(a.max_overlap_over_shell).epsilon(1e-9));
  CHECK(r.plate_pressure_Pa == Approx(a.plate_pressure_Pa).epsilon(1e-9));
}

TEST_CASE("columns rebalanced during a squeeze: the slow ranks give up elements, the run stays the one-rank run",
          "[parallel][mpi]") {
  const Communicator world = Communicator::world();
  const Scene s = test::scene_from(test::base_scene("hcss, damping, friction, cohesion, rolling, gravity"));
  const Particles block = dense_block(s);
  const double top = top_of(block), r_min = smallest_radius(block);
  Simulation alone(s, block);
  const ContactTable table = build_contact_table(s.classes, s.material, s.wall_material, s.effects);
  ColumnExchange exchange(world, Columns(block.pos, block.id, world.size()), ghost_reach_m(s, table));
  // Rank r steps as if its core were 1 + r times slower than the first rank's: a cost of its own
  // elements times that (the clock would give this on such a machine).
  Simulation* stepped = nullptr;
  exchange.rebalance_by([&] { return (1.0 + world.rank()) * stepped->owned(); });
  exchange.rebalance_every(50);
  Simulation ranked(s, block, exchange);
  stepped = &ranked;
  for (Simulation* sim : {&alone, &ranked}) press(*sim, top);
  const int before = ranked.owned();
  for (int k = 0; k < 500; ++k) {
    alone.step();
    ranked.step();
  }
  const std::vector<Rebalance> made = exchange.rebalances();
  const std::vector<double> owned = world.gather_all(static_cast<double>(ranked.owned()));
  INFO(world.size() << " ranks: " << made.size() << " rebalances; elements from " << before << " on this rank to "
                    << ranked.owned());
  if (world.size() == 1) {
    CHECK(made.empty());  // one rank is always balanced
  } else {
    REQUIRE(!made.empty());
    CHECK(made.front().slowest_over_mean > 1.1);
    // The cost per element evens out: rank r holds about 1/(1 + r) of the first rank's elements.
    double mean = 0, slowest = 0;
    for (int r = 0; r < world.size(); ++r) {
      const double cost = (1.0 + r) * owned[r];
      mean += cost / world.size();
      slowest = std::max(slowest, cost);
    }
    CHECK(slowest / mean < 1.15);
    CHECK(owned[0] > owned[world.size() - 1]);
  }
  // Moving the faces moved elements between ranks, not in space: every id once, where one rank
  // has it, to round-off.
  const auto all = gathered(ranked, world);
  CHECK(all.size() == block.size());
  double worst_x = 0;
  const Particles& p = alone.particles();
  for (std::size_t i = 0; i < p.size(); ++i) {
    const auto it = all.find(p.id[i]);
    if (it == all.end()) continue;
    for (int c = 0; c < 3; ++c) worst_x = std::max(worst_x, std::abs(it->second[c] - p.pos[3 * i + c]));
  }
  CHECK(worst_x <= 1e-9 * r_min);
  CHECK(ranked.loads().plate_N == Approx(alone.loads().plate_N).epsilon(1e-9));
}

TEST_CASE("a rebalance evens out a slow rank and a costly region at once, and then leaves the columns as they are",
          "[parallel][mpi]") {
  const Communicator world = Communicator::world();
  const Scene s = test::scene_from(test::base_scene("hcss, damping, friction, cohesion, rolling, gravity"));
  const ContactTable table = build_contact_table(s.classes, s.material, s.wall_material, s.effects);
  Particles p = dense_block(s);  // at rest: only the faces move, and the elements between ranks
  ColumnExchange exchange(world, Columns(p.pos, p.id, world.size()), ghost_reach_m(s, table));
  exchange.keep_own(p);
  // The elements at x > 0 cost three times as much to step (more contacts), and rank r steps
  // 1 + r times as slowly as the first: its time is (1 + r) times its elements' cost.
  const auto costs = [&] {
    std::vector<double> c(p.size());
    for (std::size_t i = 0; i < p.size(); ++i) c[i] = p.pos[3 * i] > 0 ? 3.0 : 1.0;
    return c;
  };
  const auto time_s = [&] {
    const std::vector<double> c = costs();
    return (1.0 + world.rank()) * std::accumulate(c.begin(), c.end(), 0.0);
  };
  const auto slowest_over_mean = [&] {
    const std::vector<double> t = world.gather_all(time_s());
    return *std::max_element(t.begin(), t.end()) / (std::accumulate(t.begin(), t.end(), 0.0) / t.size());
  };
  exchange.rebalance_by(time_s);
  exchange.rebalance_every(1);
  std::vector<double> balance;
  for (long step = 0; step < 6; ++step) {  // the first starts the clocks
    exchange.rebalance(p, costs, step, 0.0);
    std::vector<PairSpring> springs;
    exchange.migrate(p, {}, springs);
    balance.push_back(slowest_over_mean());
  }
  const long elements = world.sum(static_cast<long>(p.size()));
  INFO(world.size() << " ranks: slowest over mean " << balance.front() << " at the start, " << balance[1]
                    << " after the first rebalance, " << balance.back() << " at the end; "
                    << exchange.rebalances().size() << " rebalances");
  CHECK(elements == 256);
  if (world.size() == 1) {
    CHECK(exchange.rebalances().empty());
  } else {
    CHECK(balance.front() > 1.3);
    // One rebalance evens the times to within half an element per cut (an element takes up to 12
    // of a rank's 250 or more), below the 10 % that calls for another: there is none after it.
    CHECK(exchange.rebalances().size() == 1);
    for (std::size_t k = 1; k < balance.size(); ++k) CHECK(balance[k] < 1 + ColumnExchange::kRebalanceAbove);
  }
}

namespace {
struct Recorder : RunObserver {
  std::vector<Sample> samples;
  void on_sample(const Simulation&, const Sample& s) override { samples.push_back(s); }
};
}  // namespace

TEST_CASE("a fill and a squeeze on several ranks: their samples, the plate's start and the layers as on one process",
          "[parallel][mpi]") {
  const Communicator world = Communicator::world();
  // The block (in a wider flask, clear of its side) falls from 2 mm up, the fill ends by its time
  // and gives the layers by height over all the ranks' elements; the squeeze starts the plate
  // 0.2 mm above the whole bed's top and presses on it.
  const Scene s = test::scene_from(test::base_scene(
      "hcss, damping, friction, cohesion, rolling, gravity",
      "phases: [{type: fill, max_time_s: 0.004}, {type: squeeze, speed_m_per_s: 0.2, start_gap_m: 0.0002, "
      "target_pressure_Pa: 1.0e9, max_time_s: 0.004}]\noutput: {history_every_s: 0.0005, layers: 4}\n"
      "flask: {radius_m: 0.04, height_m: 0.1}\n"));
  Particles block = dense_block(s);
  for (std::size_t i = 0; i < block.size(); ++i) block.pos[3 * i + 2] += 0.002;
  Simulation alone(s, block);
  const ContactTable table = build_contact_table(s.classes, s.material, s.wall_material, s.effects);
  ColumnExchange exchange(world, Columns(block.pos, block.id, world.size()), ghost_reach_m(s, table));
  Simulation ranked(s, block, exchange);
  Recorder alone_samples, ranked_samples;
  alone.run(alone_samples);
  ranked.run(ranked_samples);
  CHECK(ranked.steps() == alone.steps());
  REQUIRE(ranked_samples.samples.size() == alone_samples.samples.size());  // the same on every rank
  double worst_void = 0, worst_energy = 0, worst_plate = 0;
  long contact_mismatches = 0;
  for (std::size_t k = 0; k < alone_samples.samples.size(); ++k) {
    const Sample& a = alone_samples.samples[k];
    const Sample& r = ranked_samples.samples[k];
    worst_void = std::max(worst_void, std::abs(r.void_fraction - a.void_fraction));
    worst_energy = std::max(worst_energy, std::abs(r.kinetic_energy_J - a.kinetic_energy_J) / std::max(1e-30, a.kinetic_energy_J));
    worst_plate = std::max(worst_plate, std::abs(r.plate_z_m - a.plate_z_m));
    contact_mismatches += r.contacts != a.contacts;
  }
  CHECK(worst_void <= 1e-12);
  CHECK(worst_energy <= 1e-9);
  CHECK(worst_plate <= 1e-12);
  CHECK(contact_mismatches == 0);
  CHECK(std::any_of(alone_samples.samples.begin(), alone_samples.samples.end(),
                    [](const Sample& q) { return q.plate_pressure_Pa > 0; }));  // the plate reached the bed

  // Each element's layer, by id, as on one process.
  std::map<std::int64_t, int> layer_of;
  for (std::size_t i = 0; i < alone.particles().size(); ++i) layer_of[alone.particles().id[i]] = alone.particles().layer[i];
  int wrong_layer = 0;
  for (int i = 0; i < ranked.owned(); ++i) wrong_layer += ranked.particles().layer[i] != layer_of[ranked.particles().id[i]];
  CHECK(world.sum(static_cast<long>(wrong_layer)) == 0);
  std::vector<int> per_layer(4, 0);
  for (const auto& [id, layer] : layer_of) ++per_layer[layer];
  CHECK(per_layer == std::vector<int>{64, 64, 64, 64});
}
