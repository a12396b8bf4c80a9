#include "output/run_directory.hpp"

#include <fcntl.h>
#include <omp.h>
#include <sys/file.h>
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "contact/contact_table.hpp"
#include "scene/effects.hpp"
#include "step/diagnostics.hpp"

#ifndef GSDEM_VERSION
#define GSDEM_VERSION "unknown"
#endif

namespace gsdem {

namespace fs = std::filesystem;

nlohmann::json yaml_to_json(const YAML::Node& node) {
  if (node.IsMap()) {
    nlohmann::json j = nlohmann::json::object();
    for (const auto& kv : node) j[kv.first.as<std::string>()] = yaml_to_json(kv.second);
    return j;
  }
  if (node.IsSequence()) {
    nlohmann::json j = nlohmann::json::array();
    for (const auto& v : node) j.push_back(yaml_to_json(v));
    return j;
  }
  if (!node.IsScalar()) return nullptr;
  const std::string& s = node.Scalar();
  if (s == "true") return true;
  if (s == "false") return false;
  try {
    size_t used = 0;
    const double v = std::stod(s, &used);
    if (used == s.size()) {
      if (s.find_first_of(".eE") == std::string::npos) return static_cast<long long>(v);
      return v;
    }
  } catch (...) {
  }
  return s;
}

nlohmann::json element_table_json(const std::vector<ElementClass>& classes) {
  nlohmann::json t = nlohmann::json::array();
  for (size_t k = 0; k < classes.size(); ++k) {
    const auto& c = classes[k];
    t.push_back({{"class", k},
                 {"count", c.count},
                 {"diameter_m", c.diameter_m},
                 {"core_diameter_m", c.core_diameter_m},
                 {"shell_m", c.shell_m},
                 {"core_stiffness_N_per_m", c.core_stiffness_N_per_m},
                 {"shell_stiffness_N_per_m", c.shell_stiffness_N_per_m},
                 {"sieve_mm", c.sieve_mm}});
  }
  return t;
}

namespace {
// What the last run.json needs on a full disk: it is written through a new file (about 20 KB).
constexpr std::size_t kReserveBytes = 256 * 1024;
fs::path reserve_path(const std::string& dir) { return fs::path(dir) / ".gsdem.reserve"; }

// What a run leaves in its directory (besides .gsdem.lock): one of these makes it a run's.
bool is_run_file(const fs::path& name) {
  static const char* const kRunFiles[] = {"run.json", "scene.yaml", "history.csv", "particles.pvd", "walls.pvd",
                                          ".gsdem.reserve", "checkpoints"};
  return std::find(std::begin(kRunFiles), std::end(kRunFiles), name.string()) != std::end(kRunFiles);
}

// A run writes into an empty directory, or with `overwrite` into an earlier run's, which the
// constructor clears (once it holds the lock). Anything else is refused before a file is touched.
std::string checked_run_directory(const std::string& dir, bool overwrite) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) {
    if (fs::exists(dir, ec)) throw std::runtime_error("output directory " + dir + " is a file, not a directory");
    return dir;
  }
  // A run still going there says so (with its pid), not that the directory holds an earlier run.
  if (fs::exists(fs::path(dir) / ".gsdem.lock", ec)) DirectoryLock{dir, false};
  std::vector<std::string> names;  // a run's file first, the one the message names
  bool a_run = false;
  for (const auto& e : fs::directory_iterator(dir)) {
    const fs::path name = e.path().filename();
    if (name == ".gsdem.lock") continue;
    names.push_back(name.string());
    if (is_run_file(name) && !a_run) std::swap(names.front(), names.back());
    a_run = a_run || is_run_file(name);
  }
  if (names.empty()) return dir;
  const std::string listed =
      names[0] + (names.size() > 1 ? " and " + std::to_string(names.size() - 1) + " more" : std::string());
  if (!a_run)
    throw std::runtime_error("output directory " + dir + " is not empty and holds no gsdem run (" + listed +
                             "): give the run a new or empty directory with -o");
  if (!overwrite)
    throw std::runtime_error("output directory " + dir + " holds an earlier run (" + listed +
                             "): run with --overwrite to replace it, or give another -o");
  return dir;
}

void clear_run_directory(const std::string& dir) {
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().filename() != ".gsdem.lock") fs::remove_all(e.path());
}
}  // namespace

DirectoryLock::DirectoryLock(const std::string& dir, bool clear) {
  fs::create_directories(dir);
  const std::string path = (fs::path(dir) / ".gsdem.lock").string();
  fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0) throw std::runtime_error("cannot open " + path + ": " + std::strerror(errno));
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    char pid[32] = {};
    const ssize_t n = ::pread(fd_, pid, sizeof pid - 1, 0);
    ::close(fd_);
    throw std::runtime_error("run directory " + dir + " is in use by another gsdem run" +
                             (n > 0 ? " (pid " + std::string(pid, static_cast<std::size_t>(n)) + ")" : std::string()) +
                             "; give this run another -o");
  }
  const std::string me = std::to_string(::getpid());
  if (::ftruncate(fd_, 0) != 0 || ::pwrite(fd_, me.data(), me.size(), 0) < 0) {
    // The pid is only for the message above; the lock holds without it.
  }
  if (clear) clear_run_directory(dir);
}

nlohmann::json read_run_json(const std::string& dir) {
  std::ifstream in(fs::path(dir) / "run.json");
  if (!in) return {};
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception&) {
    return {};
  }
}

DirectoryLock::~DirectoryLock() {
  if (fd_ >= 0) ::close(fd_);
}

namespace {
double cpu_time_s() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);  // every thread's, since the process started
  return usage.ru_utime.tv_sec + usage.ru_stime.tv_sec + 1e-6 * (usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
}
}  // namespace

RunDirectory::RunDirectory(const std::string& dir, const Simulation& sim, bool quiet, bool overwrite,
                           const Communicator& ranks)
    : ranks_(ranks),
      dir_(ranks.is_root() ? checked_run_directory(dir, overwrite) : dir),
      progress_(quiet || !ranks.is_root()),
      scene_checksum_(scene_checksum(sim.scene())) {
  record_.next_checkpoint_s = sim.scene().checkpoint_every_s;
  const Scene& s = sim.scene();
  if (!ranks.is_root()) {
    if (s.write_particles) particles_ = std::make_unique<PvdSeries>(dir_, "particles", s.snapshot_compression, piece());
    return;
  }
  lock_ = std::make_unique<DirectoryLock>(dir, overwrite);
  history_ = std::make_unique<HistoryCsv>((fs::path(dir) / "history.csv").string());
  try {
    write_file_atomically(reserve_path(dir_).string(), std::string(kReserveBytes, '\0'));
  } catch (const std::exception& e) {
    // A disk with less room than the reserve: run.json, which is smaller, says so if it fits.
    const std::string error = "cannot start a run in " + dir_ + ": the disk has less room than the " +
                              std::to_string(kReserveBytes / 1024) + " KB a run keeps for its last run.json (" +
                              e.what() + ")";
    try {
      write_run_json(sim, "failed", {{"error", error}});
    } catch (const std::exception&) {
    }
    throw std::runtime_error(error);
  }
  YAML::Emitter e;
  e << s.resolved_yaml;
  write_file_atomically((fs::path(dir_) / "scene.yaml").string(), std::string("# resolved scene, defaults included\n") + e.c_str() + "\n");
  if (s.write_particles) particles_ = std::make_unique<PvdSeries>(dir_, "particles", s.snapshot_compression, piece());
  if (s.write_walls) walls_ = std::make_unique<PvdSeries>(dir_, "walls", s.snapshot_compression);
  write_run_json(sim, "running");
}

RunDirectory::RunDirectory(const std::string& dir, const Simulation& sim, bool quiet, const Checkpoint& from,
                           StateReader& saved, const Communicator& ranks)
    : ranks_(ranks), dir_(dir), progress_(quiet || !ranks.is_root()), scene_checksum_(scene_checksum(sim.scene())) {
  std::uint64_t history_bytes = 0;
  std::uint32_t history_crc = 0;
  PvdSeries::Entries particles, walls;
  saved(history_bytes, history_crc, particles, walls, record_);
  if (!saved.at_end()) throw CheckpointError("checkpoint " + from.path + " holds more than a state of this scene");
  const Scene& s = sim.scene();
  newest_checkpoint_ = fs::relative(from.path, dir_).string();
  if (!ranks.is_root()) {  // the first rank cuts the files back; this one goes on writing its pieces
    if (s.write_particles)
      particles_ = std::make_unique<PvdSeries>(dir_, "particles", s.snapshot_compression, particles, piece(), from.ranks);
    last_snapshot_s_ = particles_ ? particles_->last_time_s() : -1.0;
    return;
  }
  lock_ = std::make_unique<DirectoryLock>(dir);
  write_file_atomically(reserve_path(dir_).string(), std::string(kReserveBytes, '\0'));
  try {
    history_ = std::make_unique<HistoryCsv>((fs::path(dir_) / "history.csv").string(), history_bytes, history_crc);
  } catch (const ForeignHistory& e) {
    throw ForeignHistory("checkpoint " + from.path + " is not of this run's outputs: " + e.what());
  }
  if (s.write_particles)
    particles_ = std::make_unique<PvdSeries>(dir_, "particles", s.snapshot_compression, particles, piece(), from.ranks);
  if (s.write_walls) walls_ = std::make_unique<PvdSeries>(dir_, "walls", s.snapshot_compression, walls);
  last_snapshot_s_ = std::max(particles_ ? particles_->last_time_s() : -1.0, walls_ ? walls_->last_time_s() : -1.0);
  nlohmann::json restarts = nlohmann::json::parse(record_.restarts);
  restarts.push_back({{"checkpoint", newest_checkpoint_},
                      {"time_s", from.header.time_s},
                      {"step", from.header.step},
                      {"threads", omp_get_max_threads()},
                      {"threads_before", from.header.threads},
                      {"ranks", ranks.size()},
                      {"ranks_before", from.ranks}});
  record_.restarts = restarts.dump();
  write_run_json(sim, "running");
}

void RunDirectory::save_state(StateWriter& out) const {
  out(history_ ? history_->bytes() : 0, history_ ? history_->crc() : 0,
      particles_ ? particles_->entries() : PvdSeries::Entries{},
      walls_ ? walls_->entries() : PvdSeries::Entries{});
  Record now = record_;  // with this process's time added to the earlier ones'
  now.earlier_wall_s += progress_.elapsed_s();
  now.earlier_cpu_s += cpu_time_s();
  out(now);
}

std::string RunDirectory::checkpoint(const Simulation& sim) {
  // What the checkpoint refers to is on disk before it is.
  if (history_) sync_file(history_->path());
  if (particles_) particles_->sync_new();
  if (walls_) walls_->sync_new();
  StateWriter state;
  sim.save_state(state);
  save_state(state);
  CheckpointHeader h;
  h.threads = static_cast<std::uint32_t>(omp_get_max_threads());
  h.elements = sim.owned();  // this rank's, on several
  h.scene_checksum = scene_checksum_;
  h.step = sim.steps();
  h.time_s = sim.time_s();
  const std::string path = write_checkpoint(dir_, h, state.bytes(), piece());
  newest_checkpoint_ = fs::relative(path, dir_).string();
  return path;
}

void RunDirectory::on_resumable(const Simulation& sim) {
  int signal = stop_signal();
  // On several ranks a signal may reach them at different steps (or one alone): they agree.
  if (ranks_.size() > 1) signal = sim.steps() % kSignalPollSteps ? 0 : static_cast<int>(ranks_.max(signal));
  if (signal) {
    char what[160];
    std::snprintf(what, sizeof what, "stopped by %s at %.6g s simulated (step %ld)",
                  signal == SIGINT ? "SIGINT" : signal == SIGTERM ? "SIGTERM" : "a signal", sim.time_s(), sim.steps());
    const std::string path = checkpoint(sim);
    const bool several = ranks_.size() > 1;
    const std::string again = several ? "mpirun -np " + std::to_string(ranks_.size()) + " gsdem run " : "gsdem run ";
    throw RunStopped(signal, what + ("; the checkpoint " + path) +
                                 (several ? " and the other ranks' continue it: " : " continues it: ") + again +
                                 sim.scene().source + " --restart " + dir_ + " (with the same --set options)");
  }
  const double every = sim.scene().checkpoint_every_s;
  if (every > 0 && sim.time_s() >= record_.next_checkpoint_s) {
    // The next multiple of `every` after now (adding `every` until past now would not end when it
    // is below the clock's resolution).
    record_.next_checkpoint_s = (std::floor(sim.time_s() / every) + 1) * every;
    checkpoint(sim);
  }
}

void RunDirectory::on_sample(const Simulation& sim, const Sample& s) {
  record_.last = s;
  if (!ranks_.is_root()) return;
  history_->write(s);
  print_new_warnings(sim);
  progress_.update(sim, s);
}

void RunDirectory::on_snapshot(const Simulation& sim, const Sample& s) {
  if (particles_) particles_->write(particles_polydata(sim, s), s.time_s);
  if (sim.scene().write_walls) {
    // Made on every rank (the loads are the ranks' sum), written by the first.
    const vtkSmartPointer<vtkPolyData> walls = walls_polydata(sim, s);
    if (walls_) walls_->write(walls, s.time_s);
  }
  last_snapshot_s_ = s.time_s;
}

void RunDirectory::on_phase_end(const Simulation& sim, const Sample& s) {
  record_.last = s;
  if (s.phase == PhaseType::kFill) {
    record_.void_after_fill = s.void_fraction;
    // Beside the height the plate meets (the highest top), the mean of the free surface as a
    // point probe reads it (docs/physics.md: why the void fraction does not use it). On several
    // ranks, the whole bed's: the probes' heights and the solid volume over the ranks.
    const Particles& p = sim.particles();
    const double spacing = ranks_.min(surface_probe_spacing_m(p));
    record_.fill_mean_surface_m = bed_surface_m(p, sim.scene().flask, spacing, sim.rank_exchange());
    const double solid = ranks_.sum(solid_volume_m3(p, sim.owned()));
    record_.void_by_mean_surface = void_fraction(solid, sim.scene().flask, record_.fill_mean_surface_m,
                                                sim.pattern_volume_m3());
  }
  // Every phase's end state is on disk (the settled fill, the packing at the target pressure):
  // later runs start from it (insertion.from), the plugin's layers refer to it.
  snapshot_unless_written(sim, s);
}

void RunDirectory::snapshot_unless_written(const Simulation& sim, const Sample& s) {
  const Scene& scene = sim.scene();
  if ((scene.write_particles || scene.write_walls) && last_snapshot_s_ < s.time_s) on_snapshot(sim, s);
}

nlohmann::json RunDirectory::summary(const Simulation& sim, const std::string& status) const {
  const Scene& s = sim.scene();
  const double wall = record_.earlier_wall_s + progress_.elapsed_s();
  nlohmann::json j;
  j["version"] = GSDEM_VERSION;
  j["status"] = status;
  j["scene_file"] = s.source;
  j["scene"] = yaml_to_json(s.resolved_yaml);
  j["effects"] = effect_names(s.effects);
  j["elements"] = element_table_json(s.classes);
  j["element_count"] = sim.element_count();
  j["flask"] = {{"shape", flask_shape_name(s.flask.shape)}, {"height_m", s.flask.height_m}};
  if (s.flask.shape == FlaskShape::kCylinder) {
    j["flask"]["radius_m"] = s.flask.radius_m;
  } else {
    j["flask"]["width_m"] = s.flask.width_m;
    j["flask"]["depth_m"] = s.flask.depth_m;
  }
  for (const Pattern& p : s.patterns)
    j["patterns"].push_back({{"name", p.name}, {"file", p.file}, {"triangles", p.mesh.triangles.size()},
                             {"volume_m3", p.volume_m3}, {"motion", motion_name(p.motion)}});
  j["dt_s"] = sim.time_step().dt_s;
  j["contact_time_s"] = sim.time_step().contact_time_s;
  j["critical_dt_s"] = sim.time_step().critical_s;
  j["stable_dt_s"] = sim.time_step().stable_limit_s;
  // Adaptive (step/time_step.hpp): dt_s is the shortest step, max_dt_s the longest, mean_dt_s what
  // the run took on average (each phase's is in its row below).
  j["adaptive_time_step"] = sim.time_step().adaptive;
  j["max_dt_s"] = sim.time_step().max_dt_s;
  j["mean_dt_s"] = sim.steps() ? sim.time_s() / sim.steps() : sim.time_step().dt_s;
  // dt against each class pair's own contact times: how finely each kind of contact is resolved.
  nlohmann::json pairs = nlohmann::json::array();
  for (const PairContactTime& c : pair_contact_times(sim.contact_table()))
    pairs.push_back({{"classes", c.b < 0 ? nlohmann::json{c.a, "wall"} : nlohmann::json{c.a, c.b}},
                     {"shell_contact_time_s", c.shell_s},
                     {"core_contact_time_s", c.core_s},
                     {"dt_over_shell_contact_time", sim.time_step().dt_s / c.shell_s},
                     {"dt_over_core_contact_time", sim.time_step().dt_s / c.core_s}});
  j["pair_contact_times"] = pairs;
  j["integrator"] = scheme_name(s.scheme);
  j["threads"] = omp_get_max_threads();  // per rank, on several
  if (ranks_.size() > 1) j["ranks"] = ranks_json_.is_null() ? nlohmann::json{{"count", ranks_.size()}} : ranks_json_;
  j["steps"] = sim.steps();
  j["guards_wall_s"] = sim.guards_wall_s();
  j["simulated_time_s"] = sim.time_s();
  j["wall_time_s"] = wall;
  // Of every process of the run (a restarted run's earlier ones up to the checkpoints continued).
  j["cpu_time_s"] = record_.earlier_cpu_s + cpu_time_s();
  j["particle_steps_per_s"] = wall > 0 ? sim.element_count() * static_cast<double>(sim.steps()) / wall : 0.0;
  j["neighbour_list_builds"] = sim.neighbours().builds();
  // List entries per particle (a half list: each pair once), against the contacts: the share of
  // the force loop spent on pairs within the skin that do not touch.
  j["neighbour_pairs_per_particle"] = sim.owned() ? double(sim.neighbours().size()) / sim.owned() : 0.0;
  nlohmann::json phases = nlohmann::json::array();
  for (const auto& p : sim.phases_done()) {
    nlohmann::json row = {{"type", phase_name(p.type)},
                          {"start_s", p.start_s},
                          {"end_s", p.end_s},
                          {"ended_by", p.ended_by},
                          {"steps", p.steps},
                          {"mean_dt_s", p.steps ? (p.end_s - p.start_s) / p.steps : 0.0},
                          {"wall_s", p.wall_s},
                          {"particle_steps_per_s", p.wall_s > 0 ? sim.element_count() * static_cast<double>(p.steps) / p.wall_s : 0.0}};
    if (p.type == PhaseType::kRam) {
      // The foundry's compactability: the share of the loose height the drops took away.
      const PhaseRecord& r = p.record;
      row["bed_height_before_m"] = r.bed_height_before_m;
      row["drop_heights_m"] = r.drop_heights_m;
      if (!r.drop_heights_m.empty() && r.bed_height_before_m > 0)
        row["compactability"] = 1 - r.drop_heights_m.back() / r.bed_height_before_m;
    }
    phases.push_back(row);
  }
  j["phases"] = phases;
  j["target_pressure_reached"] = sim.target_reached();
  j["final"] = {{"time_s", record_.last.time_s}, {"phase", phase_name(record_.last.phase)}};
  for (const auto& [name, value] : sample_quantities(record_.last)) j["final"][name] = value;
  if (!sim.warnings().empty()) j["warnings"] = sim.warnings();
  if (record_.void_after_fill >= 0) {
    j["void_fraction_after_fill"] = record_.void_after_fill;
    j["fill_mean_surface_m"] = record_.fill_mean_surface_m;
    j["void_fraction_after_fill_by_mean_surface"] = record_.void_by_mean_surface;
  }
  nlohmann::json outputs = {{"history", "history.csv"}, {"scene", "scene.yaml"}};
  if (particles_) outputs["particles"] = "particles.pvd";
  if (walls_) outputs["walls"] = "walls.pvd";
  j["outputs"] = outputs;
  j["checkpoint_every_s"] = s.checkpoint_every_s;
  if (!newest_checkpoint_.empty()) j["checkpoint"] = newest_checkpoint_;
  const nlohmann::json restarts = nlohmann::json::parse(record_.restarts);
  if (!restarts.empty()) j["restarts"] = restarts;
  return j;
}

void RunDirectory::print_new_warnings(const Simulation& sim) {
  for (; record_.warnings_printed < sim.warnings().size(); ++record_.warnings_printed)
    std::fprintf(stderr, "\ngsdem: warning: %s\n", sim.warnings()[record_.warnings_printed].c_str());
}

void RunDirectory::gather_ranks(const Simulation& sim) {
  const int own = sim.owned();
  const RankExchange* x = sim.rank_exchange();
  constexpr std::size_t kEach = 5;
  const std::vector<double> each =
      ranks_.gather_all({double(own), double(sim.particles().size() - own), x ? x->communication_s() : 0.0,
                         x ? x->bytes_sent() : 0.0, double(sim.mesh_triangles_held())});
  nlohmann::json elements = nlohmann::json::array(), ghosts = nlohmann::json::array(),
                 communication = nlohmann::json::array(), bytes = nlohmann::json::array(),
                 triangles = nlohmann::json::array();
  double most = 0, slowest = 0, stepping = 0;
  const double wall = progress_.elapsed_s(), steps = std::max(1L, sim.steps());
  for (std::size_t r = 0; r < each.size(); r += kEach) {
    elements.push_back(static_cast<long>(each[r]));
    ghosts.push_back(static_cast<long>(each[r + 1]));
    communication.push_back(wall > 0 ? each[r + 2] / wall : 0.0);
    bytes.push_back(each[r + 3] / steps);
    triangles.push_back(static_cast<long>(each[r + 4]));
    most = std::max(most, each[r]);
    // A rank's own stepping: its time less its time in the exchanges (waiting for the others).
    slowest = std::max(slowest, wall - each[r + 2]);
    stepping += (wall - each[r + 2]) / ranks_.size();
  }
  // The step waits for the rank with the most elements: the balance is its share over the mean.
  const double mean = double(sim.element_count()) / ranks_.size();
  nlohmann::json rebalances = nlohmann::json::array();
  for (const Rebalance& b : x ? x->rebalances() : std::vector<Rebalance>{})
    rebalances.push_back({{"step", b.step}, {"time_s", b.time_s}, {"slowest_over_mean", b.slowest_over_mean}});
  ranks_json_ = {{"count", ranks_.size()}, {"threads_per_rank", omp_get_max_threads()}, {"elements", elements},
                 {"ghosts", ghosts}, {"most_elements_over_mean", mean > 0 ? most / mean : 0.0},
                 {"slowest_stepping_over_mean", stepping > 0 ? slowest / stepping : 0.0},
                 {"communication_share", communication}, {"bytes_sent_per_step", bytes},
                 {"rebalances", rebalances}};
  if (!sim.meshes().empty()) ranks_json_["pattern_triangles"] = triangles;  // each rank's share of them
}

void RunDirectory::finish(const Simulation& sim, const std::string& error) {
  if (ranks_.size() > 1) gather_ranks(sim);
  progress_.finish(sim);
  if (ranks_.is_root()) print_new_warnings(sim);
  if (!error.empty()) {
    // A last snapshot of the state the run stopped in, so that it opens in ParaView beside the
    // message; when that cannot be written either (a full disk), the message is what counts.
    try {
      snapshot_unless_written(sim, sim.sample(record_.last.phase));
    } catch (const std::exception&) {
    }
  } else if (sim.scene().checkpoint_every_s > 0) {
    try {
      checkpoint(sim);
    } catch (const std::exception& e) {  // a full disk: the run's outputs are whole, its end is not saved
      write_run_json(sim, "failed", {{"error", e.what()}});
      throw;
    }
  }
  write_run_json(sim, error.empty() ? "finished" : "failed", error.empty() ? nlohmann::json{} : nlohmann::json{{"error", error}});
}

void RunDirectory::failed_alone(const Simulation& sim, const std::string& error) {
  write_run_json(sim, "failed", {{"error", error}});
}

void RunDirectory::stopped(const Simulation& sim, const RunStopped& why) {
  if (ranks_.size() > 1) gather_ranks(sim);
  progress_.finish(sim);
  if (ranks_.is_root()) print_new_warnings(sim);
  write_run_json(sim, "stopped", {{"stopped", why.what()}});
}

void RunDirectory::write_run_json(const Simulation& sim, const std::string& status, const nlohmann::json& extra) {
  if (!ranks_.is_root()) return;
  nlohmann::json j = summary(sim, status);
  for (const auto& [key, value] : extra.items()) j[key] = value;
  if (status != "running") {
    std::error_code ignored;
    fs::remove(reserve_path(dir_), ignored);  // the room for this last write, on a full disk
  }
  write_file_atomically((fs::path(dir_) / "run.json").string(), j.dump(2) + "\n");
}

}  // namespace gsdem
