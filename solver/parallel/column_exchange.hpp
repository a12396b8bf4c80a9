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
  void add_ghosts(Particles& p) override { saved_.ghosts.build(p, columns_, reach_m_, comm_); }
  int ghost_count() const override { return saved_.ghosts.count(); }
  void refresh_ghosts(Particles& p) override { saved_.ghosts.refresh(p, comm_); }
  void sum(std::vector<double>& values) const override { comm_.sum(values); }
  void max(std::vector<double>& values) const override { comm_.max(values); }
  std::vector<double> gather(const std::vector<double>& mine) const override { return comm_.gather_all(mine); }
  std::string first_message(const std::string& mine) const override { return comm_.first_message(mine); }
  double communication_s() const override { return traffic_.wall_s; }
  double bytes_sent() const override { return traffic_.bytes_sent; }
  void save_state(StateWriter& out) const override { out(saved_); }
  void restore_state(StateReader& in) override { in(saved_); }

  const Ghosts& ghosts() const { return saved_.ghosts; }
  long migrated() const { return saved_.migrated; }  // elements this rank has sent away so far

  // What a rank's checkpoint keeps of its exchange.
  struct Saved {
    Ghosts ghosts;
    long migrated = 0;
    template <class Archive>
    void archive(Archive& a) {
      a(ghosts, migrated);
    }
  };

 private:
  Traffic traffic_;
  Communicator comm_;  // counting into traffic_
  Columns columns_;
  double reach_m_;
  Saved saved_;  // the ghosts' lists, the migrated count
};

// One rank's column as its checkpoint saved it, read alone, without the other ranks: what a run
// continued on another rank count (or in one process) reads each old rank's state with. It knows
// which of the saved elements were ghosts; its sums and maxima are over itself, and it cannot step.
class SavedColumn : public RankExchange {
 public:
  void keep_own(Particles&) const override { cannot_step(); }
  void migrate(Particles&, const std::vector<PerElement>&, std::vector<PairSpring>&) override { cannot_step(); }
  void add_ghosts(Particles&) override { cannot_step(); }
  int ghost_count() const override { return saved_.ghosts.count(); }
  void refresh_ghosts(Particles&) override { cannot_step(); }
  void sum(std::vector<double>&) const override {}
  void max(std::vector<double>&) const override {}
  std::vector<double> gather(const std::vector<double>& mine) const override { return mine; }
  std::string first_message(const std::string& mine) const override { return mine; }
  double communication_s() const override { return 0; }
  double bytes_sent() const override { return 0; }
  void save_state(StateWriter&) const override { cannot_step(); }
  void restore_state(StateReader& in) override { in(saved_); }

 private:
  [[noreturn]] static void cannot_step();
  ColumnExchange::Saved saved_;
};

}  // namespace gsdem
