// Ghosts: each rank's copies of the other columns' elements within the largest pair reach of its
// column (parallel/columns.hpp), appended after its own elements, so the pairs that cross a column
// face are found and evaluated on both sides. They are made at each neighbour list build (after the
// migration) and their motion refreshed from their owners at every step, in messages to and from
// the neighbouring columns alone (point to point: a rank's cost does not grow with the job's ranks).
#pragma once
#include <vector>

#include "parallel/columns.hpp"
#include "parallel/communicator.hpp"
#include "step/particles.hpp"

namespace gsdem {

class Ghosts {
 public:
  // Appends to p, after its own elements (all of p on entry), copies of the other ranks' elements
  // within reach_m of this rank's column, whole (Particles::append_row): by owning rank, each in
  // its owner's order. Collective.
  void build(Particles& p, const Columns& columns, double reach_m, const Communicator& comm);
  // Each ghost's position, velocity and angular velocity from its owner, as they are now. Collective.
  void refresh(Particles& p, const Communicator& comm) const;
  // Drops the ghosts, the last count() of p (p keeps its own elements; all of them before the
  // first build).
  void drop(Particles& p) {
    p.keep_first(p.size() - count_);
    count_ = 0;
  }

  int owned() const { return owned_; }  // this rank's own elements: p's first owned()
  int count() const { return count_; }  // the ghosts after them
  // What a refresh sends from this rank (the owned elements other ranks keep as ghosts).
  long sent_per_refresh() const;
  static constexpr int kRefreshDoubles = 9;  // position, velocity, angular velocity

  // What a checkpoint keeps (step/state_archive.hpp): the refreshes go on sending the same elements.
  template <class Archive>
  void archive(Archive& a) {
    a(owned_, count_, send_, partners_);
  }

 private:
  int owned_ = 0, count_ = 0;
  std::vector<std::vector<int>> send_;  // per rank: the own elements it keeps as ghosts, in order
  std::vector<int> partners_;           // the ranks whose columns are within reach: whom it talks to
};

}  // namespace gsdem
