#include "catalyst_adaptor.hpp"
#include "catalyst_module.hpp"

#include <vtkCPDataDescription.h>
#include <vtkCPInputDataDescription.h>
#include <vtkCPProcessor.h>
#include <vtkCPPythonScriptV2Pipeline.h>
#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkPythonInterpreter.h>
#include <vtkSmartPointer.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "output/output_vtk.hpp"

namespace gsdem {

namespace {

const char* const kParticles = "particles";
const char* const kWalls = "walls";

// Python's error text (tracebacks go to sys.stderr, which ParaView's interpreter forwards as
// ErrorEvent of every vtkPythonInterpreter instance). Collected so that the exception carries the
// script's own message; it is still printed on stderr as usual.
void collect_error(vtkObject*, unsigned long, void* client, void* call) {
  if (call) static_cast<std::string*>(client)->append(static_cast<const char*>(call));
}

// Python string literal of a path (for the compile check).
std::string py_literal(const std::string& s) {
  std::string out = "'";
  for (char c : s) {
    if (c == '\\' || c == '\'') out += '\\';
    out += c;
  }
  return out + "'";
}

// Drops the point arrays the request does not name (all are kept when it asks for all fields).
// The arrays are wrapped solver memory, so this saves the scripts' work, not a copy.
void keep_requested_fields(vtkPolyData* pd, vtkCPInputDataDescription* in) {
  if (in->GetAllFields()) return;
  vtkPointData* d = pd->GetPointData();
  for (int k = d->GetNumberOfArrays() - 1; k >= 0; --k) {
    const char* name = d->GetArrayName(k);
    if (name && !in->IsFieldNeeded(name, vtkDataObject::POINT)) d->RemoveArray(k);
  }
}

// A script's own shallow copy of a channel's kept data. Made once and reused while the kept data
// is the same object and the script asks for all its fields: the copy holds the kept arrays, which
// are updated in place (a shallow copy costs as much as building the particles channel).
struct ChannelView {
  vtkSmartPointer<vtkPolyData> data;
  vtkSmartPointer<vtkPolyData> of;  // the kept data it copies (null: make it anew next time)

  vtkPolyData* update(vtkPolyData* kept, vtkCPInputDataDescription* in) {
    if (!data || of != kept || !in->GetAllFields()) {
      data = vtkSmartPointer<vtkPolyData>::New();
      data->ShallowCopy(kept);
      keep_requested_fields(data, in);
      of = in->GetAllFields() ? kept : nullptr;
    } else {
      data->Modified();
    }
    return data;
  }
};

}  // namespace

// One vtkCPProcessor per script, each with its own data description: every script decides on its
// own which steps and channels it wants, and gets VTK objects of its own (two scripts sharing one
// vtkPolyData through one processor saw an empty channel in the second: a data object can be the
// output of one trivial producer only).
struct Pipeline {
  std::string script;
  vtkSmartPointer<vtkCPProcessor> processor;
  vtkSmartPointer<vtkCPDataDescription> description;
  ChannelView particles, walls;
};

struct CatalystAdaptor::Impl {
  std::vector<Pipeline> pipelines;
  vtkNew<vtkPythonInterpreter> interpreter;  // only to observe Python's error output
  vtkNew<vtkCallbackCommand> on_error;
  std::string errors;
  bool run_dir_set = false;
  // The channels' data, kept from call to call and updated in place (making VTK objects anew cost
  // more than the rest of a CSV row: each vtkX::New() walks ParaView's object factories).
  vtkSmartPointer<vtkPolyData> particles, walls;
  vtkSmartPointer<vtkPolyData> walls_fields;  // a rank but the first's walls channel: walls' field data alone
  // GSDEM_CATALYST_TIMING=1: time spent in the adaptor, on steps no script wanted (idle) and on
  // the others, printed when the run ends (bench/catalyst). Off: not a single clock read.
  bool timing = false;
  double idle_s = 0, busy_s = 0;
  long idle_n = 0, busy_n = 0;
  // Where the steps with data go: building the channels, the scripts' CoProcess (their Python);
  // the last call's, and the sums over the steps with data.
  double last_build_s = 0, last_script_s = 0, build_s = 0, script_s = 0;
  using Clock = std::chrono::steady_clock;
  Clock::time_point now() const { return timing ? Clock::now() : Clock::time_point{}; }
  static double seconds(Clock::time_point a, Clock::time_point b) {
    return std::chrono::duration<double>(b - a).count();
  }

  // Throws with Python's message if `ok` is false or Python printed an exception meanwhile (some
  // Catalyst calls report a script's exception only that way). Other text on Python's stderr
  // (warnings) has been shown already and is dropped.
  void check(bool ok, const char* what, const std::string& script, const Simulation* sim = nullptr) {
    if (errors.empty() && ok) return;  // the per-step path: no string is built
    const bool raised = errors.find("Traceback (most recent call last)") != std::string::npos ||
                        errors.find("Error:") != std::string::npos;
    if (ok && !raised) {
      errors.clear();
      return;
    }
    std::string msg = "Catalyst: script " + script + " " + what;
    if (sim) msg += " at step " + std::to_string(sim->steps()) + ", t = " + std::to_string(sim->time_s()) + " s";
    if (!errors.empty()) msg += ":\n" + errors;
    errors.clear();
    throw std::runtime_error(msg);
  }
};

CatalystAdaptor::CatalystAdaptor(const std::vector<std::string>& scripts, int ask_every_steps, Piece piece)
    : impl_(std::make_unique<Impl>()), ask_every_steps_(std::max(1, ask_every_steps)), piece_(piece) {
  Impl& m = *impl_;
  m.on_error->SetCallback(collect_error);
  m.on_error->SetClientData(&m.errors);
  m.interpreter->AddObserver(vtkCommand::ErrorEvent, m.on_error);
  // The pipelines' scripts take their frequency from GSDEM_CATALYST_EVERY: one that the ask cadence
  // does not divide would silently see fewer steps than it asks for.
  if (const char* every = std::getenv("GSDEM_CATALYST_EVERY")) {
    const long n = std::atol(every);
    if (n > 0 && n % ask_every_steps_ != 0)
      std::fprintf(stderr,
                   "gsdem: warning: GSDEM_CATALYST_EVERY=%ld is not a multiple of output.catalyst_every_steps=%ld: "
                   "the scripts are asked every %ld steps only, so they run at the steps both divide "
                   "(--set output.catalyst_every_steps=1 asks at every step)\n",
                   n, ask_every_steps_, ask_every_steps_);
  }
  const char* timing = std::getenv("GSDEM_CATALYST_TIMING");
  m.timing = timing && *timing && std::string(timing) != "0";
  vtkPythonInterpreter::Initialize();

  for (const auto& path : scripts) {
    namespace fs = std::filesystem;
    if (!fs::is_regular_file(path) || !std::ifstream(path))
      throw std::runtime_error("Catalyst: cannot read script " + path);
    const std::string abs = fs::absolute(path).string();
    // V2 scripts are imported only at the first co-processing call: compile them now, so that a
    // syntax error stops the run before it starts, with Python's message.
    const int rc = vtkPythonInterpreter::RunSimpleString(
        ("compile(open(" + py_literal(abs) + ").read(), " + py_literal(abs) + ", 'exec')").c_str());
    m.check(rc == 0, "does not compile", path);
    Pipeline p{path, vtkSmartPointer<vtkCPProcessor>::New(), vtkSmartPointer<vtkCPDataDescription>::New(), {}, {}};
    if (!p.processor->Initialize()) throw std::runtime_error("Catalyst: vtkCPProcessor::Initialize failed");
    auto pipeline = vtkSmartPointer<vtkCPPythonScriptV2Pipeline>::New();
    m.check(pipeline->Initialize(abs.c_str()), "cannot be loaded", path);
    p.processor->AddPipeline(pipeline);
    p.description->AddInput(kParticles);
    p.description->AddInput(kWalls);
    m.pipelines.push_back(std::move(p));
  }
}

CatalystAdaptor::~CatalystAdaptor() {
  // Runs each script's catalyst_finalize (a CSV is closed there, for example). Errors are printed
  // by Python; a destructor must not throw.
  for (auto& p : impl_->pipelines) p.processor->Finalize();
  const Impl& m = *impl_;
  if (m.timing)
    std::fprintf(stderr,
                 "gsdem catalyst timing: idle steps %ld, %.6f s, %.3f us per step; steps with data %ld, %.6f s, "
                 "%.3f ms per step (building the channels %.3f ms, the scripts' CoProcess %.3f ms)\n",
                 m.idle_n, m.idle_s, m.idle_n ? 1e6 * m.idle_s / m.idle_n : 0.0, m.busy_n, m.busy_s,
                 m.busy_n ? 1e3 * m.busy_s / m.busy_n : 0.0, m.busy_n ? 1e3 * m.build_s / m.busy_n : 0.0,
                 m.busy_n ? 1e3 * m.script_s / m.busy_n : 0.0);
}

void CatalystAdaptor::on_snapshot(const Simulation& sim, const Sample& s) {
  if (initial_done_) return;
  initial_done_ = true;
  if (sim.steps() == 0) coprocess(sim, s.phase);
}

void CatalystAdaptor::on_step(const Simulation& sim, PhaseType phase) {
  initial_done_ = true;
  if (sim.steps() % ask_every_steps_ != 0) return;  // not asked: the scripts never hear of this step
  Impl& m = *impl_;
  if (!m.timing) {
    coprocess(sim, phase);
    return;
  }
  const long before = coprocessed_;
  const auto t0 = std::chrono::steady_clock::now();
  coprocess(sim, phase);
  const double dt = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (coprocessed_ == before) {
    m.idle_s += dt;
    ++m.idle_n;
  } else {
    m.busy_s += dt;
    ++m.busy_n;
    m.build_s += m.last_build_s;
    m.script_s += m.last_script_s;
  }
}

void CatalystAdaptor::coprocess(const Simulation& sim, PhaseType phase) {
  Impl& m = *impl_;
  if (!m.run_dir_set) {
    // The scripts are imported at the first co-processing call: they find the run directory here.
    m.run_dir_set = true;
    // (Python copied the environment when it started, in the constructor: set it there too.)
    const std::string dir = std::filesystem::absolute(sim.scene().output_dir).string();
    ::setenv("GSDEM_RUN_DIR", dir.c_str(), 1);
    vtkPythonInterpreter::RunSimpleString(("import os; os.environ['GSDEM_RUN_DIR'] = " + py_literal(dir)).c_str());
  }
  // The kept channels are brought up to date at most once per step, for the first script that
  // asks; each script gets its own view of them.
  bool particles_fresh = false, walls_fresh = false;
  bool have_sample = false;
  m.last_build_s = m.last_script_s = 0;
  Sample s;
  for (Pipeline& pl : m.pipelines) {
    vtkCPDataDescription* dd = pl.description;
    dd->SetTimeData(sim.time_s(), static_cast<vtkIdType>(sim.steps()));
    if (pl.processor->RequestDataDescription(dd) == 0) {
      m.check(true, "failed in RequestDataDescription", pl.script, &sim);
      continue;  // this script does not want this step: nothing is built for it
    }
    const auto t0 = m.now();
    if (!have_sample) {
      s = sim.sample(phase, false);  // the channels' field data has no contact count
      have_sample = true;
    }
    vtkCPInputDataDescription* p = dd->GetInputDescriptionByName(kParticles);
    vtkCPInputDataDescription* w = dd->GetInputDescriptionByName(kWalls);
    // The particle arrays wrap solver memory that the next neighbour-list rebuild re-orders: the
    // kept data is pointed at it again on each call, and the scripts' grids released after it.
    if (p->GetIfGridIsNecessary()) {
      if (!particles_fresh && (!m.particles || !update_particles_polydata(m.particles, sim, s)))
        m.particles = particles_polydata(sim, s);
      particles_fresh = true;
      p->SetGrid(pl.particles.update(m.particles, p));
    }
    if (w->GetIfGridIsNecessary()) {
      // On every rank: the walls' loads are summed over the ranks as they are made.
      if (!walls_fresh && (!m.walls || !update_walls_polydata(m.walls, sim, s))) {
        m.walls = walls_polydata(sim, s);
        m.walls_fields = nullptr;
      }
      walls_fresh = true;
      // The first rank's partition holds the surfaces; the others' the sample alone, its field
      // arrays shared with the kept walls (updated in place with them).
      if (piece_.rank != 0 && !m.walls_fields) {
        m.walls_fields = vtkSmartPointer<vtkPolyData>::New();
        m.walls_fields->GetFieldData()->ShallowCopy(m.walls->GetFieldData());
      }
      w->SetGrid(pl.walls.update(piece_.rank == 0 ? m.walls : m.walls_fields, w));
    }
    const auto t1 = m.now();
    const int ok = pl.processor->CoProcess(dd);
    p->SetGrid(nullptr);
    w->SetGrid(nullptr);
    const auto t2 = m.now();
    m.last_build_s += Impl::seconds(t0, t1);
    m.last_script_s += Impl::seconds(t1, t2);
    m.check(ok != 0, "failed", pl.script, &sim);
  }
  if (have_sample) ++coprocessed_;
}

}  // namespace gsdem

// The module's entry point (catalyst_module.hpp): the program finds it with dlsym.
extern "C" gsdem::RunObserver* gsdem_catalyst_open(const std::vector<std::string>& scripts, int ask_every_steps,
                                                   gsdem::Piece piece) {
  return new gsdem::CatalystAdaptor(scripts, ask_every_steps, piece);
}
