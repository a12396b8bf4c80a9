#include "parallel/migration.hpp"

#include <stdexcept>
#include <string>

namespace gsdem {

MigrationCount migrate(Particles& p, const Columns& columns, const Communicator& comm,
                       const std::vector<PerElement>& along) {
  if (columns.ranks() != comm.size())
    throw std::logic_error("migrate: " + std::to_string(columns.ranks()) + " columns for " +
                           std::to_string(comm.size()) + " ranks");
  const std::size_t n = p.size();
  for (const PerElement& a : along)
    if (a.values->size() != n * a.width) throw std::logic_error("migrate: a per-element array of another size");
  // Each leaving element's row: its state, then its entries of `along`.
  std::vector<std::vector<double>> to_rank(comm.size());
  std::vector<int> kept;
  kept.reserve(n);
  MigrationCount count;
  for (std::size_t i = 0; i < n; ++i) {
    const int owner = columns.owner(p.pos[3 * i], p.pos[3 * i + 1]);
    if (owner == comm.rank()) {
      kept.push_back(static_cast<int>(i));
      continue;
    }
    std::vector<double>& row = to_rank[owner];
    p.append_row(i, row);
    for (const PerElement& a : along)
      row.insert(row.end(), a.values->begin() + i * a.width, a.values->begin() + (i + 1) * a.width);
    ++count.sent;
  }
  const std::vector<std::vector<double>> from_rank = comm.exchange(to_rank);
  // The kept ones first, in their order; then the arrivals.
  if (kept.size() != n) {
    std::vector<int> old_of_new = kept;
    p.permute(old_of_new);  // a permutation of the kept ones only: it drops the others
    for (const PerElement& a : along) Particles::permute_array(old_of_new, a.width, *a.values);
  }
  std::size_t row_width = Particles::row_doubles();
  for (const PerElement& a : along) row_width += a.width;
  for (const std::vector<double>& rows : from_rank) {
    if (rows.size() % row_width) throw std::runtime_error("migrate: a damaged message from another rank");
    for (std::size_t at = 0; at < rows.size();) {
      at = p.add_row(rows, at);
      for (const PerElement& a : along) {
        a.values->insert(a.values->end(), rows.begin() + at, rows.begin() + at + a.width);
        at += a.width;
      }
      ++count.received;
    }
  }
  return count;
}

}  // namespace gsdem
