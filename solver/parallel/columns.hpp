// The flask's cross-section cut into columns, one per rank: the domain decomposition a run on
// several ranks (MPI) steps in (docs/scale.md). A column spans the flask's whole height, so it keeps
// the same elements from the fill to the hold (they fall and are squeezed vertically, and move
// sideways by a few diameters); the columns are rectangles in x and y found by recursive bisection
// of the element counts, so each holds as many elements as the others, to one (unless elements
// share the coordinate of a cut: a column owns by position, and those all go to the upper side).
//
// Each rank also needs ghosts: copies of the other columns' elements within the largest pair reach
// of its column (its faces, and its corners' diagonal neighbours), for the pairs that cross a face.
#pragma once
#include <Eigen/Geometry>
#include <cstdint>
#include <limits>
#include <vector>

#include "contact/contact_table.hpp"
#include "scene/scene.hpp"

namespace gsdem {

struct Column {
  // Bounds in x and y (m); the outer ones are infinite, so an element a little outside the flask
  // (pressed into its side) still has an owner.
  double x_lo = -std::numeric_limits<double>::infinity(), x_hi = std::numeric_limits<double>::infinity();
  double y_lo = -std::numeric_limits<double>::infinity(), y_hi = std::numeric_limits<double>::infinity();
  bool contains(double x, double y) const { return x >= x_lo && x < x_hi && y >= y_lo && y < y_hi; }
  // How far (m) a point is from the column in the cross-section: 0 inside.
  double distance_m(double x, double y) const;
  // How far (m) the nearest points of two columns are apart: 0 for columns that touch.
  double distance_m(const Column& other) const;
  Eigen::AlignedBox2d xy_m() const { return {Eigen::Vector2d(x_lo, y_lo), Eigen::Vector2d(x_hi, y_hi)}; }  // as a box
};

class Columns {
 public:
  // Cuts the cross-section of the elements at pos (3N, m; ids break ties, so the cut does not
  // depend on the elements' order) into `ranks` columns. Each cut halves the ranks of a region
  // (the first half the smaller for an odd count) across the region's wider extent of elements,
  // at the count that gives each half its share.
  Columns() = default;  // none yet (a rank's saved exchange before it is read)
  Columns(const std::vector<double>& pos, const std::vector<std::int64_t>& id, int ranks);
  // The same cut by the elements' weights (what each costs to step) instead of their counts: rank
  // r's column holds share[r] of the whole weight (shares in any unit; equal when none are given),
  // to the element.
  Columns(const std::vector<double>& pos, const std::vector<std::int64_t>& id, int ranks,
          const std::vector<double>& weight, const std::vector<double>& share = {});

  int ranks() const { return static_cast<int>(columns_.size()); }
  const Column& column(int rank) const { return columns_[rank]; }
  int owner(double x, double y) const;
  // The ranks (in order) whose columns are within reach_m of rank's: the only ones that can hold
  // its ghosts or keep its elements as theirs. Mutual: r is rank's when rank is r's.
  std::vector<int> neighbours(int rank, double reach_m) const;
  // The elements (indices into pos) that `rank` keeps as ghosts: owned by another rank and within
  // reach_m of its column.
  std::vector<int> ghosts(int rank, const std::vector<double>& pos, double reach_m) const;

  // For a rank's checkpoint: the columns move when they are rebalanced (ColumnExchange).
  template <class Archive>
  void archive(Archive& a) {
    a(columns_);
  }

 private:
  void cut(std::vector<int>& elements, int begin, int end, int first_rank, int ranks, Column region,
           const std::vector<double>& pos, const std::vector<std::int64_t>& id, const std::vector<double>* weight,
           const std::vector<double>& share);
  std::vector<Column> columns_;
};

// The largest pair reach: the largest element's diameter, the cohesion's range and the neighbour
// list's skin (11.2 mm for #650). A column needs the others' elements this close as ghosts.
double ghost_reach_m(const Scene& scene, const ContactTable& table);

// What a rank count would hold: per rank, its elements and its ghosts (`gsdem check --ranks`).
struct RankLoad {
  int elements = 0;
  int ghosts = 0;
};
std::vector<RankLoad> rank_loads(const Columns& columns, const std::vector<double>& pos, double reach_m);

}  // namespace gsdem
