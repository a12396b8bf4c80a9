// The scene file (YAML): what to simulate. Parsed once, validated with messages that name the key,
// and resolved (element table, contact table, time step) before the run starts.
#pragma once
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "scene/flask.hpp"
#include "scene/integration_scheme.hpp"
#include "scene/material.hpp"
#include "scene/psd.hpp"
#include "scene/scene_error.hpp"
#include "scene/surface_mesh.hpp"
#include "scene/yaml_reader.hpp"

namespace gsdem {

// What one run may ask for. Beyond these a scene holds a typo (a time step or output interval
// many orders too small), not a run: check refuses it with the figure and the bound.
constexpr int kMaxElements = 100'000'000;
constexpr double kMaxSteps = 1e9;
constexpr double kMaxSnapshots = 1e5;
constexpr double kMaxHistoryRows = 1e8;
constexpr double kMaxCheckpoints = 1e5;
constexpr double kMaxDensity_kg_per_m3 = 1e5;
constexpr double kMaxFlaskSize_m = 100;


enum class PhaseType { kFill, kSqueeze, kHold, kRelease, kRam };
const char* phase_name(PhaseType t);

struct Phase {
  PhaseType type = PhaseType::kFill;
  double max_time_s = 1.0;          // every phase ends at the latest after this long
  // fill: settled once, after min_time_s, the kinetic energy per element is below this
  double min_time_s = 0.0;
  double kinetic_energy_per_element_J = 1e-7;
  // squeeze / release: plate speed (down / up); squeeze ends at the target pressure
  double speed_m_per_s = 0.05;
  double target_pressure_Pa = 0.98e6;
  double start_gap_m = 0.5e-3;      // squeeze, ram: plate (rammer) starts this far above the bed
  // hold: servo gain, plate speed per relative pressure error (m/s)
  double servo_speed_m_per_s = 0.05;
  // squeeze / hold: the plate pressure that ends the squeeze and drives the servo is low-pass
  // filtered with this time constant, so that one step's spike (a dash-pot's kick) does not count
  double pressure_filter_s = 2e-4;
  // ram: the standard rammer of the foundry's sand tests (AFS; a 2 in specimen: 3 drops of 14 lb
  // from 2 in), a free body of rammer_mass_kg whose face is the plate, dropped `drops` times from
  // drop_height_m above the bed; a drop ends when the rammer rests on the bed (slower than
  // rest_speed_m_per_s, the bed's load within 25 % of its weight), the bed's height taken then.
  double rammer_mass_kg = 6.35;
  double drop_height_m = 0.0508;
  int drops = 3;
  double rest_speed_m_per_s = 0.01;
};

// An element placed by hand (physics scenes: a two-sphere impact, a sphere on the bottom).
struct PlacedElement {
  int element_class = 0;
  double position_m[3] = {0, 0, 0};
  double velocity_m_per_s[3] = {0, 0, 0};
};

// A pattern: a surface read from a file (STL), in the flask as a wall (step/mesh_wall.hpp).
struct Pattern {
  std::string name;      // for messages and the walls' output
  std::string file;      // absolute
  SurfaceMesh mesh;      // scaled and moved to where it starts (m)
  enum class Motion { kFixed, kWithPlate, kVelocity } motion = Motion::kFixed;
  // With the plate: the mesh's frame has z = 0 at the plate's lower face (the pattern hangs below it).
  Eigen::Vector3d velocity_m_per_s = Eigen::Vector3d::Zero();  // kVelocity: from t = 0 on
  double volume_m3 = 0;  // what it takes of the flask (enclosed, or down to z = 0 for an open base)
};
const char* motion_name(Pattern::Motion m);  // the scene's word: fixed, plate, velocity

// When the run-time guards stop a run (step/guards.hpp); the scene's `guards` section.
struct GuardLimits {
  // An element may move at most this fraction of the thinnest shell in one step: faster, and the
  // time step no longer resolves its contacts.
  double max_shell_per_step = 0.5;
  // Cores may overlap by at most this fraction of the smaller core radius. The paper's cores are
  // stiff, not rigid: at 0.98 MPa #650 reaches 0.15 and silica 0.27 (docs/physics.md, Guards).
  double max_core_interpenetration = 0.5;
  bool stop_on_core_interpenetration = true;  // false: warn once (stderr, run.json) and run on
};

struct Scene {
  std::string source;  // the file it came from
  std::string name;
  // sand
  std::string sand;                    // preset name, or "custom" with a sieve file
  std::string sieve_file;
  int elements = 942;
  std::string table = "auto";          // auto | paper | identified
  // 0, or the element count of the table whose stiffness per diameter every class keeps
  // (k proportional to d_e, class by class from the same sieve: docs/psd.md)
  int stiffness_from_elements = 0;
  // Every class's core and shell stiffness times this factor: the classic DEM trade of stiffness
  // for time (the contact time, and dt with it, grows as 1/sqrt(factor); docs/accuracy.md).
  double stiffness_scale = 1;
  std::optional<double> solid_volume_m3;
  ElementLaw law;                      // resolved: the preset's, with any overrides
  std::vector<ElementClass> classes;   // resolved
  // physics
  Material material;
  WallMaterial wall_material;
  unsigned effects = 0;
  std::vector<std::string> effect_list;
  double gravity_m_per_s2 = 9.81;
  Flask flask;
  std::vector<Pattern> patterns;       // mesh walls in the flask (scene_patterns.cpp)
  double insertion_height_m = 0.17;    // elements are inserted between the bottom and this height
  std::vector<PlacedElement> placed;   // if given, these instead of the random insertion
  std::string start_from;              // or the packing of a saved snapshot (snapshot_reader.hpp)
  unsigned seed = 1;
  // time stepping
  Scheme scheme = Scheme::kSymplecticEuler;
  std::optional<double> dt_s;          // absolute, or
  double dt_fraction = 0.1;            // of the shortest contact time (t_c / 10), or adaptive:
  bool dt_adaptive = true;             // of the stiffest slope in reach (step/time_step.hpp)
  // The largest dt allowed: "dense_beds" (kStableFractionOfContactTime, measured) or
  // "single_contact" (one contact's limit: for measuring the dense beds' limit again).
  bool dt_limit_single_contact = false;
  double skin_m = 0.5e-3;
  GuardLimits guards;
  std::vector<Phase> phases;
  // output
  std::string output_dir = "out";
  double output_every_s = 0.01;
  double history_every_s = 1e-3;
  bool write_particles = true;
  bool write_walls = true;
  // The snapshots' compressor: "zlib" (the default), "lz4" (faster, larger files) or "none"
  // (docs/output.md, what each costs).
  std::string snapshot_compression = "zlib";
  // Simulated time between checkpoints (output/checkpoint.hpp); 0: none but when the run is stopped
  // by a signal.
  double checkpoint_every_s = 0.1;
  int layers = 5;
  std::vector<std::string> catalyst_scripts;  // ParaView Catalyst (V2) scripts run in situ
  // The scripts are asked whether they want a step on every N-th step only: asking costs 8 us
  // per script at every step, 3 % of a dense 2-thread step (docs/catalyst.md, bench/catalyst).
  // Script frequencies that are multiples of N (the pipelines' are 100 and 1000) are served
  // exactly; 1 asks at every step.
  int catalyst_every_steps = 10;

  YAML::Node resolved_yaml;  // the fully resolved scene, defaults included, echoed into the run
};


// What gsdem check warns of the scene's element table (psd.hpp's element_table_warnings, against
// the sieve analysis it was made from: the scene's sieve file, or an identified table's preset).
std::vector<std::string> element_table_warnings(const Scene& s);

// The lowest height elements are inserted at: above the patterns standing in the flask at the
// start (those carried by the plate come with it, later).
double insertion_floor_m(const Scene& s);
// The longest a run of the scene can simulate: its phases' max_time_s, summed (s).
double phases_max_time_s(const Scene& s);
// How far the patterns the plate carries reach below its face (m, 0 without one): a plate lowered
// onto the bed starts this much higher, so that they start above the bed too.
double carried_depth_m(const Scene& s);

// Relative paths a scene file names are relative to the scene file; relative paths of --set
// assignments are relative to the current directory, as every path typed in a shell.
Scene load_scene(const std::string& path, const std::vector<std::string>& overrides = {});
// A "key=value" assignment of a path key (insertion.from, sand.sieve_file, output.directory) with
// a relative value made absolute against `base`; any other assignment unchanged.
std::string path_relative_to(const std::string& assignment, const std::filesystem::path& base);
// Points the run at another directory (gsdem run -o), in the scene and in its resolved echo.
void set_output_directory(Scene& s, const std::string& dir);
Scene parse_scene(const YAML::Node& root, const std::string& source);

}  // namespace gsdem
