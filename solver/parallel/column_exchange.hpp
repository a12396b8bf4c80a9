// A Simulation's exchange with the other ranks (step/rank_exchange.hpp) over MPI: the flask's
// columns, one per rank (parallel/columns.hpp), the elements' migration between them
// (parallel/migration.hpp) and the ghosts within the largest pair reach (parallel/ghosts.hpp).
#pragma once
#include "parallel/columns.hpp"
#include "parallel/communicator.hpp"
#include "parallel/ghosts.hpp"
#include "step/rank_exchange.hpp"

namespace gsdem {

class ColumnExchange : public RankExchange {
 public:
  // The columns are cut from the whole packing (the same on every rank).
  ColumnExchange(const Communicator& comm, const Columns& columns, double reach_m);

  void keep_own(Particles& whole) const override;
  void migrate(Particles& p, const std::vector<PerElement>& along, std::vector<PairSpring>& springs) override;
  void add_ghosts(Particles& p) override { ghosts_.build(p, columns_, reach_m_, comm_); }
  int ghost_count() const override { return ghosts_.count(); }
  void refresh_ghosts(Particles& p) override { ghosts_.refresh(p, comm_); }
  void sum(std::vector<double>& values) const override { comm_.sum(values); }
  void max(std::vector<double>& values) const override { comm_.max(values); }
  std::vector<double> gather(const std::vector<double>& mine) const override { return comm_.gather_all(mine); }
  std::string first_message(const std::string& mine) const override { return comm_.first_message(mine); }
  double communication_s() const override { return traffic_.wall_s; }
  double bytes_sent() const override { return traffic_.bytes_sent; }
  void save_state(StateWriter& out) const override { out(ghosts_, migrated_); }
  void restore_state(StateReader& in) override { in(ghosts_, migrated_); }

  const Ghosts& ghosts() const { return ghosts_; }
  long migrated() const { return migrated_; }  // elements this rank has sent away so far

 private:
  Traffic traffic_;
  Communicator comm_;  // counting into traffic_
  Columns columns_;
  double reach_m_;
  Ghosts ghosts_;
  long migrated_ = 0;
};

}  // namespace gsdem
