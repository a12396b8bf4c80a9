// A Simulation's exchange with the other ranks (step/rank_exchange.hpp) over MPI: the flask's
// columns, one per rank (parallel/columns.hpp), the elements' migration between them
// (parallel/migration.hpp) and the ghosts within the largest pair reach (parallel/ghosts.hpp).
#pragma once
#include <functional>

#include "parallel/columns.hpp"
#include "parallel/communicator.hpp"
#include "parallel/ghosts.hpp"
#include "step/rank_exchange.hpp"

namespace gsdem {

class ColumnExchange : public RankExchange {
 public:
  // The columns are cut from the whole packing (the same on every rank).
  ColumnExchange(const Communicator& comm, const Columns& columns, double reach_m);

  // Rebalancing (gsdem run --rebalance), off unless asked for: every `every_steps` steps, at the
  // next list build, the ranks compare the CPU time their steps took since the last check (the
  // process's, less what its threads spent in the exchanges, where MPI polls while it waits);
  // when the largest is more than kRebalanceAbove over the mean, the columns are cut again. Each
  // element weighs its step cost (step_costs: its contacts), which goes with it to its new rank,
  // and each rank's column takes a share of the whole cost in proportion to the rank's pace: the
  // cost it stepped per second of CPU time since the last check. So a column of costlier elements
  // is narrowed and a slower rank (an older node) gets less to do, both at once, and columns that
  // are even already stay as they are. CPU time, not wall-clock time: a rank whose core is shared
  // with another process (time-sliced) steps as fast while it runs, and giving it fewer elements
  // would not make the others wait less for it. A run's decomposition, and so its round-off, then
  // depends on the machine's timing: it no longer repeats itself bit for bit.
  static constexpr double kRebalanceAbove = 0.1;
  void rebalance_every(long every_steps) {
    every_steps_ = every_steps;
    traffic_.count_cpu = every_steps > 0;
  }
  // The cost of this rank's steps since the last check from `cost` instead of the clock (tests).
  void rebalance_by(std::function<double()> cost) { cost_ = std::move(cost); }
  void rebalance(const Particles& p, const std::function<std::vector<double>()>& costs, long step,
                 double time_s) override;
  std::vector<Rebalance> rebalances() const override { return saved_.rebalances; }
  const Columns& columns() const { return saved_.columns; }

  void keep_own(Particles& whole) const override;
  void migrate(Particles& p, const std::vector<PerElement>& along, std::vector<PairSpring>& springs) override;
  Eigen::AlignedBox2d column_xy_m() const override { return saved_.columns.column(comm_.rank()).xy_m(); }
  void add_ghosts(Particles& p) override { saved_.ghosts.build(p, saved_.columns, reach_m_, comm_); }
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
    Columns columns;
    long next_check_step = -1;  // of the balance (-1: at the first list build, the clocks start)
    std::vector<Rebalance> rebalances;
    template <class Archive>
    void archive(Archive& a) {
      a(ghosts, migrated, columns, next_check_step, rebalances);
    }
  };

 private:
  Traffic traffic_;
  Communicator comm_;  // counting into traffic_
  double reach_m_;
  Saved saved_;
  long every_steps_ = 0;
  std::function<double()> cost_;
  bool measuring_ = false;  // since the last check (or this process's first list build)
  double cpu_at_check_s_ = 0, communication_cpu_at_check_s_ = 0;
};

// One rank's column as its checkpoint saved it, read alone, without the other ranks: what a run
// continued on another rank count (or in one process) reads each old rank's state with. It knows
// which of the saved elements were ghosts; its sums and maxima are over itself, and it cannot step.
class SavedColumn : public RankExchange {
 public:
  void rebalance(const Particles&, const std::function<std::vector<double>()>&, long, double) override {
    cannot_step();
  }
  std::vector<Rebalance> rebalances() const override { return saved_.rebalances; }
  void keep_own(Particles&) const override { cannot_step(); }
  void migrate(Particles&, const std::vector<PerElement>&, std::vector<PairSpring>&) override { cannot_step(); }
  Eigen::AlignedBox2d column_xy_m() const override { cannot_step(); }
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
