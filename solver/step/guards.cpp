#include "step/guards.hpp"

#include <cmath>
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

void check_state(const Particles& p, const Flask& flask, const Plate& plate, long step, double time_s) {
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
  }
}

}  // namespace gsdem
