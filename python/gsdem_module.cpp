// gsdem from Python (pybind11): scenes, their check and echo, and a run stepped from Python with
// its state as numpy arrays. The package around it is python/gsdem/__init__.py; docs/python.md
// is its guide, tests/python/test_gsdem.py its tests.
#include <omp.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <limits>
#include <memory>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "contact/contact_table.hpp"
#include "input/snapshot_reader.hpp"
#include "output/run_directory.hpp"
#include "scene/effects.hpp"
#include "scene/psd.hpp"
#include "scene/scene.hpp"
#include "scene/scene_error.hpp"
#include "step/diagnostics.hpp"
#include "step/run_estimate.hpp"
#include "step/simulation.hpp"
#include "step/time_step.hpp"

namespace py = pybind11;
using namespace gsdem;

namespace {

// A Python value (dict, list, str, number, bool, None) as a YAML node, for Scene(dict) and the
// values of Scene.load(set=...).
YAML::Node to_yaml(const py::handle& v) {
  if (v.is_none()) return YAML::Node(YAML::NodeType::Null);
  if (py::isinstance<py::bool_>(v)) return YAML::Node(v.cast<bool>());
  if (py::isinstance<py::int_>(v)) return YAML::Node(v.cast<long long>());
  if (py::isinstance<py::float_>(v)) {
    // As YAML writes it back exactly (repr's shortest round trip).
    return YAML::Load(py::repr(v).cast<std::string>());
  }
  if (py::isinstance<py::str>(v)) return YAML::Node(v.cast<std::string>());
  if (py::isinstance<py::dict>(v)) {
    YAML::Node map(YAML::NodeType::Map);
    for (const auto& kv : v.cast<py::dict>()) map[py::str(kv.first).cast<std::string>()] = to_yaml(kv.second);
    return map;
  }
  if (py::isinstance<py::list>(v) || py::isinstance<py::tuple>(v)) {
    YAML::Node list(YAML::NodeType::Sequence);
    for (const auto& e : v) list.push_back(to_yaml(e));
    return list;
  }
  throw SceneError("a scene's values are dicts, lists, strings, numbers, booleans or None, not " +
                   py::repr(py::type::of(v)).cast<std::string>());
}

std::string yaml_text(const YAML::Node& n) {
  YAML::Emitter e;
  e << n;
  return e.c_str();
}

// --set's key=value of each item of `set` (a value given as YAML, so that 0.4 stays a number).
std::vector<std::string> overrides_of(const py::dict& set) {
  std::vector<std::string> out;
  for (const auto& kv : set) {
    YAML::Emitter e;
    e << YAML::Flow << to_yaml(kv.second);
    out.push_back(py::str(kv.first).cast<std::string>() + "=" + e.c_str());
  }
  return out;
}

// What `gsdem check` says of a scene, as a dict: its element classes, time step, phases as
// expected (step/run_estimate.hpp), steps and the memory of a run.
py::dict check_report(const Scene& s) {
  const ContactTable t = build_contact_table(s.classes, s.material, s.wall_material, s.effects);
  const TimeStepInfo dt = resolve_time_step(s, t);
  py::list classes;
  for (std::size_t k = 0; k < s.classes.size(); ++k) {
    const ElementClass& c = s.classes[k];
    py::dict row;
    row["class"] = k;
    row["count"] = c.count;
    row["diameter_m"] = c.diameter_m;
    row["core_diameter_m"] = c.core_diameter_m;
    row["shell_m"] = (c.diameter_m - c.core_diameter_m) / 2;
    classes.append(row);
  }
  py::dict time_step;
  time_step["adaptive"] = dt.adaptive;
  time_step["dt_s"] = dt.dt_s;
  time_step["max_dt_s"] = dt.max_dt_s;
  time_step["contact_time_s"] = dt.contact_time_s;
  time_step["stable_limit_s"] = dt.stable_limit_s;
  const Particles start = start_packing(s);
  const std::vector<PhaseEstimate> phases = expected_phases(s, dt, bed_top_m(start));
  py::list expected;
  for (const PhaseEstimate& e : phases) {
    py::dict row;
    row["type"] = phase_name(e.type);
    row["duration_s"] = e.duration_s;
    row["dt_s"] = e.dt_s;
    row["steps"] = e.steps();
    expected.append(row);
  }
  py::list effects;
  for (const auto& e : effect_names(s.effects)) effects.append(e);
  py::dict r;
  r["scene"] = s.name;
  r["elements"] = total_count(s.classes);
  r["solid_volume_m3"] = total_volume_m3(s.classes);
  r["classes"] = classes;
  r["effects"] = effects;
  r["time_step"] = time_step;
  r["phases"] = expected;
  r["expected_steps"] = expected_steps(phases);
  r["max_steps"] = phases_max_time_s(s) / dt.dt_s;
  return r;
}

// Stops Simulation::resume at a resumable point: when the step or time asked is reached,
// on_resumable throws this.
struct Paused {};

// The observers of a run stepped from Python: its run directory (if any), and the pause.
class Stepper : public RunObserver {
 public:
  explicit Stepper(RunDirectory* out) : out_(out) {}
  void on_step(const Simulation& s, PhaseType p) override {
    if (out_) out_->on_step(s, p);
  }
  void on_sample(const Simulation& s, const Sample& x) override {
    if (out_) out_->on_sample(s, x);
  }
  void on_snapshot(const Simulation& s, const Sample& x) override {
    if (out_) out_->on_snapshot(s, x);
  }
  void on_phase_end(const Simulation& s, const Sample& x) override {
    if (out_) out_->on_phase_end(s, x);
  }
  void on_resumable(const Simulation& s) override {
    if (out_) out_->on_resumable(s);
    if (s.steps() >= until_step || s.time_s() >= until_time_s - 1e-3 * s.dt_s()) throw Paused{};
  }
  long until_step = std::numeric_limits<long>::max();
  double until_time_s = INFINITY;

 private:
  RunDirectory* out_;
};

// A run of a scene, stepped from Python: all of it (run), a phase (run_phase), or a number of
// steps or a simulated time (advance). Its state is read as numpy arrays over the solver's own
// memory (read-only views, live: they follow the run while the Simulation lives).
class PySimulation {
 public:
  PySimulation(const Scene& scene, const std::optional<std::string>& output, std::optional<int> threads, bool overwrite)
      : scene_(scene) {
    if (threads) omp_set_num_threads(*threads);
    if (output) set_output_directory(scene_, *output);
    sim_ = std::make_unique<Simulation>(scene_, start_packing(scene_));
    if (output) out_ = std::make_unique<RunDirectory>(scene_.output_dir, *sim_, /*quiet=*/true, overwrite);
    stepper_ = std::make_unique<Stepper>(out_.get());
  }

  bool finished() const { return sim_->position().phase >= scene_.phases.size(); }

  void run() { go(std::numeric_limits<long>::max(), INFINITY, false); }
  void run_phase() { go(std::numeric_limits<long>::max(), INFINITY, true); }
  void advance(std::optional<long> steps, std::optional<double> time_s) {
    if (steps.has_value() == time_s.has_value()) throw py::value_error("advance: give steps=N or time_s=T, one of them");
    if (steps) go(sim_->steps() + *steps, INFINITY, false);
    else go(std::numeric_limits<long>::max(), sim_->time_s() + *time_s, false);
  }

  const Simulation& sim() const { return *sim_; }

 private:
  // Steps (the GIL released) until the step or time asked, the phase's end (one_phase) or the
  // run's; the run directory is finished with the run, or with the error that stopped it.
  void go(long until_step, double until_time_s, bool one_phase) {
    if (finished()) return;
    stepper_->until_step = until_step;
    stepper_->until_time_s = until_time_s;
    {
      py::gil_scoped_release free;
      try {
        if (!begun_) {
          begun_ = true;
          sim_->begin(*stepper_);
        }
        if (one_phase) sim_->resume_phase(*stepper_);
        else sim_->resume(*stepper_);
      } catch (const Paused&) {
      } catch (const std::exception& e) {
        if (out_) out_->finish(*sim_, e.what());
        throw;
      }
    }
    if (finished() && out_) out_->finish(*sim_);
  }

  Scene scene_;
  std::unique_ptr<Simulation> sim_;
  std::unique_ptr<RunDirectory> out_;
  std::unique_ptr<Stepper> stepper_;
  bool begun_ = false;
};

// A read-only numpy view of n rows of `columns` values of T at `data`, kept alive by `owner`.
template <class T>
py::array view(const T* data, std::size_t n, std::size_t columns, py::handle owner) {
  std::vector<py::ssize_t> shape{static_cast<py::ssize_t>(n)};
  std::vector<py::ssize_t> strides{static_cast<py::ssize_t>(columns * sizeof(T))};
  if (columns > 1) {
    shape.push_back(static_cast<py::ssize_t>(columns));
    strides.push_back(sizeof(T));
  }
  py::array a(py::dtype::of<T>(), shape, strides, data, owner);
  a.attr("setflags")(py::arg("write") = false);
  return a;
}

py::dict sample_dict(const Sample& s) {
  py::dict d;
  d["time_s"] = s.time_s;
  d["phase"] = phase_name(s.phase);
  for (const auto& [name, value] : sample_quantities(s)) d[name] = value;
  return d;
}

}  // namespace

PYBIND11_MODULE(_gsdem, m) {
  m.doc() = "gsdem: green-sand squeeze molding by DEM (docs/python.md)";
  py::register_exception<SceneError>(m, "SceneError", PyExc_ValueError);

  py::class_<Scene>(m, "Scene", "A scene: its file read and checked, every default resolved (docs/scene.md).")
      .def(py::init([](const py::dict& d) {
             // Its values have no lines, which the messages then call --set's: a dict's are not.
             try {
               return parse_scene(to_yaml(d), "given as a dict");
             } catch (const SceneError& e) {
               std::string what = e.what();
               const std::string set = " (--set):";
               if (const auto at = what.find(set); at != std::string::npos) what.replace(at, set.size(), ":");
               throw SceneError(what);
             }
           }),
           py::arg("scene"), "A scene from a dict of the scene file's keys.")
      .def_static(
          "load",
          [](const std::string& path, const py::dict& set) { return load_scene(path, overrides_of(set)); },
          py::arg("path"), py::arg("set") = py::dict(),
          "A scene file, with keys overridden as gsdem run --set does: set={'material.friction': 0.4}.")
      .def("check", &check_report, "What gsdem check says of the scene, as a dict.")
      .def("echo", [](const Scene& s) { return yaml_text(s.resolved_yaml); }, "The resolved scene as YAML.")
      .def_property_readonly("name", [](const Scene& s) { return s.name; })
      .def_property_readonly("elements", [](const Scene& s) { return total_count(s.classes); })
      .def("__repr__", [](const Scene& s) {
        return "<gsdem.Scene '" + s.name + "', " + std::to_string(total_count(s.classes)) + " elements>";
      });

  py::class_<PySimulation>(m, "Simulation", "A run of a scene, stepped from Python (docs/python.md).")
      .def(py::init<const Scene&, const std::optional<std::string>&, std::optional<int>, bool>(), py::arg("scene"),
           py::arg("output") = py::none(), py::arg("threads") = py::none(), py::arg("overwrite") = false,
           "output: a run directory to write as gsdem run -o does (none: nothing written); threads: OpenMP's.")
      .def("run", &PySimulation::run, "The rest of the run, to its last phase's end.")
      .def("run_phase", &PySimulation::run_phase, "The rest of the current phase.")
      .def("advance", &PySimulation::advance, py::arg("steps") = py::none(), py::arg("time_s") = py::none(),
           "Steps on for steps=N steps or time_s=T of simulated time (or to the run's end).")
      .def_property_readonly("finished", &PySimulation::finished)
      .def_property_readonly("time_s", [](const PySimulation& p) { return p.sim().time_s(); })
      .def_property_readonly("steps", [](const PySimulation& p) { return p.sim().steps(); })
      .def_property_readonly("phase", [](const PySimulation& p) -> py::object {
        const auto& phases = p.sim().scene().phases;
        const std::size_t k = p.sim().position().phase;
        return k < phases.size() ? py::object(py::str(phase_name(phases[k].type))) : py::object(py::none());
      })
      .def_property_readonly("elements", [](const PySimulation& p) { return p.sim().element_count(); })
      .def_property_readonly("positions", [](py::object self) {
        const Particles& q = self.cast<const PySimulation&>().sim().particles();
        return view(q.pos.data(), q.size(), 3, self);
      }, "(N, 3) m, read-only, no copy")
      .def_property_readonly("velocities", [](py::object self) {
        const Particles& q = self.cast<const PySimulation&>().sim().particles();
        return view(q.vel.data(), q.size(), 3, self);
      }, "(N, 3) m/s")
      .def_property_readonly("forces", [](py::object self) {
        const Particles& q = self.cast<const PySimulation&>().sim().particles();
        return view(q.force.data(), q.size(), 3, self);
      }, "(N, 3) N, the last step's contact and wall forces")
      .def_property_readonly("radii", [](py::object self) {
        const Particles& q = self.cast<const PySimulation&>().sim().particles();
        return view(q.radius.data(), q.size(), 1, self);
      }, "(N,) m")
      .def_property_readonly("ids", [](py::object self) {
        const Particles& q = self.cast<const PySimulation&>().sim().particles();
        return view(q.id.data(), q.size(), 1, self);
      }, "(N,) the elements' ids (their order in memory changes at each neighbour-list build)")
      .def_property_readonly("layers", [](py::object self) {
        const Particles& q = self.cast<const PySimulation&>().sim().particles();
        return view(q.layer.data(), q.size(), 1, self);
      }, "(N,) the layer of each element from the end of the fill on (-1 before)")
      .def("sample", [](const PySimulation& p) {
        const auto& phases = p.sim().scene().phases;
        const std::size_t k = std::min(p.sim().position().phase, phases.size() - 1);
        return sample_dict(p.sim().sample(phases.empty() ? PhaseType::kFill : phases[k].type));
      }, "The state's sample as history.csv has it: void_fraction, plate_pressure_Pa, ...");
}
