#include "parallel/migration.hpp"

#include <algorithm>
#include <stdexcept>
#include <unordered_map>
#include <string>

namespace gsdem {

namespace {
constexpr int kSpringDoubles = 2 + PairSpring::kDoubles;  // the two ids, the spring

// The springs that the leaving elements (id -> new rank) are in, to their new ranks; merged with
// those that come from the others.
void send_springs(std::vector<PairSpring>& springs, const std::unordered_map<std::int64_t, int>& leaving,
                  const Communicator& comm) {
  std::vector<std::vector<double>> to_rank(comm.size());
  auto send = [&](const PairSpring& s, int rank) {
    std::vector<double>& m = to_rank[rank];
    m.push_back(static_cast<double>(s.first));
    m.push_back(static_cast<double>(s.second));
    m.insert(m.end(), s.spring.begin(), s.spring.end());
  };
  for (const PairSpring& s : springs) {
    const auto a = leaving.find(s.first), b = leaving.find(s.second);
    if (a != leaving.end()) send(s, a->second);
    if (b != leaving.end() && (a == leaving.end() || b->second != a->second)) send(s, b->second);
  }
  const std::vector<std::vector<double>> from_rank = comm.exchange(to_rank);
  const std::size_t own = springs.size();
  for (const std::vector<double>& m : from_rank) {
    if (m.size() % kSpringDoubles) throw std::runtime_error("migrate: a damaged message from another rank");
    for (std::size_t at = 0; at < m.size(); at += kSpringDoubles) {
      PairSpring s{static_cast<std::int64_t>(m[at]), static_cast<std::int64_t>(m[at + 1]), {}};
      std::copy_n(m.begin() + at + 2, PairSpring::kDoubles, s.spring.begin());
      springs.push_back(s);
    }
  }
  if (springs.size() == own) return;
  // This rank's first among equal keys: the stable sort keeps them ahead, unique keeps the first.
  std::stable_sort(springs.begin(), springs.end());
  springs.erase(std::unique(springs.begin(), springs.end(), PairSpring::same_pair), springs.end());
}
}  // namespace

MigrationCount migrate(Particles& p, const Columns& columns, const Communicator& comm,
                       const std::vector<PerElement>& along, std::vector<PairSpring>* springs) {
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
  std::unordered_map<std::int64_t, int> leaving;  // id -> its new rank
  MigrationCount count;
  for (std::size_t i = 0; i < n; ++i) {
    const int owner = columns.owner(p.pos[3 * i], p.pos[3 * i + 1]);
    if (owner == comm.rank()) {
      kept.push_back(static_cast<int>(i));
      continue;
    }
    leaving.emplace(p.id[i], owner);
    std::vector<double>& row = to_rank[owner];
    p.append_row(i, row);
    for (const PerElement& a : along)
      row.insert(row.end(), a.values->begin() + i * a.width, a.values->begin() + (i + 1) * a.width);
    ++count.sent;
  }
  const std::vector<std::vector<double>> from_rank = comm.exchange(to_rank);
  if (springs) send_springs(*springs, leaving, comm);
  // The kept ones first, in their order; then the arrivals.
  if (kept.size() != n) {
    p.permute(kept);  // a permutation of the kept ones only: it drops the others
    for (const PerElement& a : along) Particles::permute_array(kept, a.width, *a.values);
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
