// The in-situ path: solver state -> VTK data -> ParaView Catalyst (legacy vtkCPProcessor API with
// Python "V2" scripts, the one Debian's ParaView 5.11 ships). See docs/catalyst.md.
//
// Two channels are offered to the scripts:
//   particles  vtkPolyData of the output contract (particles_polydata, output_vtk.hpp)
//   walls      flask and plate surfaces, field data with the sample (walls_polydata)
// with the simulated time and the step number. On several ranks (mpirun) Catalyst runs on every
// rank with ParaView's own MPI controller: each rank gives its own elements as its partition of
// the particles channel, the first rank the walls' surfaces, and every rank the walls channel's
// field data (the sample is the whole bed's, the same on every rank). Every step the adaptor asks the scripts whether
// they want data (RequestDataDescription: a few C++ calls when no script is due, no VTK object is
// built); only when one is due does it build the channels it asked for, and only the point
// arrays it asked for.
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "output/piece.hpp"
#include "step/simulation.hpp"

namespace gsdem {

class CatalystAdaptor : public RunObserver {
 public:
  // Initializes Catalyst and loads one V2 pipeline per script. Throws std::runtime_error with the
  // script's own error (Python's message) if a script cannot be read or does not compile.
  // The scripts are asked on steps that are multiples of ask_every_steps only (output.catalyst_every_steps).
  explicit CatalystAdaptor(const std::vector<std::string>& scripts, int ask_every_steps = 1, Piece piece = {});
  ~CatalystAdaptor() override;  // finalizes the pipelines (catalyst_finalize) and Catalyst
  CatalystAdaptor(const CatalystAdaptor&) = delete;
  CatalystAdaptor& operator=(const CatalystAdaptor&) = delete;

  // Asks the scripts whether they want this step; if so builds the data and co-processes.
  // A script error (exception, failed import) throws std::runtime_error with its message.
  void on_step(const Simulation& sim, PhaseType phase) override;
  // The initial state (step 0) is offered once, before the first step.
  void on_snapshot(const Simulation& sim, const Sample& s) override;

  // Offers the current state to the scripts now (tests, and the two hooks above).
  void coprocess(const Simulation& sim, PhaseType phase);
  long coprocessed_steps() const { return coprocessed_; }  // steps for which data was built

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  long coprocessed_ = 0;
  long ask_every_steps_ = 1;
  bool initial_done_ = false;
  Piece piece_;
};

}  // namespace gsdem
