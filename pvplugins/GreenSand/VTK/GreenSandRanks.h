// The ranks of a parallel ParaView (`mpirun pvbatch`, pvserver on ranks, Catalyst in a run on
// ranks): each holds its piece of the particles, and what a filter says of the whole bed is
// summed over them. Without MPI (the GUI's own server, pvpython, the plugin's C++ tests) there is
// one rank and every call below returns its argument.
//
// Every call is collective: each rank must make the same calls in the same order, so a filter
// decides to give up (no particles, an empty region) from what the ranks agree on, never from
// its own piece alone.
#ifndef GreenSandRanks_h
#define GreenSandRanks_h

#include <vector>

class vtkMultiProcessController;

namespace greensand
{
class Ranks
{
public:
  Ranks(); // the global controller's ranks
  int Count() const;
  int Rank() const;
  // Whether any rank says so.
  bool Any(bool mine) const;
  // Element-wise sums, minima and maxima over the ranks, in place.
  void Sum(double* values, long long count) const;
  void Sum(long long* values, long long count) const;
  void Min(double* values, long long count) const;
  void Max(double* values, long long count) const;
  double Sum(double mine) const;
  long long Sum(long long mine) const;
  double Max(double mine) const;
  // Every rank's values one after the other, in rank order.
  std::vector<double> Gather(const std::vector<double>& mine) const;
  std::vector<long long> Gather(const std::vector<long long>& mine) const;
  // How many values each rank gave to the last Gather (its sizes, in rank order).
  const std::vector<long long>& Gathered() const { return this->Sizes; }

private:
  vtkMultiProcessController* Controller = nullptr; // null or one process: nothing to exchange
  mutable std::vector<long long> Sizes;
  template <class T>
  std::vector<T> GatherAll(const std::vector<T>& mine) const;
};
}

#endif
