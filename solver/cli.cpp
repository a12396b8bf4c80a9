// The gsdem program: `gsdem psd`, `gsdem check SCENE`, `gsdem run SCENE`.
#include <omp.h>
#include <unistd.h>

#include <cstdlib>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>

#include "contact/contact_table.hpp"
#include "input/snapshot_reader.hpp"
#include "input/surface_file.hpp"
#include "output/checkpoint.hpp"
#include "output/progress.hpp"
#include "output/restart.hpp"
#include "output/run_directory.hpp"
#include "parallel/column_exchange.hpp"
#include "parallel/columns.hpp"
#include "parallel/communicator.hpp"
#include "scene/effects.hpp"
#include "scene/psd.hpp"
#include "scene/sand_presets.hpp"
#include "scene/scene.hpp"
#include "step/diagnostics.hpp"
#include "step/run_estimate.hpp"
#include "step/simulation.hpp"
#include "study/calibration.hpp"
#include "study/study.hpp"
#include "study/study_aggregate.hpp"
#include "study/study_runner.hpp"
#include "study/study_slurm.hpp"
#ifdef GSDEM_HAVE_CATALYST
#include "catalyst_module.hpp"
#endif

using namespace gsdem;

namespace {

void print_classes(const std::vector<ElementClass>& classes, bool csv) {
  if (csv) {
    std::printf("class,count,diameter_m,core_diameter_m,shell_m,core_stiffness_N_per_m,shell_stiffness_N_per_m,sieve_mm\n");
    for (size_t k = 0; k < classes.size(); ++k) {
      const auto& c = classes[k];
      std::printf("%zu,%d,%.6e,%.6e,%.6e,%.1f,%.1f,%.4g\n", k, c.count, c.diameter_m, c.core_diameter_m, c.shell_m,
                  c.core_stiffness_N_per_m, c.shell_stiffness_N_per_m, c.sieve_mm);
    }
    return;
  }
  std::printf("%5s %7s %12s %12s %12s %14s %14s %9s\n", "class", "count", "d_e [m]", "d_c [m]", "shell [m]",
              "k_core [N/m]", "k_shell [N/m]", "sieve[mm]");
  for (size_t k = 0; k < classes.size(); ++k) {
    const auto& c = classes[k];
    std::printf("%5zu %7d %12.3e %12.3e %12.3e %14.0f %14.0f %9.3f\n", k, c.count, c.diameter_m, c.core_diameter_m,
                c.shell_m, c.core_stiffness_N_per_m, c.shell_stiffness_N_per_m, c.sieve_mm);
  }
  std::printf("total %7d elements, solid volume %.4e m^3\n", total_count(classes), total_volume_m3(classes));
}

// The sieve analysis the elements come from, as read (the pan with the opening it was given).
void print_sieve(const std::string& from, const std::vector<SieveClass>& sieve) {
  double sum = 0;
  std::printf("sieve analysis (%s):\n%10s %9s\n", from.c_str(), "sieve[mm]", "mass [%]");
  for (const SieveClass& c : sieve) {
    std::printf("%10.3f %9.1f\n", c.sieve_mm, c.mass_percent);
    sum += c.mass_percent;
  }
  std::printf("%10s %9.1f\n", "sum", sum);
}

int cmd_psd(const std::string& sand, const std::string& sieve_file, int elements, double solid_volume,
            double mass, double density, const std::string& table, bool csv) {
  std::vector<ElementClass> classes;
  if (!sieve_file.empty()) {
    if (!sand.empty()) throw std::invalid_argument("psd: give either --sand or --sieve, not both");
    double volume = solid_volume;
    if (volume <= 0) {
      if (mass <= 0 || density <= 0)
        throw std::invalid_argument("psd --sieve: give --solid-volume M3, or --mass KG with --density KG_PER_M3");
      volume = mass / density;
    }
    if (table == "paper") throw std::invalid_argument("psd --table paper: only for the paper's sands (--sand)");
    const std::vector<SieveClass> analysis = read_sieve_csv(sieve_file);
    if (!csv) print_sieve(sieve_file, analysis);
    classes = identify_elements(analysis, elements, volume, ElementLaw{});
    for (const std::string& w : element_table_warnings(classes, analysis))
      std::fprintf(stderr, "gsdem: warning: %s\n", w.c_str());
    std::fprintf(stderr, "gsdem: a sand of your own has the paper's #650 bentonite cohesion until calibrated: in a "
                 "scene with this sieve file, gsdem calibrate SCENE finds the strength that gives its fill the void "
                 "fraction you measured (docs/calibration.md)\n");
  } else {
    const SandPreset& p = sand_preset(sand.empty() ? "650" : sand);
    const auto paper = paper_table(p.name, elements);
    if (table == "paper") {
      if (!paper) throw std::invalid_argument("psd --table paper: the paper prints no table for sand " + p.name +
                                              " with " + std::to_string(elements) + " elements");
      classes = *paper;
    } else {
      classes = identify_elements(p.sieve, elements, solid_volume > 0 ? solid_volume : p.solid_volume_m3, p.law);
      for (const std::string& w : element_table_warnings(classes, p.sieve))
        std::fprintf(stderr, "gsdem: warning: %s\n", w.c_str());
    }
    if (!csv) {
      print_sieve("Table 1, sand " + p.name, p.sieve);
      std::printf("sand %s, %d elements, %s%s\n", p.name.c_str(), elements,
                  table == "paper" ? "the paper's table" : "identified from Table 1 (paper eq. 4-6)",
                  paper && table != "paper" ? " (the paper prints this case: --table paper)" : "");
    }
  }
  print_classes(classes, csv);
  return 0;
}

std::string bound_mm(double x_m) {
  if (std::isinf(x_m)) return x_m < 0 ? "-inf" : "inf";
  char b[32];
  std::snprintf(b, sizeof b, "%.4g", x_m * 1e3);
  return b;
}

// The columns `ranks` ranks would step (parallel/columns.hpp), cut from the run's first packing.
void print_ranks(const Scene& s, const ContactTable& t, const Particles& packing, int ranks) {
  const Columns columns(packing.pos, packing.id, ranks);
  const double reach_m = ghost_reach_m(s, t);
  const std::vector<RankLoad> loads = rank_loads(columns, packing.pos, reach_m);
  std::printf("on %d ranks: columns by recursive bisection of the element counts, ghosts within %.4g mm (the largest "
              "pair reach)\n", ranks, reach_m * 1e3);
  RankLoad most{0, 0};
  double most_share = 0;
  int all_triangles = 0, most_triangles = 0;
  for (const Pattern& p : s.patterns) all_triangles += static_cast<int>(p.mesh.triangles.size());
  const double grid_reach_m = pattern_grid_reach_m(s, t);
  for (int r = 0; r < ranks; ++r) {
    const RankLoad& l = loads[r];
    const double share = l.elements ? double(l.ghosts) / l.elements : 0.0;
    most = {std::max(most.elements, l.elements), std::max(most.ghosts, l.ghosts)};
    most_share = std::max(most_share, share);
    const Column& c = columns.column(r);
    // Its share of the patterns, where they are at the start (Simulation::cut_meshes).
    const Eigen::AlignedBox2d near = pattern_share_xy_m(c.xy_m(), Eigen::Vector2d::Zero(), s.skin_m, grid_reach_m);
    int triangles = 0;
    for (const Pattern& p : s.patterns)
      for (std::size_t k = 0; k < p.mesh.triangles.size(); ++k) triangles += triangle_over(p.mesh, static_cast<int>(k), near);
    most_triangles = std::max(most_triangles, triangles);
    if (ranks <= 16) {
      std::printf("  rank %d: %d elements, %d ghosts (%.0f %%), x %s..%s mm, y %s..%s mm", r, l.elements, l.ghosts,
                  100 * share, bound_mm(c.x_lo).c_str(), bound_mm(c.x_hi).c_str(), bound_mm(c.y_lo).c_str(),
                  bound_mm(c.y_hi).c_str());
      if (all_triangles) std::printf(", %d of the patterns' %d triangles", triangles, all_triangles);
      std::printf("\n");
    }
  }
  std::printf("  at most %d elements and %d ghosts on a rank (ghosts %.0f %% of the elements at most)", most.elements,
              most.ghosts, 100 * most_share);
  if (all_triangles) std::printf(", %d of the patterns' %d triangles", most_triangles, all_triangles);
  std::printf("\n");
  if (most_share > 0.5)
    std::printf("  a bed this small gains little on %d ranks: each would step more than half its elements again as "
                "ghosts\n", ranks);
  std::printf("  (how mpirun -np %d gsdem run cuts the run)\n", ranks);
}

// The expected run (step/run_estimate.hpp): each phase's simulated time, the steps, and the wall time
// at the cost per element-step measured on the scene's first steps.
void print_estimate(const Scene& s, const TimeStepInfo& dt, const Particles& start, bool timed, int ranks) {
  const std::vector<PhaseEstimate> phases = expected_phases(s, dt, bed_top_m(start));
  double simulated_s = 0;
  std::string each;
  for (const PhaseEstimate& e : phases) {
    simulated_s += e.duration_s;
    char one[64];
    std::snprintf(one, sizeof one, "%s%s %.3g s", each.empty() ? "" : ", ", phase_name(e.type), e.duration_s);
    each += one;
  }
  const double steps = expected_steps(phases);
  std::printf("expected: %.3g s simulated (%s), %.3g steps", simulated_s, each.c_str(), steps);
  if (!timed) {
    std::printf("\n");
    return;
  }
  const StepCost cost = measure_step_cost(s, start, 0.2);
  const double wall_s = expected_wall_s(s, phases, cost, static_cast<long>(start.size()));
  std::printf(", about %s of wall time on %d thread%s%s\n", human_duration(wall_s).c_str(), cost.threads,
              cost.threads == 1 ? "" : "s", ranks > 1 ? " in one process" : "");
  char patterns[48] = "";
  if (!s.patterns.empty()) std::snprintf(patterns, sizeof patterns, ", x %.3g for its patterns", kPatternCost);
  std::printf("  (an estimate, 0.9-1.5 times the run on the examples' squeezes: %.3g ns per element-step measured on the scene's "
              "first %ld steps, x %.3g for a bed in contact%s; docs/performance.md)\n",
              cost.element_step_s * 1e9, cost.steps, kDenseOverStartCost, patterns);
}

void print_check(const Scene& s, int ranks, bool timed) {
  const ContactTable t = build_contact_table(s.classes, s.material, s.wall_material, s.effects);
  const TimeStepInfo dt = resolve_time_step(s, t);
  std::printf("scene %s (%s)\n", s.name.c_str(), s.source.c_str());
  std::printf("sand %s, %d elements, element table: %s\n", s.sand.c_str(), total_count(s.classes), s.table.c_str());
  print_classes(s.classes, false);
  for (const std::string& w : element_table_warnings(s)) std::printf("warning: %s\n", w.c_str());
  if (!s.sieve_file.empty())
    std::printf("note: a sand of your own has the paper's #650 bentonite cohesion until calibrated: gsdem calibrate "
                "%s finds the strength that gives its fill the void fraction you measured (docs/calibration.md)\n",
                s.source.c_str());
  std::string effects;
  for (const auto& e : effect_names(s.effects)) effects += (effects.empty() ? "" : ", ") + e;
  std::printf("effects: %s\n", effects.c_str());
  if (s.flask.shape == FlaskShape::kCylinder)
    std::printf("flask: cylinder, radius %.4g m, height %.4g m\n", s.flask.radius_m, s.flask.height_m);
  else
    std::printf("flask: box, %.4g x %.4g m, height %.4g m\n", s.flask.width_m, s.flask.depth_m, s.flask.height_m);
  for (const Pattern& p : s.patterns)
    std::printf("pattern %s: %zu triangles, %.4g m^3, motion %s (%s)\n", p.name.c_str(), p.mesh.triangles.size(),
                p.volume_m3, motion_name(p.motion), p.file.c_str());
  std::optional<Particles> start;  // insertion.from's packing
  if (!s.start_from.empty()) {
    // Read it now: a packing of another element table is refused by check, not after the start.
    start = read_start_packing(s);
    std::printf("starts from the packing in %s: %zu elements\n", snapshot_file(s.start_from).c_str(), start->size());
  }
  if (dt.adaptive)
    std::printf("time step: adaptive, %.4g of the contact time of the stiffest slope in reach: from %.4e s (a core in "
                "reach, shorter for fast elements; contact time %.4e s) to %.4e s (shells only); stable limit %.4e s (%.3g "
                "of the contact time); "
                "integrator %s\n",
                dt.fraction, dt.dt_s, dt.contact_time_s, dt.max_dt_s, dt.stable_limit_s,
                dt.stable_limit_s / dt.contact_time_s, scheme_name(s.scheme).c_str());
  else
    std::printf("time step: %.4e s (%s) = contact time %.4e s x %.4g; stable limit %.4e s (%.3g of it); integrator %s\n",
                dt.dt_s, s.dt_s ? "given" : "fraction of the contact time", dt.contact_time_s,
                dt.dt_s / dt.contact_time_s, dt.stable_limit_s, dt.stable_limit_s / dt.contact_time_s,
                scheme_name(s.scheme).c_str());
  std::printf("dt%s over each class pair's contact time, shell slope / core slope:", dt.adaptive ? " (shortest)" : "");
  const std::vector<PairContactTime> pairs = pair_contact_times(t);
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    const PairContactTime& c = pairs[k];
    const std::string pair = std::to_string(c.a) + "-" + (c.b < 0 ? std::string("wall") : std::to_string(c.b));
    std::printf("%s %s %.3g/%.3g", k ? "," : "", pair.c_str(), dt.dt_s / c.shell_s, dt.dt_s / c.core_s);
  }
  std::printf("\n");
  std::printf("phases:");
  for (const auto& p : s.phases) std::printf(" %s (<= %.3g s)", phase_name(p.type), p.max_time_s);
  const double max_time = phases_max_time_s(s);
  const double steps = max_time / dt.dt_s;  // adaptive: at most
  const int n = total_count(s.classes);
  const double bytes = expected_memory_bytes(s);
  std::printf("\nat most %.3g s simulated, %.3g steps, %.3g particle-steps; memory about %.1f MB (beyond the "
              "program's 55 MB; ParaView Catalyst, when a run asks for it, loads 170 MB more)\n", max_time, steps,
              steps * n, bytes / 1e6);
  const Particles packing = start ? *start : initial_packing(s);
  print_estimate(s, dt, packing, timed, ranks);
  std::printf("output: %s every %.3g s, history every %.3g s, ", s.output_dir.c_str(), s.output_every_s, s.history_every_s);
  if (s.checkpoint_every_s > 0) std::printf("checkpoints every %.3g s (gsdem run --restart)\n", s.checkpoint_every_s);
  else std::printf("checkpoints only when stopped by a signal\n");
  if (ranks > 1) print_ranks(s, t, packing, ranks);
}

// The threads meet at every step (a few tens of microseconds apart): on a machine whose cores are
// taken by other work they wait for each other's time slices, and a run can be many times slower.
void warn_if_busy(int threads) {
  double load = 0;
  const long cores = sysconf(_SC_NPROCESSORS_ONLN);
  if (threads > 1 && getloadavg(&load, 1) == 1 && load > cores - threads + 0.75)
    std::fprintf(stderr,
                 "gsdem: warning: the machine is busy (load %.1f on %ld cores); %d threads will wait for each other "
                 "at every step: --threads 1 may be faster\n",
                 load, cores, threads);
}

// What `gsdem run` is given.
struct RunOptions {
  std::string scene_path, out_dir, restart_dir;
  std::vector<std::string> overrides, catalyst_scripts;
  int threads = 0;  // 0: OpenMP's default
  bool quiet = false, overwrite = false;
  long rebalance_every_steps = 0;  // on several ranks (ColumnExchange::rebalance_every); 0: never
};

// A run on several ranks: the columns cut from the start packing (`whole`, the same on every
// rank), then each rank's column of it, or with `restart` its state at the newest checkpoint
// (output/restart.hpp); then the run directory.
Continued start_on_ranks(const Communicator& world, const Scene& scene, Particles whole, const RunOptions& o,
                         std::unique_ptr<ColumnExchange>& exchange) {
  const Columns columns(whole.pos, whole.id, world.size());
  const ContactTable table = build_contact_table(scene.classes, scene.material, scene.wall_material, scene.effects);
  exchange = std::make_unique<ColumnExchange>(world, columns, ghost_reach_m(scene, table));
  exchange->rebalance_every(o.rebalance_every_steps);
  if (!o.restart_dir.empty()) return continue_run(world, scene, exchange.get(), o.quiet);
  Continued run;
  run.sim = std::make_unique<Simulation>(scene, std::move(whole), *exchange);
  on_root_then_others(world, [&] {
    run.out = std::make_unique<RunDirectory>(scene.output_dir, *run.sim, o.quiet, o.overwrite, world);
  });
  return run;
}

// The scene a `gsdem run` runs: the file with its --set options, in the run directory -o or
// --restart names, with the --catalyst scripts; what contradicts itself is refused.
Scene scene_to_run(const std::string& scene_path, const std::vector<std::string>& overrides, const std::string& out_dir,
                   const std::vector<std::string>& catalyst_scripts, bool overwrite, const std::string& restart_dir) {
  namespace fs = std::filesystem;
  Scene scene = load_scene(scene_path, overrides);
  if (!restart_dir.empty()) {
    if (overwrite) throw std::invalid_argument("--restart continues the run in its directory; --overwrite would delete it");
    if (!out_dir.empty() && fs::weakly_canonical(out_dir) != fs::weakly_canonical(restart_dir))
      throw std::invalid_argument("-o " + out_dir + " and --restart " + restart_dir +
                                  " name different directories: a restarted run continues in its own");
    if (!fs::is_directory(restart_dir)) throw std::invalid_argument("--restart " + restart_dir + ": no such run directory");
    set_output_directory(scene, restart_dir);
  } else if (!out_dir.empty()) {
    set_output_directory(scene, out_dir);
  }
  for (const auto& c : catalyst_scripts) {  // relative to the current directory, as -o
    const std::string script = fs::absolute(c).lexically_normal().string();
    scene.catalyst_scripts.push_back(script);
    scene.resolved_yaml["output"]["catalyst"].push_back(script);
  }
#ifndef GSDEM_HAVE_CATALYST
  if (!scene.catalyst_scripts.empty())
    throw std::runtime_error("--catalyst / output.catalyst: this build of gsdem has no ParaView Catalyst "
                             "(configure with ParaView installed and -DGSDEM_WITH_CATALYST=ON)");
#endif
  if (!scene.start_from.empty()) {
    // A run must not overwrite the snapshot it starts from.
    const fs::path from = fs::weakly_canonical(scene.start_from), dir = fs::weakly_canonical(scene.output_dir);
    const auto [d, f] = std::mismatch(dir.begin(), dir.end(), from.begin(), from.end());
    if (d == dir.end())
      throw SceneError("scene '" + scene.source + "': insertion.from: " + scene.start_from +
                       " is in the output directory " + scene.output_dir + " that this run writes; use another -o");
  }
  return scene;
}

int cmd_run(const Communicator& world, const RunOptions& o) {
  namespace fs = std::filesystem;
  const std::string& restart_dir = o.restart_dir;
  const bool quiet = o.quiet;
  // From here on Ctrl-C and SIGTERM stop the run at its first step or next one, with a checkpoint,
  // instead of killing it.
  catch_stop_signals();
  if (o.threads > 0) omp_set_num_threads(o.threads);
  if (o.rebalance_every_steps > 0 && world.size() == 1)
    throw std::invalid_argument("--rebalance moves the faces between the ranks' columns: a run in one process has "
                                "none (start it with mpirun -np R)");
  Scene scene;
  std::optional<Particles> whole;  // the start packing, on every rank of several
  on_every_rank(world, [&] {
    scene = scene_to_run(o.scene_path, o.overrides, o.out_dir, o.catalyst_scripts, o.overwrite, restart_dir);
    if (world.size() > 1) whole = start_packing(scene);
  });
  Continued run;
  std::unique_ptr<ColumnExchange> exchange;  // the other ranks, on several
  if (world.size() > 1) {
    run = start_on_ranks(world, scene, std::move(*whole), o, exchange);
  } else if (restart_dir.empty()) {
    run.sim = std::make_unique<Simulation>(scene, start_packing(scene));
    run.out = std::make_unique<RunDirectory>(scene.output_dir, *run.sim, quiet, o.overwrite);
  } else {
    run = continue_run(world, scene, nullptr, quiet);
  }
  Simulation& sim = *run.sim;
  RunDirectory& out = *run.out;
  ObserverList observers;
  observers.add(out);
#ifdef GSDEM_HAVE_CATALYST
  std::unique_ptr<RunObserver> catalyst;
  if (!scene.catalyst_scripts.empty()) {
    catalyst = open_catalyst(scene.catalyst_scripts, scene.catalyst_every_steps, Piece{world.rank(), world.size()});
    observers.add(*catalyst);
  }
#endif
  const bool root = world.is_root();
  if (!quiet && root) {
    const TimeStepInfo& dt = sim.time_step();
    char step[96];
    if (dt.adaptive) std::snprintf(step, sizeof step, "dt %.3e-%.3e s (adaptive)", dt.dt_s, dt.max_dt_s);
    else std::snprintf(step, sizeof step, "dt %.3e s", dt.dt_s);
    const std::string ranks = world.size() > 1 ? std::to_string(world.size()) + " ranks x " : "";
    std::fprintf(stderr, "gsdem: %ld elements, %s, %s%d thread%s, writing %s\n", sim.element_count(), step,
                 ranks.c_str(), omp_get_max_threads(), omp_get_max_threads() == 1 ? "" : "s", scene.output_dir.c_str());
    if (world.size() == 1) warn_if_busy(omp_get_max_threads());
  }
  try {
    if (restart_dir.empty()) sim.run(observers);
    else sim.resume(observers);
  } catch (const RunStopped& stop) {  // on several ranks, agreed by all
    out.stopped(sim, stop);
    if (root) std::fprintf(stderr, "\ngsdem: %s\n", stop.what());
    return 128 + stop.signal();
  } catch (const std::exception& e) {
    // On several ranks a guard's StateError is agreed by all (step/guards.hpp); any other error is
    // this rank's alone (a file it could not write), and the others would wait for it at their next
    // exchange: said here, recorded in run.json when it is the first rank's, and the job ended.
    if (world.size() > 1 && !dynamic_cast<const StateError*>(&e)) {
      std::fprintf(stderr, "gsdem: rank %d: error: %s; the run on %d ranks is ended\n", world.rank(), e.what(),
                   world.size());
      try {
        out.failed_alone(sim, e.what());
      } catch (const std::exception&) {
      }
      world.abort(2);
    }
    // The run's own failure is the message; one in closing the outputs (a full disk) only adds to it.
    try {
      out.finish(sim, e.what());
    } catch (const std::exception& also) {
      if (root) std::fprintf(stderr, "gsdem: error: %s\n", e.what());
      throw std::runtime_error(std::string("the outputs could not be closed either: ") + also.what());
    }
    throw;
  }
  out.finish(sim);
  const auto& phases = sim.phases_done();
  const Sample last = sim.sample(phases.empty() ? PhaseType::kFill : phases.back().type);  // on every rank
  if (!root) return 0;
  double wall_s = 0;
  for (const auto& p : phases) wall_s += p.wall_s;
  std::printf("gsdem: done, %ld steps, %.3f s simulated in %s of wall time\n", sim.steps(), sim.time_s(),
              human_duration(wall_s).c_str());
  for (const auto& p : phases)
    std::printf("  %-8s %.4f - %.4f s, ended by %s (%ld steps)\n", phase_name(p.type), p.start_s, p.end_s,
                p.ended_by.c_str(), p.steps);
  std::printf("  final: plate pressure %.4g Pa, void fraction %.4f, mean coordination %.2f\n", last.plate_pressure_Pa,
              last.void_fraction, last.mean_coordination);
  std::printf("outputs in %s: run.json, history.csv, particles.pvd, walls.pvd, scene.yaml\n",
              fs::absolute(scene.output_dir).c_str());
  return 0;
}

// gsdem study [plan|collect|task] STUDY.yaml [K]: run what is left and collect; print the runs'
// commands (or write them as a Slurm job array); collect what has finished; run the study's run K
// alone (a Slurm array task).
int cmd_study(const std::vector<std::string>& args, const std::string& out_dir, int jobs, bool slurm) {
  const std::string& verb = args[0];
  const bool plan = verb == "plan", collect = verb == "collect", task = verb == "task";
  const std::size_t expected = task ? 3 : plan || collect ? 2 : 1;
  if (args.size() != expected || (slurm && !plan))
    throw std::invalid_argument("usage: gsdem study [plan [--slurm]|collect] STUDY.yaml [-o DIR] [--jobs N], or gsdem "
                                "study task STUDY.yaml K [-o DIR]");
  const Study study = load_study(task ? args[1] : args.back(), out_dir);
  namespace fs = std::filesystem;
  const std::string self = fs::read_symlink("/proc/self/exe").string();
  if (plan && slurm) {
    const std::string path = write_slurm_script(study, self);
    std::printf("wrote %s: a Slurm job array of %zu tasks, one per run (%d core%s each)\n", path.c_str(),
                study.runs.size(), study.cores_per_run(), study.cores_per_run() > 1 ? "s" : "");
    std::printf("submit it with: sbatch %s\nthen aggregate: gsdem study collect %s -o %s\n", shell_line({path}).c_str(),
                shell_line({study.source}).c_str(), shell_line({study.directory}).c_str());
    return 0;
  }
  if (plan) {
    // One line per run, for a batch scheduler; "gsdem" as installed or built (this program).
    for (const StudyRun& r : study.runs)
      std::printf("%s\n", shell_line(run_command(r, study.threads_per_run, self, false, study.ranks_per_run)).c_str());
    return 0;
  }
  if (task) {
    std::size_t used = 0;
    long k = -1;
    try {
      k = std::stol(args[2], &used);
    } catch (const std::exception&) {
    }
    if (used != args[2].size() || k < 0 || k >= static_cast<long>(study.runs.size()))
      throw std::invalid_argument("study " + study.name + ": no run '" + args[2] + "': its runs are 0 to " +
                                  std::to_string(study.runs.size() - 1));
    Study one = study;
    one.runs = {study.runs[k]};
    const StudyOutcome outcome = run_study(one, 1, self, std::cout);
    return outcome.failed.empty() ? 0 : 1;
  }
  StudyOutcome outcome;
  if (!collect) {
    const long cores = sysconf(_SC_NPROCESSORS_ONLN);
    if (jobs <= 0) jobs = std::max<long>(1, cores / study.cores_per_run());
    outcome = run_study(study, jobs, self, std::cout);
  }
  const std::vector<RunResult> runs = collect_study(study);
  int finished = 0;
  for (const RunResult& r : runs) finished += r.status == "finished";
  std::printf("%d of %zu runs finished; aggregates in %s: runs.csv, groups.csv, study.json\n", finished, runs.size(),
              fs::absolute(study.directory).c_str());
  return outcome.failed.empty() ? 0 : 1;
}

// gsdem calibrate SCENE: the cohesion strength that gives the scene's fill the target void fraction.
int cmd_calibrate(const std::string& scene_path, const std::vector<std::string>& overrides,
                  const CalibrationTarget& target, std::string out_dir, int jobs, const std::string& write_path) {
  namespace fs = std::filesystem;
  if (!write_path.empty())  // refused now, not after the runs
    if (const std::string problem = file_target_problem(write_path); !problem.empty())
      throw std::invalid_argument("--write " + problem);
  if (out_dir.empty()) out_dir = (fs::path("out") / "calibrate" / load_scene(scene_path, overrides).name).string();
  if (jobs <= 0) jobs = std::max<long>(1, sysconf(_SC_NPROCESSORS_ONLN));
  const std::string self = fs::read_symlink("/proc/self/exe").string();
  const Calibration c = calibrate_cohesion(scene_path, overrides, target, out_dir, jobs, self, std::cout);
  std::printf("%s: %s: %.4g gives a fill void fraction of %.4f +- %.4f over %s "
              "(target %.3f, residual %+.4f); every strength tried: %s\n",
              c.converged ? "calibrated" : "NOT within the tolerance",
              c.strength_key.c_str(), c.best.strength, c.best.mean,
              c.best.sd, seeds_text(c.best.seeds).c_str(), target.fill_void, c.best.mean - target.fill_void,
              (fs::absolute(out_dir) / "calibration.json").c_str());
  if (!write_path.empty()) {
    write_calibrated_scene(scene_path, overrides, c, target, write_path);
    std::printf("the calibrated scene: %s\n", write_path.c_str());
  }
  return c.converged ? 0 : 1;
}

}  // namespace

// A positive number, said so (CLI's own check prints its range up to the largest double).
const CLI::Validator kPositive(
    [](std::string& text) {
      char* end = nullptr;
      const double v = std::strtod(text.c_str(), &end);
      return end != text.c_str() && *end == 0 && v > 0 && std::isfinite(v) ? std::string()
                                                                           : "must be a positive number, got " + text;
    },
    "POSITIVE");
// A count of threads or runs at once.
const CLI::Range kCount(1, 100000);

// Started by mpirun on several ranks, what is not `run` or `check` is refused on every rank (the
// first one says why), before anything is read or written.
int refused_on_several_ranks(const Communicator& world) {
  if (world.is_root())
    std::fprintf(stderr,
                 "gsdem: error: started on %d ranks: only gsdem run (a run cut into %d columns) and gsdem check step "
                 "or look at a scene on several ranks; the others run in one process (mpirun -np 1, or no mpirun). A "
                 "study's runs on a cluster: gsdem study plan STUDY --slurm\n",
                 world.size(), world.size());
  return 2;
}

int main(int argc, char** argv) {
  const MpiSession mpi(argc, argv);  // only when started by mpirun
  const Communicator world = Communicator::world();
  use_surface_file_reader();  // the scenes' patterns read with VTK's readers
  CLI::App app{"gsdem: DEM simulation of green-sand squeeze molding (Hard-Core/Soft-Shell elements)"};
  app.require_subcommand(0, 1);
  app.set_version_flag("--version", std::string("gsdem ") + GSDEM_VERSION + (built_with_mpi() ? " (with MPI)" : ""));

  auto* psd = app.add_subcommand("psd", "element classes from a sieve analysis (paper eq. 4-6, Tables 1-8)");
  std::string sand, sieve, table = "identified";
  int elements = 942;
  double solid_volume = 0, mass = 0, density = 0;
  bool csv = false;
  psd->add_option("--sand", sand, "a sand of Table 1: silica, M650, M950, 650, 950 (default 650)");
  psd->add_option("--sieve", sieve, "a sieve analysis CSV with columns sieve_mm, mass_percent")->check(CLI::ExistingFile);
  psd->add_option("--elements", elements, "total number of elements")->check(CLI::Range(1, 1000000000));
  psd->add_option("--solid-volume", solid_volume, "solid volume of the sample to conserve (m^3)")->check(kPositive);
  psd->add_option("--mass", mass, "sample mass (kg), with --density")->check(kPositive);
  psd->add_option("--density", density, "particle density (kg/m^3), with --mass")->check(kPositive);
  psd->add_option("--table", table, "identified (by eq. 4-6) or paper (the paper's own table)")
      ->check(CLI::IsMember({"identified", "paper"}));
  psd->add_flag("--csv", csv, "CSV with a header row");

  auto* check = app.add_subcommand("check", "validate a scene and print what the run will be");
  std::string scene_path;
  std::vector<std::string> overrides;
  check->add_option("scene", scene_path, "scene file (YAML)")->required();
  check->add_option("--set", overrides, "override a scene key: key=value (dotted keys, e.g. material.friction=0.3)");
  int check_ranks = 1;
  check->add_option("--ranks", check_ranks, "also say what each of R ranks (MPI) would hold: its column, elements, ghosts and share of the patterns' triangles")
      ->check(CLI::Range(1, 100000));
  int check_threads = 0;
  check->add_option("--threads", check_threads, "OpenMP threads the wall time is estimated for (default: as gsdem run)")
      ->check(kCount);
  bool check_untimed = false;
  check->add_flag("--no-timing", check_untimed, "leave out the wall-time estimate (it steps the scene for 0.2 s)");

  auto* run = app.add_subcommand("run", "run a scene");
  RunOptions run_options;
  RunOptions& o = run_options;
  run->add_option("scene", o.scene_path, "scene file (YAML)")->required();
  run->add_option("-o,--output", o.out_dir, "run directory (default: the scene's output.directory)");
  run->add_option("--threads", o.threads, "OpenMP threads (default: OMP_NUM_THREADS or all cores)")->check(kCount);
  run->add_option("--set", o.overrides, "override a scene key: key=value (dotted keys, e.g. seed=3)");
  run->add_flag("-q,--quiet", o.quiet, "no progress line");
  run->add_flag("--overwrite", o.overwrite, "replace an earlier run in the run directory (its files are deleted first)");
  run->add_option("--restart", o.restart_dir,
                  "continue the run in DIR from its newest checkpoint (the same scene and --set options; bit for bit "
                  "with the same --threads and ranks)");
  run->add_option("--catalyst", o.catalyst_scripts, "run a ParaView Catalyst (V2) script in situ (repeatable)")
      ->check(CLI::ExistingFile);
  run->add_option("--rebalance", o.rebalance_every_steps,
                  "on several ranks (mpirun): every N steps, move the columns' faces when the slowest rank steps more "
                  "than 10 % slower than the mean (then the run no longer repeats itself bit for bit); default: never")
      ->check(CLI::Range(1L, 1000000000L));
  std::string out_dir;

  auto* study = app.add_subcommand("study", "run a study (scenes x sweeps x seeds) and aggregate it: gsdem study "
                                            "STUDY.yaml; gsdem study plan STUDY.yaml prints one gsdem run per run (--slurm: "
                                            "writes a Slurm job array); gsdem study collect STUDY.yaml aggregates what "
                                            "has finished; gsdem study task STUDY.yaml K runs run K alone");
  std::vector<std::string> study_args;
  int jobs = 0;
  study->add_option("args", study_args, "[plan|collect] STUDY.yaml, or task STUDY.yaml K")->required()->expected(1, 3);
  bool study_slurm = false;
  study->add_flag("--slurm", study_slurm,
                  "with plan: write the study's directory/slurm.sh, a Slurm job array of one task per run");
  study->add_option("-o,--output", out_dir, "the study's directory (default: its output.directory)");
  study->add_option("--jobs", jobs, "runs at once (default: cores / (threads_per_run x ranks_per_run))")->check(kCount);

  auto* calibrate = app.add_subcommand(
      "calibrate", "find the cohesion strength that gives a scene's fill a target void fraction (runs of the fill "
                   "alone, several seeds each): gsdem calibrate SCENE [--target-fill-void 0.60] [--write FILE]");
  CalibrationTarget target;
  std::string write_path;
  calibrate->add_option("scene", scene_path, "scene file (YAML); its first phase must be a fill")->required();
  calibrate->add_option("--set", overrides, "override a scene key: key=value");
  calibrate->add_option("--target-fill-void", target.fill_void, "the fill's void fraction to reach (default 0.60)")
      ->check(CLI::Range(0.01, 0.99));
  calibrate->add_option("--tolerance", target.tolerance, "on the mean over the seeds (default 0.005)")
      ->check(kPositive);
  calibrate->add_option("--seeds", target.seeds, "seeds 1..N per strength (default 3)")->check(CLI::Range(1, 100));
  calibrate->add_option("--max-tries", target.max_evaluations, "strengths tried at most (default 10)")
      ->check(CLI::Range(2, 100));
  calibrate->add_option("-o,--output", out_dir, "where the fill runs go (default out/calibrate/NAME)");
  calibrate->add_option("--jobs", jobs, "runs at once (default: cores)")->check(kCount);
  calibrate->add_option("--write", write_path, "write the scene with the calibrated strength to this file");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help and --version are 0; a bad option or value is bad input, 2 as for a bad scene.
    return app.exit(e) == 0 ? 0 : 2;
  }
  if (world.size() > 1 && !*run) {
    if (!*check) return refused_on_several_ranks(world);
    if (!world.is_root()) return 0;  // the first rank says what the ranks would hold
    check_ranks = check->count("--ranks") ? check_ranks : world.size();
  }
  try {
    if (*psd) return cmd_psd(sand, sieve, elements, solid_volume, mass, density, table, csv);
    if (*check) {
      if (check_threads > 0) omp_set_num_threads(check_threads);
      print_check(load_scene(scene_path, overrides), check_ranks, !check_untimed);
      return 0;
    }
    if (*run) return cmd_run(world, run_options);
    if (*study) return cmd_study(study_args, out_dir, jobs, study_slurm);
    if (*calibrate) return cmd_calibrate(scene_path, overrides, target, out_dir, jobs, write_path);
    std::printf("%s", app.help().c_str());  // gsdem alone: what it can do
    return 0;
  } catch (const std::exception& e) {
    // On several ranks every rank stops with the error it agreed on (on_every_rank), said once.
    if (world.is_root()) std::fprintf(stderr, "gsdem: error: %s\n", e.what());
    return 2;
  }
  return 1;
}
