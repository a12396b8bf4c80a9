#include "step/guards.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace gsdem {

namespace {
[[noreturn]] void fail(const Particles& p, std::size_t i, long step, double time_s, const std::string& what) {
  std::ostringstream m;
  m.precision(6);
  m << "the run became unphysical at step " << step << ", t = " << time_s << " s: element " << p.id[i] << " (class "
    << p.cls[i] << ") at (" << p.pos[3 * i] << ", " << p.pos[3 * i + 1] << ", " << p.pos[3 * i + 2]
    << ") m, velocity (" << p.vel[3 * i] << ", " << p.vel[3 * i + 1] << ", " << p.vel[3 * i + 2] << ") m/s: " << what
    << ". A time step too large for the stiffest contact, two elements placed at one point, or input values far outside their physical range lead here";
  throw StateError(m.str());
}
}  // namespace

void check_state(const Particles& p, const Flask& flask, const Plate& plate, long step, double time_s, double dt_s,
                 double max_travel_m) {
  const double max_speed2 = (max_travel_m / dt_s) * (max_travel_m / dt_s);
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double* x = &p.pos[3 * i];
    const double* v = &p.vel[3 * i];
    if (!(std::isfinite(x[0]) && std::isfinite(x[1]) && std::isfinite(x[2])))
      fail(p, i, step, time_s, "its position is not finite");
    if (!(std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2])))
      fail(p, i, step, time_s, "its velocity is not finite");
    const double R = p.radius[i];
    if (x[2] < -R) fail(p, i, step, time_s, "it is below the bottom (z < -R)");
    if (std::hypot(x[0], x[1]) > flask.radius_m + R) fail(p, i, step, time_s, "it is outside the flask's side wall");
    if (plate.present && x[2] > plate.z_m + R) fail(p, i, step, time_s, "it is above the squeeze plate");
    if (x[2] > flask.height_m + R) fail(p, i, step, time_s, "it has left the flask over its top");
    const double speed2 = v[0] * v[0] + v[1] * v[1] + v[2] * v[2];
    if (speed2 > max_speed2) {
      std::ostringstream m;
      m << "it moves " << std::sqrt(speed2) * dt_s << " m per step of " << dt_s << " s, more than "
        << max_travel_m << " m (guards.max_shell_per_step of the thinnest shell): the time step cannot resolve its contacts";
      fail(p, i, step, time_s, m.str());
    }
  }
}

double max_travel_per_step_m(const Particles& p, const GuardLimits& limits) {
  double thinnest = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < p.size(); ++i) thinnest = std::min(thinnest, p.radius[i] - p.core_radius[i]);
  // Elements without a shell (core_ratio 1): their radius stands in.
  if (!(thinnest > 0))
    for (std::size_t i = 0; i < p.size(); ++i) thinnest = std::min(thinnest, p.radius[i]);
  return limits.max_shell_per_step * thinnest;
}

std::string core_interpenetration_message(const Particles& p, int i, int j, double interpenetration, double limit,
                                          long step, double time_s) {
  std::ostringstream m;
  m.precision(6);
  const auto element = [&](int k) {
    m << "element " << p.id[k] << " (class " << p.cls[k] << ", core radius " << p.core_radius[k] << " m) at ("
      << p.pos[3 * k] << ", " << p.pos[3 * k + 1] << ", " << p.pos[3 * k + 2] << ") m";
  };
  m << "cores pass through each other at step " << step << ", t = " << time_s << " s: ";
  element(i);
  m << " and ";
  element(j);
  m << " overlap by " << interpenetration << " of the smaller core radius, more than guards.max_core_interpenetration = "
    << limit << ". The cores' stiffness cannot carry this load: a lower plate pressure or stiffer cores "
    "(sand.core_stiffness_coeff, with table: identified); guards.on_core_interpenetration: warn runs on";
  return m.str();
}

}  // namespace gsdem
