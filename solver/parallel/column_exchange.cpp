#include "parallel/column_exchange.hpp"

#include <omp.h>

#include <algorithm>
#include <numeric>
#include <stdexcept>
#include <string>

#include "parallel/migration.hpp"

namespace gsdem {

ColumnExchange::ColumnExchange(const Communicator& comm, const Columns& columns, double reach_m)
    : comm_(comm.counting(traffic_)), reach_m_(reach_m) {
  saved_.columns = columns;
  if (columns.ranks() != comm.size())
    throw std::logic_error("ColumnExchange: " + std::to_string(columns.ranks()) + " columns for " +
                           std::to_string(comm.size()) + " ranks");
}

void ColumnExchange::keep_own(Particles& whole) const {
  std::vector<int> own;
  for (std::size_t i = 0; i < whole.size(); ++i)
    if (saved_.columns.owner(whole.pos[3 * i], whole.pos[3 * i + 1]) == comm_.rank()) own.push_back(static_cast<int>(i));
  whole.permute(own);
}

void ColumnExchange::migrate(Particles& p, const std::vector<PerElement>& along, std::vector<PairSpring>& springs) {
  saved_.ghosts.drop(p);
  saved_.migrated += gsdem::migrate(p, saved_.columns, comm_, along, &springs).sent;
}

void ColumnExchange::rebalance(const Particles& p, const std::function<std::vector<double>()>& costs, long step,
                               double time_s) {
  if (every_steps_ <= 0) return;
  const auto start_clocks = [&] {
    cpu_at_check_s_ = process_cpu_s();
    communication_cpu_at_check_s_ = traffic_.cpu_s;
  };
  if (!measuring_) {  // the clocks start at this process's first list build
    measuring_ = true;
    start_clocks();
    if (saved_.next_check_step < 0) saved_.next_check_step = step + every_steps_;
    return;
  }
  if (step < saved_.next_check_step) return;
  saved_.next_check_step = step + every_steps_;
  // While one thread waits in an exchange, the rank's other threads wait for it (at the step's
  // barrier, spinning a while): the exchanges' share counts for each.
  const double cpu_s =
      cost_ ? cost_()
            : std::max(0.0, process_cpu_s() - cpu_at_check_s_ -
                                omp_get_max_threads() * (traffic_.cpu_s - communication_cpu_at_check_s_));
  const int own = static_cast<int>(p.size()) - ghost_count();
  const std::vector<double> cpus_s = comm_.gather_all(cpu_s);
  const long elements = comm_.sum(static_cast<long>(own));
  double mean = 0, slowest = 0;
  for (double c : cpus_s) {
    mean += c / cpus_s.size();
    slowest = std::max(slowest, c);
  }
  if (mean > 0 && slowest > (1 + kRebalanceAbove) * mean && elements > 0) {
    // Each rank's pace: the step cost of its elements per second. A rank without elements (or
    // without time) has none measured, and is taken at the others' mean pace.
    const std::vector<double> cost_of = costs();
    const std::vector<double> stepped = comm_.gather_all(std::accumulate(cost_of.begin(), cost_of.end(), 0.0));
    std::vector<double> pace(cpus_s.size(), 0.0);
    double paces = 0;
    int measured = 0;
    for (std::size_t r = 0; r < pace.size(); ++r)
      if (stepped[r] > 0 && cpus_s[r] > 0) {
        pace[r] = stepped[r] / cpus_s[r];
        paces += pace[r];
        ++measured;
      }
    for (double& v : pace)
      if (v == 0) v = measured ? paces / measured : 1.0;
    // The elements whose ids are multiples of `every` stand for all (the cut needs their
    // distribution, not every element).
    constexpr long kSampled = 1 << 16;
    const long every = std::max(1L, (elements + kSampled - 1) / kSampled);
    std::vector<double> mine;
    for (int i = 0; i < own; ++i)
      if (p.id[i] % every == 0)
        mine.insert(mine.end(), {p.pos[3 * i], p.pos[3 * i + 1], static_cast<double>(p.id[i]), cost_of[i] * every});
    const std::vector<double> all = comm_.gather_all(mine);
    std::vector<double> pos, weights;
    std::vector<std::int64_t> ids;
    for (std::size_t at = 0; at + 4 <= all.size(); at += 4) {
      pos.insert(pos.end(), {all[at], all[at + 1], 0.0});
      ids.push_back(static_cast<std::int64_t>(all[at + 2]));
      weights.push_back(all[at + 3]);
    }
    saved_.columns = Columns(pos, ids, comm_.size(), weights, pace);
    saved_.rebalances.push_back({step, time_s, slowest / mean});
  }
  start_clocks();
}

void SavedColumn::cannot_step() {
  throw std::logic_error("a rank's saved column read alone is for taking up its elements, not for stepping");
}

}  // namespace gsdem
