#include "step/time_step.hpp"

#include <limits>
#include <sstream>

#include "scene/scene_error.hpp"

namespace gsdem {

TimeStepInfo resolve_time_step(const Scene& s, const ContactTable& t) {
  TimeStepInfo info{};
  info.contact_time_s = min_contact_time_s(t);
  info.critical_s = critical_time_step_s(t);
  info.stable_limit_s = s.dt_limit_single_contact
                            ? info.critical_s
                            : std::min(info.critical_s, kStableFractionOfContactTime * info.contact_time_s);
  info.dt_s = s.dt_s ? *s.dt_s : s.dt_fraction * info.contact_time_s;
  info.max_dt_s = info.dt_s;
  if (s.dt_adaptive) {
    // The longest step: the same fraction of the shortest shell contact time (a contact starts on
    // its shell), within the stable limit of the cores.
    double shortest_shell_s = std::numeric_limits<double>::infinity();
    for (const PairContactTime& c : pair_contact_times(t)) shortest_shell_s = std::min(shortest_shell_s, c.shell_s);
    info.adaptive = true;
    info.fraction = s.dt_fraction;
    info.max_dt_s = std::min(s.dt_fraction * shortest_shell_s, info.stable_limit_s);
  }
  if (info.dt_s > info.stable_limit_s) {
    std::ostringstream m;
    m << "scene '" << s.source << "': time_step: dt = " << info.dt_s << " s is " << info.dt_s / info.contact_time_s
      << " of the shortest contact time " << info.contact_time_s << " s, above the stable limit "
      << info.stable_limit_s / info.contact_time_s << " (" << info.stable_limit_s << " s)";
    if (s.dt_limit_single_contact)
      m << " of a single contact";
    else
      m << ": dense beds under load gain energy beyond it (a single contact's limit, "
        << info.critical_s / info.contact_time_s << ", applies with time_step.limit: single_contact)";
    m << "; use at most fraction_of_contact_time: " << info.stable_limit_s / info.contact_time_s
      << " or dt_s: " << info.stable_limit_s;
    throw SceneError(m.str());
  }
  const auto num = [](double v) {
    std::ostringstream m;
    m << v;
    return m.str();
  };
  if (!(info.dt_s > 0))
    throw SceneError("scene '" + s.source + "': time_step: dt = " + num(info.dt_s) + " s (contact time " +
                     num(info.contact_time_s) + " s): must be positive");
  const double max_time_s = phases_max_time_s(s);
  const auto bound = [&](double count, double limit, const std::string& key, const std::string& what) {
    if (!(count <= limit)) {
      std::ostringstream m;
      m << "scene '" << s.source << "': " << key << ": " << max_time_s << " s of phases (their max_time_s) make "
        << count << " " << what << ", more than the " << limit << " a run may have";
      throw SceneError(m.str());
    }
  };
  bound(max_time_s / info.dt_s, kMaxSteps, "time_step", "time steps of " + num(info.dt_s) + " s");
  bound(max_time_s / s.output_every_s, kMaxSnapshots, "output.every_s", "snapshots");
  bound(max_time_s / s.history_every_s, kMaxHistoryRows, "output.history_every_s", "history rows");
  if (s.checkpoint_every_s > 0)
    bound(max_time_s / s.checkpoint_every_s, kMaxCheckpoints, "output.checkpoint_every_s", "checkpoints");
  return info;
}

}  // namespace gsdem
