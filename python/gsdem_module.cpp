// gsdem from Python (pybind11): scenes, their check and echo, and a run stepped from Python with
// its state as numpy arrays. The package around it is python/gsdem/__init__.py; docs/python.md
// is its guide, tests/python/test_gsdem.py its tests.
#include <omp.h>
#include <pybind11/iostream.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <csignal>
#include <limits>
#include <memory>
#include <optional>
#include <stdexcept>

#include "contact/contact_table.hpp"
#include "input/snapshot_reader.hpp"
#include "output/restart.hpp"
#include "output/run_directory.hpp"
#include "output/stop_signal.hpp"
#include "parallel/communicator.hpp"
#include "scene/effects.hpp"
#include "scene/psd.hpp"
#include "scene/scene.hpp"
#include "scene/scene_error.hpp"
#include "step/diagnostics.hpp"
#include "step/forces.hpp"
#include "step/run_estimate.hpp"
#include "step/simulation.hpp"
#include "step/time_step.hpp"
#include "study/calibration.hpp"
#include "study/study.hpp"
#include "study/study_aggregate.hpp"
#include "study/study_runner.hpp"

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
  py::list warnings;
  for (const std::string& w : element_table_warnings(s)) warnings.append(w);
  py::dict r;
  r["scene"] = s.name;
  r["warnings"] = warnings;
  r["elements"] = total_count(s.classes);
  r["solid_volume_m3"] = total_volume_m3(s.classes);
  r["classes"] = classes;
  r["effects"] = effects;
  r["time_step"] = time_step;
  r["phases"] = expected;
  r["expected_steps"] = expected_steps(phases);
  r["max_steps"] = phases_max_time_s(s) / dt.dt_s;
  r["memory_MB"] = expected_memory_bytes(s) / 1e6;
  return r;
}

// Stops Simulation::resume at a resumable point: when the step or time asked is reached, or a
// callback says so, on_resumable throws this.
struct Paused {};

// The history.csv rows of this process's run: each sample's quantities, by column.
struct History {
  std::vector<std::string> names;  // time_s, then sample_quantities' (phase apart)
  std::vector<std::vector<double>> columns;
  std::vector<std::string> phases;
  void add(const Sample& s) {
    const auto q = sample_quantities(s);
    if (names.empty()) {
      names.push_back("time_s");
      for (const auto& [name, value] : q) names.push_back(name);
      columns.resize(names.size());
    }
    columns[0].push_back(s.time_s);
    for (std::size_t k = 0; k < q.size(); ++k) columns[k + 1].push_back(q[k].second);
    phases.push_back(phase_name(s.phase));
  }
};

// The observers of a run stepped from Python: its run directory (if any), the history, the
// callback, Ctrl-C, and the pause.
class Stepper : public RunObserver {
 public:
  explicit Stepper(RunDirectory* out) : out_(out) {}
  void on_step(const Simulation& s, PhaseType p) override {
    if (out_) out_->on_step(s, p);
  }
  void on_sample(const Simulation& s, const Sample& x) override {
    if (out_) out_->on_sample(s, x);
    history.add(x);
    sampled_ = true;
  }
  void on_snapshot(const Simulation& s, const Sample& x) override {
    if (out_) out_->on_snapshot(s, x);
  }
  void on_phase_end(const Simulation& s, const Sample& x) override {
    if (out_) out_->on_phase_end(s, x);
  }
  void on_resumable(const Simulation& s) override {
    // A run directory stops at Ctrl-C with a checkpoint; without one the run stops here.
    if (out_) out_->on_resumable(s);
    else if (const int signal = stop_signal())
      throw RunStopped(signal, "stopped by " + std::string(signal == SIGINT ? "SIGINT" : "SIGTERM") + " at " +
                                   std::to_string(s.time_s()) + " s simulated (step " + std::to_string(s.steps()) + ")");
    if (callback && !callback.is_none() && (every_steps > 0 ? s.steps() % every_steps == 0 : sampled_)) {
      sampled_ = false;
      py::gil_scoped_acquire held;
      if (py::object said = callback(self); !said.is_none() && !said.cast<bool>()) throw Paused{};
    }
    if (s.steps() >= until_step || s.time_s() >= until_time_s - 1e-3 * s.dt_s()) throw Paused{};
  }
  long until_step = std::numeric_limits<long>::max();
  double until_time_s = INFINITY;
  py::object callback, self;  // callback(self) every every_steps steps, or after every sample (0)
  long every_steps = 0;
  History history;
  void detach() { out_ = nullptr; }  // the run directory is closed

 private:
  RunDirectory* out_;
  bool sampled_ = false;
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
  // The run of run_dir continued from its newest checkpoint (gsdem run SCENE --restart DIR).
  static std::unique_ptr<PySimulation> restart(const Scene& scene, const std::string& run_dir, std::optional<int> threads) {
    if (threads) omp_set_num_threads(*threads);
    std::unique_ptr<PySimulation> p(new PySimulation(scene));
    set_output_directory(p->scene_, run_dir);
    Continued c = continue_run(Communicator{}, p->scene_, nullptr, /*quiet=*/true);
    p->sim_ = std::move(c.sim);
    p->out_ = std::move(c.out);
    p->stepper_ = std::make_unique<Stepper>(p->out_.get());
    p->begun_ = true;
    return p;
  }

  bool finished() const { return sim_->position().phase >= scene_.phases.size(); }
  // The phase a sample of now belongs to: the current one, the last once the run is done.
  PhaseType sample_phase() const {
    const auto& phases = scene_.phases;
    return phases.empty() ? PhaseType::kFill : phases[std::min(sim_->position().phase, phases.size() - 1)].type;
  }

  // Steps (the GIL released) until the step or time asked, the phase's end (one_phase), the
  // callback's False or the run's end; the run directory is finished with the run, or with the
  // error that stopped it. Ctrl-C stops it (with a checkpoint in the run directory) as
  // KeyboardInterrupt.
  void go(py::object self, long until_step, double until_time_s, bool one_phase, py::object callback,
          std::optional<long> every_steps) {
    if (finished()) return;
    if (stopped_with_directory_)
      throw std::runtime_error("the run of " + scene_.output_dir + " was stopped; continue it with "
                               "gsdem.Simulation.restart(scene, \"" + scene_.output_dir + "\")");
    if (every_steps && *every_steps <= 0) throw py::value_error("every_steps must be positive");
    stepper_->until_step = until_step;
    stepper_->until_time_s = until_time_s;
    stepper_->callback = callback;
    stepper_->self = self;
    stepper_->every_steps = every_steps.value_or(0);
    std::optional<std::string> stopped;
    {
      py::gil_scoped_release free;
      const CaughtStopSignals caught;
      try {
        if (!begun_) {
          begun_ = true;
          sim_->begin(*stepper_);
        }
        if (one_phase) sim_->resume_phase(*stepper_);
        else sim_->resume(*stepper_);
      } catch (const Paused&) {
      } catch (const RunStopped& e) {
        if (out_) {
          // Its checkpoint and outputs written, the directory is let go (a restart takes it).
          out_->stopped(*sim_, e);
          stepper_->detach();
          out_.reset();
          stopped_with_directory_ = true;
        }
        stopped = e.what();
      } catch (const py::error_already_set&) {
        throw;  // the callback's exception: the run is paused where it raised it
      } catch (const std::exception& e) {
        if (out_) out_->finish(*sim_, e.what());
        throw;
      }
    }
    stepper_->callback = py::none();
    stepper_->self = py::none();
    if (stopped) {
      PyErr_SetString(PyExc_KeyboardInterrupt, stopped->c_str());
      throw py::error_already_set();
    }
    if (finished() && out_) out_->finish(*sim_);
  }

  const Simulation& sim() const { return *sim_; }
  const History& history() const { return stepper_->history; }
  const std::string& output_dir() const { return scene_.output_dir; }
  bool writes() const { return out_ != nullptr; }

 private:
  explicit PySimulation(const Scene& scene) : scene_(scene) {}
  Scene scene_;
  std::unique_ptr<Simulation> sim_;
  std::unique_ptr<RunDirectory> out_;
  std::unique_ptr<Stepper> stepper_;
  bool begun_ = false, stopped_with_directory_ = false;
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

// A study's runs as records: group, label, status, error and every metric (NaN where not known).
py::list study_records(const Study& study) {
  py::list out;
  for (const RunResult& r : collect_study(study)) {
    py::dict d;
    d["group"] = r.group;
    d["label"] = r.label;
    d["status"] = r.status;
    d["error"] = r.error;
    for (const auto& [name, value] : r.values) d[name.c_str()] = value;
    out.append(d);
  }
  return out;
}

py::dict calibration_dict(const Calibration& c) {
  const auto point = [](const CalibrationPoint& p) {
    py::dict d;
    d["strength"] = p.strength;
    d["seeds"] = p.seeds;
    d["fill_voids"] = p.fill_voids;
    d["mean"] = p.mean;
    d["sd"] = p.sd;
    return d;
  };
  py::list points;
  for (const CalibrationPoint& p : c.points) points.append(point(p));
  py::dict d;
  d["key"] = c.strength_key;
  d["strength"] = c.best.strength;
  d["fill_void"] = c.best.mean;
  d["fill_void_sd"] = c.best.sd;
  d["converged"] = c.converged;
  d["best"] = point(c.best);
  d["points"] = points;
  return d;
}

}  // namespace

PYBIND11_MODULE(_gsdem, m) {
  m.doc() = "gsdem: green-sand squeeze molding by DEM (docs/python.md)";
  py::register_exception<SceneError>(m, "SceneError", PyExc_ValueError);

  // Studies and calibration, which run the gsdem program as processes (study/): its path is the
  // package's to give (gsdem/__init__.py finds it beside the module).
  m.def(
      "_study_run",
      [](const std::string& path, const std::string& out, int jobs, const std::string& program) {
        const Study study = load_study(path, out);
        StudyOutcome outcome;
        {
          py::scoped_ostream_redirect progress(std::cout, py::module_::import("sys").attr("stdout"));
          py::gil_scoped_release free;
          outcome = run_study(study, std::max(1, jobs), program, std::cout);
        }
        py::dict d;
        d["done_before"] = outcome.done_before;
        d["ran"] = outcome.ran;
        d["failed"] = outcome.failed;
        d["runs"] = study_records(study);
        return d;
      },
      py::arg("path"), py::arg("out"), py::arg("jobs"), py::arg("program"));
  m.def(
      "_study_collect",
      [](const std::string& path, const std::string& out) { return study_records(load_study(path, out)); },
      py::arg("path"), py::arg("out"));
  m.def(
      "_calibrate",
      [](const std::string& scene_path, const py::dict& set, double target_fill_void, double tolerance, int seeds,
         const std::string& out, int jobs, const std::string& program, const std::string& write) {
        CalibrationTarget target;
        target.fill_void = target_fill_void;
        target.tolerance = tolerance;
        target.seeds = seeds;
        const std::vector<std::string> overrides = overrides_of(set);
        Calibration c;
        {
          py::scoped_ostream_redirect progress(std::cout, py::module_::import("sys").attr("stdout"));
          py::gil_scoped_release free;
          c = calibrate_cohesion(scene_path, overrides, target, out, std::max(1, jobs), program, std::cout);
        }
        if (!write.empty()) write_calibrated_scene(scene_path, overrides, c, target, write);
        return calibration_dict(c);
      },
      py::arg("scene_path"), py::arg("set"), py::arg("target_fill_void"), py::arg("tolerance"), py::arg("seeds"),
      py::arg("out"), py::arg("jobs"), py::arg("program"), py::arg("write"));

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
      .def_property_readonly("source", [](const Scene& s) { return s.source; }, "the file it was read from")
      .def_property_readonly("elements", [](const Scene& s) { return total_count(s.classes); })
      .def("__repr__", [](const Scene& s) {
        return "<gsdem.Scene '" + s.name + "', " + std::to_string(total_count(s.classes)) + " elements>";
      });

  py::class_<PySimulation>(m, "Simulation", "A run of a scene, stepped from Python (docs/python.md).")
      .def(py::init<const Scene&, const std::optional<std::string>&, std::optional<int>, bool>(), py::arg("scene"),
           py::arg("output") = py::none(), py::arg("threads") = py::none(), py::arg("overwrite") = false,
           "output: a run directory to write as gsdem run -o does (none: nothing written); threads: OpenMP's.")
      .def_static("restart", &PySimulation::restart, py::arg("scene"), py::arg("run_dir"), py::arg("threads") = py::none(),
                  "The run of run_dir continued from its newest checkpoint, as gsdem run SCENE --restart DIR.")
      .def(
          "run",
          [](py::object self, py::object callback, std::optional<long> every_steps) {
            self.cast<PySimulation&>().go(self, std::numeric_limits<long>::max(), INFINITY, false, callback, every_steps);
          },
          py::arg("callback") = py::none(), py::arg("every_steps") = py::none(),
          "The rest of the run, to its last phase's end. callback(sim) after every sample (or every_steps "
          "steps); returning False pauses the run there.")
      .def(
          "run_phase",
          [](py::object self, py::object callback, std::optional<long> every_steps) {
            self.cast<PySimulation&>().go(self, std::numeric_limits<long>::max(), INFINITY, true, callback, every_steps);
          },
          py::arg("callback") = py::none(), py::arg("every_steps") = py::none(), "The rest of the current phase.")
      .def(
          "advance",
          [](py::object self, std::optional<long> steps, std::optional<double> time_s, py::object callback,
             std::optional<long> every_steps) {
            PySimulation& p = self.cast<PySimulation&>();
            if (steps.has_value() == time_s.has_value())
              throw py::value_error("advance: give steps=N or time_s=T, one of them");
            if (steps) p.go(self, p.sim().steps() + *steps, INFINITY, false, callback, every_steps);
            else p.go(self, std::numeric_limits<long>::max(), p.sim().time_s() + *time_s, false, callback, every_steps);
          },
          py::arg("steps") = py::none(), py::arg("time_s") = py::none(), py::arg("callback") = py::none(),
          py::arg("every_steps") = py::none(),
          "Steps on for steps=N steps or time_s=T of simulated time (or to the run's end).")
      .def_property_readonly("history", [](const PySimulation& p) {
        py::dict d;
        const History& h = p.history();
        for (std::size_t k = 0; k < h.names.size(); ++k) d[h.names[k].c_str()] = py::array(py::cast(h.columns[k]));
        d["phase"] = py::cast(h.phases);
        return d;
      }, "history.csv's rows of this run so far (of this process: a continued run's start from its file), by column")
      .def_property_readonly("walls", [](const PySimulation& p) {
        const Simulation& sim = p.sim();
        const Sample s = sim.sample(p.sample_phase(), /*with_contacts=*/false);
        py::dict d;
        d["plate_present"] = sim.plate().present;
        d["plate_z_m"] = sim.plate().z_m;
        d["plate_speed_m_per_s"] = sim.plate().vz_m_per_s;
        d["plate_pressure_Pa"] = s.plate_pressure_Pa;
        d["side_pressure_Pa"] = s.side_pressure_Pa;
        d["bottom_pressure_Pa"] = s.bottom_pressure_Pa;
        return d;
      }, "the plate (present, height, speed) and the walls' pressures after the last step")
      .def_property_readonly("output", [](const PySimulation& p) -> py::object {
        return p.writes() ? py::object(py::str(p.output_dir())) : py::object(py::none());
      })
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
      .def("contacts", [](const PySimulation& p) {
        const Simulation& sim = p.sim();
        const std::vector<TouchingPair> pairs = touching_pairs(sim.particles(), sim.neighbours(), sim.contact_table());
        py::array_t<int> i(pairs.size()), j(pairs.size()), flat(pairs.size());
        py::array_t<double> overlap(pairs.size()), energy(pairs.size());
        for (std::size_t k = 0; k < pairs.size(); ++k) {
          i.mutable_at(k) = pairs[k].i;
          j.mutable_at(k) = pairs[k].j;
          overlap.mutable_at(k) = pairs[k].overlap_m;
          energy.mutable_at(k) = pairs[k].elastic_energy_J;
          flat.mutable_at(k) = pairs[k].flat_shells;
        }
        py::dict d;
        d["i"] = i;
        d["j"] = j;
        d["overlap_m"] = overlap;
        d["elastic_energy_J"] = energy;
        d["flat_shells"] = flat;
        return d;
      }, "The element pairs in contact now: i, j (rows of positions), overlap_m, elastic_energy_J (what "
         "their shells store) and flat_shells (0-2, how many of the two are pressed flat), as numpy arrays")
      .def("sample", [](const PySimulation& p) { return sample_dict(p.sim().sample(p.sample_phase())); }, "The state's sample as history.csv has it: void_fraction, plate_pressure_Pa, ...");
}
