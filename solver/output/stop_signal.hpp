// Stopping a run from outside: SIGINT (Ctrl-C) or SIGTERM (a batch system's end of allocation) asks
// the run to stop after its current step; the run directory then writes a checkpoint and its
// outputs, and gsdem exits with 128 + the signal's number (the shell's convention). A second signal
// ends the process at once, as without this.
#pragma once
#include <stdexcept>
#include <string>

namespace gsdem {

void catch_stop_signals();
int stop_signal();  // the signal that asked the run to stop, or 0

// The same for the span of a run inside a host program (the Python module, whose interpreter has
// handlers of its own): caught as above from construction, none pending; the host's handlers back
// at destruction.
class CaughtStopSignals {
 public:
  CaughtStopSignals();
  ~CaughtStopSignals();
  CaughtStopSignals(const CaughtStopSignals&) = delete;
  CaughtStopSignals& operator=(const CaughtStopSignals&) = delete;

 private:
  void (*interrupt_)(int);
  void (*terminate_)(int);
};

// Thrown at the step where the run stopped, once its checkpoint is written.
class RunStopped : public std::runtime_error {
 public:
  RunStopped(int signal, const std::string& what) : std::runtime_error(what), signal_(signal) {}
  int signal() const { return signal_; }

 private:
  int signal_;
};

}  // namespace gsdem
