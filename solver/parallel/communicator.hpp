// The ranks a run steps on: MPI's world when gsdem was started by mpirun (or srun) and built with
// MPI (GSDEM_WITH_MPI), one rank alone otherwise. Everything a rank says to the others goes through
// here, so the rest of the solver names no MPI call and builds without it.
//
// The reductions give every rank the same result. Sums are taken in rank order (gathered, then
// added), not in the order the network delivers, so a run on R ranks is the same run each time.
#pragma once
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace gsdem {

// Whether this process was started by an MPI launcher (mpirun, mpiexec, srun): its variables are set.
bool started_by_mpi_launcher();
// Whether this gsdem was built with MPI.
bool built_with_mpi();

// What a rank's exchanges have cost it: wall-clock and CPU time in MPI's calls (waiting there for
// the slower ranks included) and the bytes it handed over (its part of each reduction once, its
// messages to each other rank).
struct Traffic {
  double wall_s = 0;
  double cpu_s = 0;  // the calling thread's CPU time in them (MPI polls while it waits), when counted
  bool count_cpu = false;  // (a system call per exchange: only for the rebalancing that reads it)
  double bytes_sent = 0;
};

// CPU time (s) of this thread and of the whole process so far.
double thread_cpu_s();
double process_cpu_s();

class Communicator {
 public:
  // One rank alone: what a run without MPI steps on.
  Communicator() = default;
  // MPI's world once an MpiSession has started it; one rank alone otherwise.
  static Communicator world();

  // The same communicator, adding each call's time and bytes to `traffic` (which outlives it).
  Communicator counting(Traffic& traffic) const {
    Communicator c = *this;
    c.traffic_ = &traffic;
    return c;
  }

  int rank() const { return rank_; }
  int size() const { return size_; }
  bool is_root() const { return rank_ == 0; }

  // Every rank's value, by rank; every rank's values one after the other, in rank order.
  std::vector<double> gather_all(double value) const;
  std::vector<double> gather_all(const std::vector<double>& mine) const;
  // Reductions: every rank gets the result.
  double sum(double value) const;
  double max(double value) const;
  double min(double value) const;
  long sum(long value) const;
  bool any(bool value) const;
  // Element by element, in place: sums in rank order and maxima (the same length on every rank).
  void sum(std::vector<double>& values) const;
  void max(std::vector<double>& values) const;
  // What a check found on any rank, agreed by all: the first rank's message (in rank order) that is
  // not empty, or empty when none found anything. Every rank calls it at the same point.
  std::string first_message(const std::string& mine) const;
  // Ends every rank of the job with `code`: for an error one rank met alone, which would leave the
  // others waiting for it.
  [[noreturn]] void abort(int code) const;
  // Each rank sends to_rank[r] to rank r (to_rank has size() entries, empty ones too) and gets what
  // each rank sent it, by rank.
  std::vector<std::vector<double>> exchange(const std::vector<std::vector<double>>& to_rank) const;
  // The same between neighbours alone: each rank sends to_rank[r] to each of its `partners` and
  // gets what they sent it (the others' entries empty both ways). The partners must be mutual (r
  // lists this rank when it lists r): messages go point to point, so a rank's cost grows with its
  // neighbours, not with the ranks of the job.
  std::vector<std::vector<double>> exchange(const std::vector<std::vector<double>>& to_rank,
                                            const std::vector<int>& partners) const;

 private:
  Communicator(int rank, int size) : rank_(rank), size_(size) {}
  int rank_ = 0, size_ = 1;
  Traffic* traffic_ = nullptr;
};

// Runs `part` on every rank; an error on any rank stops all of them with its message (the first
// rank's in rank order). `part` itself asks nothing of the other ranks. On one rank the error is
// thrown as it is.
void on_every_rank(const Communicator& ranks, const std::function<void()>& part);
// Runs `open` on the first rank, then on the others (the run directory: the first rank makes it,
// or refuses it, before the others write their pieces there); an error stops every rank.
void on_root_then_others(const Communicator& ranks, const std::function<void()>& open);

// MPI for the life of the program, when it was started by an MPI launcher and built with MPI;
// nothing otherwise (gsdem started by hand is the one-process program, MPI not even initialised).
class MpiSession {
 public:
  MpiSession(int& argc, char**& argv);
  ~MpiSession();
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;

 private:
  bool active_ = false;
};

}  // namespace gsdem
