#include "output/progress.hpp"

#include <unistd.h>

#include <cstdio>

#include "step/diagnostics.hpp"
#include "step/simulation.hpp"

namespace gsdem {

std::string human_duration(double s) {
  char text[32];
  if (s < 60) std::snprintf(text, sizeof text, "%.3g s", s);
  else if (s < 3600) std::snprintf(text, sizeof text, "%.3g min", s / 60);
  else if (s < 2 * 86400) std::snprintf(text, sizeof text, "%.2g h", s / 3600);
  else std::snprintf(text, sizeof text, "%.2g days", s / 86400);
  return text;
}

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
  // An estimate, not a bound: the steps the phases are expected to take still (run_estimate.hpp),
  // at this process's wall time per step so far.
  const std::size_t phase = sim.phases_done().size();
  if (expected_.empty()) {
    expected_ = expected_phases(sim.scene(), sim.time_step(), bed_top_m(sim.particles()));
    first_step_ = sim.steps();
  }
  const double phase_start_s = phase ? sim.phases_done().back().end_s : 0.0;
  const double wall = elapsed_s();
  const long stepped = sim.steps() - first_step_;
  char eta[32] = "ETA ~?";
  if (stepped > 0 && wall > 0)
    std::snprintf(eta, sizeof eta, "ETA ~%.0f s", remaining_steps(expected_, phase, sim.time_s() - phase_start_s) * wall / stepped);
  std::fprintf(stderr, "%s%-7s t = %.4f s  P_plate = %8.4f MPa  void = %.3f  %5.1f Mpart-steps/s  %s   ",
               tty ? "\r" : "", phase_name(s.phase), s.time_s, s.plate_pressure_Pa * 1e-6, s.void_fraction,
               wall > 0 ? sim.element_count() * static_cast<double>(stepped) / wall * 1e-6 : 0.0, eta);
  if (!tty) std::fprintf(stderr, "\n");
  std::fflush(stderr);
}

void Progress::finish(const Simulation&) {
  if (!quiet_ && printed_ && isatty(fileno(stderr))) std::fprintf(stderr, "\n");
}

}  // namespace gsdem
