#include "parallel/column_exchange.hpp"

#include <omp.h>

#include <algorithm>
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

void ColumnExchange::rebalance(const Particles& p, long step, double time_s) {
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
  const double cost =
      cost_ ? cost_()
            : std::max(0.0, process_cpu_s() - cpu_at_check_s_ -
                                omp_get_max_threads() * (traffic_.cpu_s - communication_cpu_at_check_s_));
  const int own = static_cast<int>(p.size()) - ghost_count();
  const std::vector<double> costs = comm_.gather_all(cost);
  const long elements = comm_.sum(static_cast<long>(own));
  double mean = 0, slowest = 0;
  for (double c : costs) {
    mean += c / costs.size();
    slowest = std::max(slowest, c);
  }
  if (mean > 0 && slowest > (1 + kRebalanceAbove) * mean && elements > 0) {
    // Each element weighs its rank's time per element; the elements whose ids are multiples of
    // `every` stand for all (the cut needs their distribution, not every element).
    constexpr long kSampled = 1 << 16;
    const long every = std::max(1L, (elements + kSampled - 1) / kSampled);
    const double weight = cost / std::max(1, own) * every;
    std::vector<double> mine;
    for (int i = 0; i < own; ++i)
      if (p.id[i] % every == 0) mine.insert(mine.end(), {p.pos[3 * i], p.pos[3 * i + 1], static_cast<double>(p.id[i]), weight});
    const std::vector<double> all = comm_.gather_all(mine);
    std::vector<double> pos, weights;
    std::vector<std::int64_t> ids;
    for (std::size_t at = 0; at + 4 <= all.size(); at += 4) {
      pos.insert(pos.end(), {all[at], all[at + 1], 0.0});
      ids.push_back(static_cast<std::int64_t>(all[at + 2]));
      weights.push_back(all[at + 3]);
    }
    saved_.columns = Columns(pos, ids, comm_.size(), weights);
    saved_.rebalances.push_back({step, time_s, slowest / mean});
  }
  start_clocks();
}

void SavedColumn::cannot_step() {
  throw std::logic_error("a rank's saved column read alone is for taking up its elements, not for stepping");
}

}  // namespace gsdem
