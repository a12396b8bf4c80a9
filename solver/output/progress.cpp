#include "output/progress.hpp"

#include <unistd.h>

#include <cstdio>

#include "step/simulation.hpp"

namespace gsdem {

double Progress::elapsed_s() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

void Progress::update(const Simulation& sim, const Sample& s) {
  if (quiet_) return;
  const auto now = std::chrono::steady_clock::now();
  // On a terminal the line is redrawn every second; in a log, a new line every ten seconds.
  const bool tty = isatty(fileno(stderr));
  if (printed_ && now - last_ < std::chrono::seconds(tty ? 1 : 10)) return;
  last_ = now;
  printed_ = true;
  // An estimate, not a bound: the rest of the phases' max_time_s (a squeeze often ends sooner, at
  // its target pressure) at the wall-clock time per simulated second so far (a denser bed steps
  // slower). Before any time has passed there is none.
  double bound_s = 0;
  const auto& phases = sim.scene().phases;
  const std::size_t done = sim.phases_done().size();
  for (std::size_t k = done; k < phases.size(); ++k) bound_s += phases[k].max_time_s;
  if (done < phases.size()) {
    const double phase_start = done ? sim.phases_done().back().end_s : 0.0;
    bound_s -= sim.time_s() - phase_start;
  }
  const double wall = elapsed_s();
  char eta[32] = "ETA ~?";
  if (sim.time_s() > 0 && wall > 0) std::snprintf(eta, sizeof eta, "ETA ~%.0f s", bound_s * wall / sim.time_s());
  std::fprintf(stderr, "%s%-7s t = %.4f s  P_plate = %8.4f MPa  void = %.3f  %5.1f Mpart-steps/s  %s   ",
               tty ? "\r" : "", phase_name(s.phase), s.time_s, s.plate_pressure_Pa * 1e-6, s.void_fraction,
               wall > 0 ? sim.element_count() * sim.steps() / wall * 1e-6 : 0.0, eta);
  if (!tty) std::fprintf(stderr, "\n");
  std::fflush(stderr);
}

void Progress::finish(const Simulation&) {
  if (!quiet_ && printed_ && isatty(fileno(stderr))) std::fprintf(stderr, "\n");
}

}  // namespace gsdem
