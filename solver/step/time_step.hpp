// The time step: fixed, or adaptive to the stiffest slope the contacts are on.
//
// A fixed step is a fraction of the shortest contact time of the scene, pi sqrt(m_eff / k_core)
// of its stiffest pair: the core slope, which only a contact with both shells flat is on. The
// Hard-Core/Soft-Shell shell slope is about 5x softer (k_c / k_s of the paper's Table 2), so a
// contact on it lasts sqrt(5) ~ 2.2x longer; the fill and most of the squeeze touch no core.
// The adaptive step (time_step.adaptive) keeps the same fraction of the contact time of the
// stiffest slope *in reach*: each step, every contact's slope at its overlap plus what it will
// close in kLookAheadSteps steps at its present approach speed, as omega^2 = k / m_eff; the next
// step is fraction x pi / omega of the largest. So a contact reaching its core finds the core's
// step already in use, and a step is never longer than the shells' (a new contact starts on its
// shell) nor than the dense beds' stable limit of the core (kStableFractionOfContactTime); nor
// than lets the fastest element travel half of what the speed guard allows (guards.hpp).
// docs/accuracy.md measures what it saves and what it costs.
#pragma once
#include <algorithm>
#include <cmath>

#include "contact/contact_table.hpp"
#include "scene/scene.hpp"

namespace gsdem {

// The largest stable time step on the hardest beds, as a fraction of the shortest contact time:
// dense #650 and silica beds held at 0.98 MPa run stable at 0.25 t_c and gain energy from 0.27 t_c
// (bench/stability_limit.md), well below a single contact's limit of about 0.49 t_c.
constexpr double kStableFractionOfContactTime = 0.25;

// How far ahead the adaptive step looks: a contact counts as on its next slope this many of the
// longest steps before it gets there at its present approach speed (ForceContext::look_ahead_s).
constexpr double kLookAheadSteps = 2;

struct TimeStepInfo {
  double contact_time_s;     // shortest contact time, pi sqrt(m_eff / k_core)
  double critical_s;         // a single contact's stability limit, (2 / omega)(sqrt(1 + zeta^2) - zeta)
  double stable_limit_s;     // what a run may use: the smaller of critical_s and the dense beds' limit
  double dt_s;               // the fixed step; adaptive: the shortest it takes (every core in reach)
  bool adaptive = false;
  double fraction = 0;       // adaptive: of the contact time of the stiffest slope in reach
  double max_dt_s;           // adaptive: the longest (shells only); fixed: dt_s
};

// Derives the time step from the scene (absolute, or a fraction of the contact time) and refuses
// one above the stability limit, and a run of more steps, snapshots or history rows than the bounds
// of scene.hpp (SceneError naming the key).
TimeStepInfo resolve_time_step(const Scene& s, const ContactTable& t);

// The adaptive step also keeps the fastest element's travel per step within this share of what
// the speed guard allows (guards.max_shell_per_step of the thinnest shell): an element squeezed
// out of a pinch between two cores leaves at tens of m/s, and its next contacts must be resolved
// too. It may then go below the cores' step, down to kShortestAdaptiveShare of it (beyond, the
// guard stops the run).
constexpr double kSpeedShareOfGuard = 0.5;
constexpr double kShortestAdaptiveShare = 0.1;

// The shortest step a run takes: the fixed one, or the adaptive one's floor for fast elements.
inline double shortest_dt_s(const TimeStepInfo& t) { return t.adaptive ? kShortestAdaptiveShare * t.dt_s : t.dt_s; }

// The next step: fixed, or the adaptive fraction of pi / sqrt(max_omega2), the largest omega^2
// in reach over all contacts (0: none), within [dt_s, max_dt_s]; and no longer than the fastest
// element (max_speed_m_per_s) may take to travel kSpeedShareOfGuard of max_travel_m.
inline double next_dt_s(const TimeStepInfo& t, double max_omega2, double max_speed_m_per_s, double max_travel_m) {
  if (!t.adaptive) return t.dt_s;
  const double contacts_s = max_omega2 > 0 ? std::clamp(t.fraction * M_PI / std::sqrt(max_omega2), t.dt_s, t.max_dt_s)
                                           : t.max_dt_s;
  if (!(max_speed_m_per_s * contacts_s > kSpeedShareOfGuard * max_travel_m)) return contacts_s;
  return std::max(kSpeedShareOfGuard * max_travel_m / max_speed_m_per_s, shortest_dt_s(t));
}

}  // namespace gsdem
