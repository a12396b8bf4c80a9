#include "parallel/communicator.hpp"

#include <algorithm>
#include <chrono>
#include <ctime>
#include <cstdlib>
#include <numeric>
#include <stdexcept>

#ifdef GSDEM_MPI
// MPI's C interface alone (its deprecated C++ bindings are another library).
#define OMPI_SKIP_MPICXX 1
#define MPICH_SKIP_MPICXX 1
#include <mpi.h>
#endif

namespace gsdem {

bool started_by_mpi_launcher() {
  // Open MPI's mpirun, any PMIx launcher (Open MPI 5, srun --mpi=pmix), MPICH's Hydra and srun's PMI.
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK", "PMI_SIZE"})
    if (std::getenv(v)) return true;
  return false;
}

namespace {
double cpu_clock_s(clockid_t clock) {
  timespec t{};
  clock_gettime(clock, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}
}  // namespace

double thread_cpu_s() { return cpu_clock_s(CLOCK_THREAD_CPUTIME_ID); }
double process_cpu_s() { return cpu_clock_s(CLOCK_PROCESS_CPUTIME_ID); }

#ifdef GSDEM_MPI

bool built_with_mpi() { return true; }

namespace {
// Adds a call's wall-clock time and bytes to the communicator's traffic, if it counts.
class Counted {
 public:
  Counted(Traffic* traffic, double bytes) : traffic_(traffic) {
    if (!traffic_) return;
    traffic_->bytes_sent += bytes;
    start_ = std::chrono::steady_clock::now();
    if (traffic_->count_cpu) cpu_start_s_ = thread_cpu_s();
  }
  ~Counted() {
    if (!traffic_) return;
    traffic_->wall_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    if (traffic_->count_cpu) traffic_->cpu_s += thread_cpu_s() - cpu_start_s_;
  }

 private:
  Traffic* traffic_;
  std::chrono::steady_clock::time_point start_;
  double cpu_start_s_ = 0;
};

bool mpi_running() {
  int initialized = 0, finalized = 0;
  MPI_Initialized(&initialized);
  MPI_Finalized(&finalized);
  return initialized && !finalized;
}
}  // namespace

Communicator Communicator::world() {
  if (!mpi_running()) return Communicator();
  int rank = 0, size = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  return Communicator(rank, size);
}

std::vector<double> Communicator::gather_all(double value) const {
  std::vector<double> all(size_, value);
  const Counted counted(traffic_, sizeof value);
  if (size_ > 1) MPI_Allgather(&value, 1, MPI_DOUBLE, all.data(), 1, MPI_DOUBLE, MPI_COMM_WORLD);
  return all;
}

double Communicator::max(double value) const {
  const Counted counted(traffic_, sizeof value);
  if (size_ > 1) MPI_Allreduce(MPI_IN_PLACE, &value, 1, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
  return value;
}

double Communicator::min(double value) const {
  const Counted counted(traffic_, sizeof value);
  if (size_ > 1) MPI_Allreduce(MPI_IN_PLACE, &value, 1, MPI_DOUBLE, MPI_MIN, MPI_COMM_WORLD);
  return value;
}

long Communicator::sum(long value) const {
  const Counted counted(traffic_, sizeof value);
  if (size_ > 1) MPI_Allreduce(MPI_IN_PLACE, &value, 1, MPI_LONG, MPI_SUM, MPI_COMM_WORLD);
  return value;
}

bool Communicator::any(bool value) const {
  int v = value;
  const Counted counted(traffic_, sizeof v);
  if (size_ > 1) MPI_Allreduce(MPI_IN_PLACE, &v, 1, MPI_INT, MPI_LOR, MPI_COMM_WORLD);
  return v != 0;
}

std::vector<std::vector<double>> Communicator::exchange(const std::vector<std::vector<double>>& to_rank) const {
  if (static_cast<int>(to_rank.size()) != size_)
    throw std::logic_error("Communicator::exchange: one message per rank is needed");
  if (size_ == 1) return to_rank;
  double bytes = 0;
  for (int r = 0; r < size_; ++r) bytes += r == rank_ ? 0.0 : 8.0 * to_rank[r].size();
  const Counted counted(traffic_, bytes);
  // The counts first (one each way per pair of ranks), then the data in one all-to-all.
  std::vector<int> send_count(size_), recv_count(size_), send_at(size_, 0), recv_at(size_, 0);
  for (int r = 0; r < size_; ++r) send_count[r] = static_cast<int>(to_rank[r].size());
  MPI_Alltoall(send_count.data(), 1, MPI_INT, recv_count.data(), 1, MPI_INT, MPI_COMM_WORLD);
  std::partial_sum(send_count.begin(), send_count.end() - 1, send_at.begin() + 1);
  std::partial_sum(recv_count.begin(), recv_count.end() - 1, recv_at.begin() + 1);
  std::vector<double> send(static_cast<std::size_t>(send_at.back()) + send_count.back());
  for (int r = 0; r < size_; ++r) std::copy(to_rank[r].begin(), to_rank[r].end(), send.begin() + send_at[r]);
  std::vector<double> recv(static_cast<std::size_t>(recv_at.back()) + recv_count.back());
  MPI_Alltoallv(send.data(), send_count.data(), send_at.data(), MPI_DOUBLE, recv.data(), recv_count.data(),
                recv_at.data(), MPI_DOUBLE, MPI_COMM_WORLD);
  std::vector<std::vector<double>> from_rank(size_);
  for (int r = 0; r < size_; ++r)
    from_rank[r].assign(recv.begin() + recv_at[r], recv.begin() + recv_at[r] + recv_count[r]);
  return from_rank;
}

std::vector<std::vector<double>> Communicator::exchange(const std::vector<std::vector<double>>& to_rank,
                                                       const std::vector<int>& partners) const {
  if (static_cast<int>(to_rank.size()) != size_)
    throw std::logic_error("Communicator::exchange: one message per rank is needed");
  if (size_ == 1) return to_rank;
  std::vector<char> partner(size_, 0);
  for (int r : partners) partner.at(r) = 1;
  for (int r = 0; r < size_; ++r)
    if (!partner[r] && r != rank_ && !to_rank[r].empty())
      throw std::logic_error("Communicator::exchange: a message to rank " + std::to_string(r) + ", not a partner");
  double bytes = 0;
  for (int r : partners) bytes += 8.0 * to_rank[r].size();
  const Counted counted(traffic_, bytes);
  // The counts first, then the data; each rank's messages to a partner arrive in the order sent.
  const int n = static_cast<int>(partners.size());
  std::vector<int> send_count(n), recv_count(n);
  std::vector<MPI_Request> requests(2 * static_cast<std::size_t>(n));
  for (int k = 0; k < n; ++k) {
    send_count[k] = static_cast<int>(to_rank[partners[k]].size());
    MPI_Irecv(&recv_count[k], 1, MPI_INT, partners[k], 1, MPI_COMM_WORLD, &requests[2 * k]);
    MPI_Isend(&send_count[k], 1, MPI_INT, partners[k], 1, MPI_COMM_WORLD, &requests[2 * k + 1]);
  }
  MPI_Waitall(2 * n, requests.data(), MPI_STATUSES_IGNORE);
  std::vector<std::vector<double>> from_rank(size_);
  from_rank[rank_] = to_rank[rank_];
  for (int k = 0; k < n; ++k) {
    from_rank[partners[k]].resize(recv_count[k]);
    MPI_Irecv(from_rank[partners[k]].data(), recv_count[k], MPI_DOUBLE, partners[k], 2, MPI_COMM_WORLD,
              &requests[2 * k]);
    MPI_Isend(to_rank[partners[k]].data(), send_count[k], MPI_DOUBLE, partners[k], 2, MPI_COMM_WORLD,
              &requests[2 * k + 1]);
  }
  MPI_Waitall(2 * n, requests.data(), MPI_STATUSES_IGNORE);
  return from_rank;
}

void Communicator::sum(std::vector<double>& values) const {
  if (size_ == 1 || values.empty()) return;
  const Counted counted(traffic_, 8.0 * values.size());
  const int n = static_cast<int>(values.size());
  std::vector<double> all(static_cast<std::size_t>(n) * size_);
  MPI_Allgather(values.data(), n, MPI_DOUBLE, all.data(), n, MPI_DOUBLE, MPI_COMM_WORLD);
  for (int k = 0; k < n; ++k) {
    double s = 0;
    for (int r = 0; r < size_; ++r) s += all[static_cast<std::size_t>(r) * n + k];
    values[k] = s;
  }
}

void Communicator::max(std::vector<double>& values) const {
  if (size_ == 1 || values.empty()) return;
  const Counted counted(traffic_, 8.0 * values.size());
  MPI_Allreduce(MPI_IN_PLACE, values.data(), static_cast<int>(values.size()), MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
}

void Communicator::abort(int code) const {
  if (size_ > 1) MPI_Abort(MPI_COMM_WORLD, code);
  std::exit(code);
}

MpiSession::MpiSession(int& argc, char**& argv) {
  if (!started_by_mpi_launcher() || mpi_running()) return;
  // The threads of a rank (OpenMP) never call MPI: the main thread does, between the steps.
  int provided = 0;
  MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &provided);
  active_ = true;
}

MpiSession::~MpiSession() {
  if (active_ && mpi_running()) MPI_Finalize();
}

#else  // built without MPI: one rank alone

bool built_with_mpi() { return false; }
Communicator Communicator::world() { return Communicator(); }
std::vector<double> Communicator::gather_all(double value) const { return {value}; }
double Communicator::max(double value) const { return value; }
double Communicator::min(double value) const { return value; }
long Communicator::sum(long value) const { return value; }
bool Communicator::any(bool value) const { return value; }
std::vector<std::vector<double>> Communicator::exchange(const std::vector<std::vector<double>>& to_rank) const {
  if (to_rank.size() != 1) throw std::logic_error("Communicator::exchange: one message per rank is needed");
  return to_rank;
}
std::vector<std::vector<double>> Communicator::exchange(const std::vector<std::vector<double>>& to_rank,
                                                       const std::vector<int>&) const {
  return exchange(to_rank);
}
void Communicator::sum(std::vector<double>&) const {}
void Communicator::max(std::vector<double>&) const {}
void Communicator::abort(int code) const { std::exit(code); }
MpiSession::MpiSession(int&, char**&) {}
MpiSession::~MpiSession() = default;

#endif

std::vector<double> Communicator::gather_all(const std::vector<double>& mine) const {
  std::vector<double> all;
  for (const std::vector<double>& m : exchange(std::vector<std::vector<double>>(size_, mine)))
    all.insert(all.end(), m.begin(), m.end());
  return all;
}

std::string Communicator::first_message(const std::string& mine) const {
  for (double length : gather_all(static_cast<double>(mine.size())))
    if (length > 0) {  // the first rank that found something: the ranks before it sent no text
      const std::vector<double> text = gather_all(std::vector<double>(mine.begin(), mine.end()));
      return std::string(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(length));
    }
  return {};
}

double Communicator::sum(double value) const {
  // In rank order, the same on every rank and in every run (MPI_SUM may add in any order).
  const std::vector<double> all = gather_all(value);
  return std::accumulate(all.begin(), all.end(), 0.0);
}

void on_every_rank(const Communicator& ranks, const std::function<void()>& part) {
  std::string failed;
  try {
    part();
  } catch (const std::exception& e) {
    if (ranks.size() == 1) throw;
    failed = e.what();
  }
  failed = ranks.first_message(failed);
  if (!failed.empty()) throw std::runtime_error(failed);
}

void on_root_then_others(const Communicator& ranks, const std::function<void()>& open) {
  on_every_rank(ranks, [&] {
    if (ranks.is_root()) open();
  });
  on_every_rank(ranks, [&] {
    if (!ranks.is_root()) open();
  });
}

}  // namespace gsdem
