// What a Simulation that steps one rank's column of a run on several asks of the other ranks. The
// step defines it and the parallel stage implements it over MPI (parallel/column_exchange.hpp);
// a Simulation without one is the whole run, on one process.
//
// A rank holds its own elements first and its ghosts (copies of the others' within reach) after
// them. At each neighbour list build its own elements that left its column move to their new
// ranks with their state, their springs with the walls (`along`) and their contacts' springs
// (keyed by element ids); then the ghosts are made again. Between builds, only the ghosts' motion
// is refreshed, once a step.
#pragma once
#include <Eigen/Geometry>
#include <functional>
#include <string>
#include <vector>

#include "step/neighbours.hpp"
#include "step/particles.hpp"
#include "step/state_archive.hpp"

namespace gsdem {

// A per-element array that travels with its elements (the springs an element has with the walls):
// `width` doubles per element, in the elements' order.
struct PerElement {
  std::vector<double>* values;
  int width;
};

// A move of the columns' faces to even out the ranks' stepping times (ColumnExchange).
struct Rebalance {
  long step = 0;
  double time_s = 0;
  double slowest_over_mean = 0;  // the slowest rank's stepping time over the mean, before
};

class RankExchange {
 public:
  virtual ~RankExchange() = default;
  // The elements of a whole packing (every rank holds the same) that this rank's column owns.
  virtual void keep_own(Particles& whole) const = 0;
  // At a neighbour list build: drops p's ghosts, sends the own elements that left the column to
  // their ranks with their entries of `along` and the springs in `springs` that they are in, and
  // takes those sent here (springs merged, sorted).
  virtual void migrate(Particles& p, const std::vector<PerElement>& along, std::vector<PairSpring>& springs) = 0;
  // At a neighbour list build, before migrate (every rank at the same step): may move the columns'
  // faces, so that the ranks' stepping times even out once the elements have migrated. `costs`
  // gives what stepping each own element costs (step_costs: called only when the faces move, never
  // at this process's first build, whose list may not be built yet).
  virtual void rebalance(const Particles& p, const std::function<std::vector<double>()>& costs, long step,
                         double time_s) = 0;
  virtual std::vector<Rebalance> rebalances() const = 0;  // those made so far
  // This rank's column in the cross-section (x and y, m; the outer faces infinite), which holds its
  // own elements once they have migrated. What of a pattern the rank can meet lies near it.
  virtual Eigen::AlignedBox2d column_xy_m() const = 0;
  // Appends the ghosts to p's own elements, as the other ranks hold them now.
  virtual void add_ghosts(Particles& p) = 0;
  // How many ghosts follow the own elements now (0 between migrate and add_ghosts).
  virtual int ghost_count() const = 0;
  // The ghosts' position, velocity and spin from their owners, as they are now.
  virtual void refresh_ghosts(Particles& p) = 0;
  // Over the ranks, element by element, every rank getting the result: sums in rank order (the
  // same in every run) and maxima.
  virtual void sum(std::vector<double>& values) const = 0;
  virtual void max(std::vector<double>& values) const = 0;
  // Every rank's values, one after the other in rank order (any length each).
  virtual std::vector<double> gather(const std::vector<double>& mine) const = 0;

  // What a check found on any rank, agreed by all: the first rank's message (in rank order) that is
  // not empty, or empty when none found anything. Every rank calls it at the same point, so that a
  // guard that fires on one rank stops them all, with the message of the rank that saw it.
  virtual std::string first_message(const std::string& mine) const = 0;
  // What the exchanges have cost this rank so far: wall-clock time in them (waiting for the
  // slower ranks included) and the bytes it sent.
  virtual double communication_s() const = 0;
  virtual double bytes_sent() const = 0;
  // The exchange's own state, for a checkpoint of the rank (the ghosts' lists: the refreshes
  // between two builds send the elements the last build chose).
  virtual void save_state(StateWriter& out) const = 0;
  virtual void restore_state(StateReader& in) = 0;
};

// A rank's own elements: the first of p, its ghosts after them (all of p without `ranks`).
inline int own_elements(const Particles& p, const RankExchange* ranks) {
  return static_cast<int>(p.size()) - (ranks ? ranks->ghost_count() : 0);
}

}  // namespace gsdem
