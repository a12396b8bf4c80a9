#include "step/guards.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace gsdem {

namespace {
// "element 12 (class 3, core radius 0.0012 m) at (x, y, z) m": how every guard names an element.
std::ostream& element(std::ostream& m, const Particles& p, std::size_t k, bool with_core = false) {
  m << "element " << p.id[k] << " (class " << p.cls[k];
  if (with_core) m << ", core radius " << p.core_radius[k] << " m";
  return m << ") at (" << p.pos[3 * k] << ", " << p.pos[3 * k + 1] << ", " << p.pos[3 * k + 2] << ") m";
}

[[noreturn]] void fail(const Particles& p, std::size_t i, long step, double time_s, const std::string& what) {
  std::ostringstream m;
  m.precision(6);
  m << "the run became unphysical at step " << step << ", t = " << time_s << " s: ";
  element(m, p, i) << ", velocity (" << p.vel[3 * i] << ", " << p.vel[3 * i + 1] << ", " << p.vel[3 * i + 2] << ") m/s: " << what
    << ". A time step too large for the stiffest contact, two elements placed at one point, or input values far outside their physical range lead here";
  throw StateError(m.str());
}
constexpr const char* kCoreAdvice =
    "The cores' stiffness cannot carry this load: a lower plate pressure or stiffer cores (sand.core_stiffness_coeff, "
    "with table: identified); guards.on_core_interpenetration: warn runs on";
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
    if (!inside_footprint(flask, x[0], x[1], -R)) fail(p, i, step, time_s, "it is outside the flask's side wall");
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
  m << "cores pass through each other at step " << step << ", t = " << time_s << " s: ";
  element(m, p, i, true) << " and ";
  element(m, p, j, true) << " overlap by " << interpenetration
                         << " of the smaller core radius, more than guards.max_core_interpenetration = " << limit
                         << ". " << kCoreAdvice;
  return m.str();
}

WallCoreDepth deepest_core_in_wall(const Particles& p, const WallTable& walls, const std::vector<MeshWall>& meshes) {
  WallCoreDepth d;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (!(p.core_radius[i] > 0)) continue;
    const Eigen::Vector3d x = p.x(i);
    // The core is inside by core_radius - the centre's distance from the wall.
    const auto consider = [&](double distance_m, WallRole role) {
      const double depth = (p.core_radius[i] - distance_m) / p.core_radius[i];
      if (depth > d.depth) d = {depth, static_cast<int>(i), role};
    };
    for (const AnalyticWall& w : walls.walls)
      if (w.present) consider(p.radius[i] - wall_contact(w, x, p.radius[i]).delta, w.role);
    for (const MeshWall& m : meshes) {
      if (!m.present) continue;
      MeshContact c[kMeshSlots];
      const int n = m.contacts(x, p.core_radius[i], c, kMeshSlots);
      for (int k = 0; k < n; ++k) consider(c[k].distance_m, WallRole::kPattern);
    }
  }
  return d;
}

std::string core_in_wall_message(const Particles& p, const WallCoreDepth& d, double limit, long step, double time_s) {
  std::ostringstream m;
  m.precision(6);
  m << "a core passes into a wall at step " << step << ", t = " << time_s << " s: the core of ";
  element(m, p, d.element, true) << " is " << d.depth << " of its radius inside " << wall_role_name(d.wall)
                                 << ", more than guards.max_core_interpenetration = " << limit << ". " << kCoreAdvice;
  return m.str();
}

}  // namespace gsdem
