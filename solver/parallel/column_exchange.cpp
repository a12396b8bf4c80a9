#include "parallel/column_exchange.hpp"

#include <stdexcept>
#include <string>

#include "parallel/migration.hpp"

namespace gsdem {

ColumnExchange::ColumnExchange(const Communicator& comm, const Columns& columns, double reach_m)
    : comm_(comm.counting(traffic_)), columns_(columns), reach_m_(reach_m) {
  if (columns.ranks() != comm.size())
    throw std::logic_error("ColumnExchange: " + std::to_string(columns.ranks()) + " columns for " +
                           std::to_string(comm.size()) + " ranks");
}

void ColumnExchange::keep_own(Particles& whole) const {
  std::vector<int> own;
  for (std::size_t i = 0; i < whole.size(); ++i)
    if (columns_.owner(whole.pos[3 * i], whole.pos[3 * i + 1]) == comm_.rank()) own.push_back(static_cast<int>(i));
  whole.permute(own);
}

void ColumnExchange::migrate(Particles& p, const std::vector<PerElement>& along, std::vector<PairSpring>& springs) {
  saved_.ghosts.drop(p);
  saved_.migrated += gsdem::migrate(p, columns_, comm_, along, &springs).sent;
}

void SavedColumn::cannot_step() {
  throw std::logic_error("a rank's saved column read alone is for taking up its elements, not for stepping");
}

}  // namespace gsdem
