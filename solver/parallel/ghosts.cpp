#include "parallel/ghosts.hpp"

#include <stdexcept>
#include <string>

namespace gsdem {

void Ghosts::build(Particles& p, const Columns& columns, double reach_m, const Communicator& comm) {
  if (columns.ranks() != comm.size())
    throw std::logic_error("Ghosts::build: " + std::to_string(columns.ranks()) + " columns for " +
                           std::to_string(comm.size()) + " ranks");
  owned_ = static_cast<int>(p.size());
  send_.assign(comm.size(), {});
  // Only the columns within reach of this one can want its elements, or have elements it wants.
  partners_ = columns.neighbours(comm.rank(), reach_m);
  std::vector<std::vector<double>> to_rank(comm.size());
  for (int i = 0; i < owned_; ++i)
    for (int r : partners_)
      if (columns.column(r).distance_m(p.pos[3 * i], p.pos[3 * i + 1]) < reach_m) {
        send_[r].push_back(i);
        p.append_row(i, to_rank[r]);
      }
  const std::vector<std::vector<double>> from_rank = comm.exchange(to_rank, partners_);
  for (const std::vector<double>& rows : from_rank) {
    if (rows.size() % Particles::row_doubles()) throw std::runtime_error("Ghosts::build: a damaged message");
    for (std::size_t at = 0; at < rows.size();) at = p.add_row(rows, at);
  }
  count_ = static_cast<int>(p.size()) - owned_;
}

void Ghosts::refresh(Particles& p, const Communicator& comm) const {
  if (p.size() != static_cast<std::size_t>(owned_ + count_))
    throw std::logic_error("Ghosts::refresh: the elements changed since the ghosts were built");
  std::vector<std::vector<double>> to_rank(comm.size());
  for (int r = 0; r < comm.size(); ++r) {
    std::vector<double>& m = to_rank[r];
    m.reserve(send_[r].size() * kRefreshDoubles);
    for (int i : send_[r])
      for (const std::vector<double>* a : {&p.pos, &p.vel, &p.omega}) m.insert(m.end(), a->begin() + 3 * i, a->begin() + 3 * i + 3);
  }
  const std::vector<std::vector<double>> from_rank = comm.exchange(to_rank, partners_);
  // The ghosts are in the order they came in at the build: by rank, each in its sender's order.
  std::size_t g = owned_;
  for (const std::vector<double>& m : from_rank)
    for (std::size_t at = 0; at < m.size(); at += kRefreshDoubles, ++g)
      for (int c = 0; c < 3; ++c) {
        p.pos[3 * g + c] = m[at + c];
        p.vel[3 * g + c] = m[at + 3 + c];
        p.omega[3 * g + c] = m[at + 6 + c];
      }
  if (g != p.size()) throw std::runtime_error("Ghosts::refresh: another count of ghosts than at the build");
}

long Ghosts::sent_per_refresh() const {
  long n = 0;
  for (const std::vector<int>& s : send_) n += static_cast<long>(s.size());
  return n;
}

}  // namespace gsdem
