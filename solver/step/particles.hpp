// Particle state as a structure of arrays. Vector quantities are stored xyz-interleaved (3N doubles),
// which is what VTK's 3-component arrays expect, so output and Catalyst can wrap them without copying.
// `id` is the stable global id; the storage index may change (re-sorting), the id never does.
#pragma once
#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <memory>
#include <type_traits>
#include <utility>
#include <vector>

namespace gsdem {

struct Particles {
  std::vector<std::int64_t> id;
  std::vector<int> cls;              // element class (row of the element table)
  std::vector<double> radius;        // m, R = d_e / 2
  std::vector<double> core_radius;   // m, r = d_c / 2
  std::vector<double> mass;          // kg
  std::vector<double> inv_mass;      // 1/kg
  std::vector<double> inv_inertia;   // 1/(kg m^2), solid sphere I = (2/5) m R^2
  std::vector<double> pos, vel, omega, force, torque;  // 3N each: m, m/s, rad/s, N, N m
  std::vector<double> initial_pos;   // 3N, m, where the element was inserted
  std::vector<int> layer;            // 0..layers-1 from the height at the end of the fill; -1 before

  std::size_t size() const { return id.size(); }
  // How many of the first `count` particles there are, all of them for a negative count (a rank's
  // own elements come first, its ghosts after them).
  std::size_t first(int count) const { return count < 0 ? size() : std::min(size(), static_cast<std::size_t>(count)); }

  void add(std::int64_t gid, int klass, double r, double r_core, double m, const Eigen::Vector3d& x) {
    id.push_back(gid);
    cls.push_back(klass);
    radius.push_back(r);
    core_radius.push_back(r_core);
    mass.push_back(m);
    inv_mass.push_back(1 / m);
    inv_inertia.push_back(1 / (0.4 * m * r * r));
    for (int k = 0; k < 3; ++k) {
      pos.push_back(x[k]);
      initial_pos.push_back(x[k]);
      vel.push_back(0);
      omega.push_back(0);
      force.push_back(0);
      torque.push_back(0);
    }
    layer.push_back(-1);
  }

  // Every array, for a checkpoint (step/state_archive.hpp) and for a particle's row (append_row).
  template <class Archive>
  void archive(Archive&& a) {
    a(id, cls, radius, core_radius, mass, inv_mass, inv_inertia, pos, vel, omega, force, torque, initial_pos, layer);
  }

  // Re-orders every array: new index k holds the particle that was at old_of_new[k] (a shorter
  // old_of_new keeps only the particles it lists).
  void permute(const std::vector<int>& old_of_new) {
    permute_each(old_of_new, 1, id, cls, layer);
    permute_each(old_of_new, 1, radius, core_radius, mass, inv_mass, inv_inertia);
    permute_each(old_of_new, 3, pos, vel, omega, force, torque, initial_pos);
  }

  // Keeps the first n particles (a rank's own, before the ghosts appended after them).
  void keep_first(std::size_t n) {
    const std::size_t old = size();
    if (n >= old) return;
    archive([&](auto&... arrays) { (arrays.resize(arrays.size() / old * n), ...); });
  }

  // One particle's whole state (every array of archive(), in its order) as a row of doubles, what
  // moves with it to another rank (parallel/); add_row appends a particle from such a row and
  // returns the index after it. Ids and classes are integers below 2^53: exact as doubles.
  static std::size_t row_doubles() {
    std::size_t n = 0;
    one().archive([&](auto&... arrays) { ((n += arrays.size()), ...); });
    return n;
  }
  void append_row(std::size_t i, std::vector<double>& row) {
    archive([&](auto&... arrays) {
      const std::size_t n = size();
      ((row.insert(row.end(), arrays.begin() + arrays.size() / n * i, arrays.begin() + arrays.size() / n * (i + 1))), ...);
    });
  }
  std::size_t add_row(const std::vector<double>& row, std::size_t at) {
    Particles& width = one();
    auto take = [&](auto& array, const auto& of_one) {
      using T = typename std::decay_t<decltype(array)>::value_type;
      for (std::size_t c = 0; c < of_one.size(); ++c) array.push_back(static_cast<T>(row[at++]));
    };
    // Walks the arrays and a one-particle state's side by side: the latter gives their widths.
    archive([&](auto&... arrays) {
      width.archive([&](auto&... ones) { (take(arrays, ones), ...); });
    });
    return at;
  }

  // Whether every array holds size() particles (a state read back may not).
  bool shaped() const {
    bool ok = true;
    const std::size_t n = size();
    auto& self = const_cast<Particles&>(*this);  // archive() visits the arrays, read only here
    self.archive([&](auto&... arrays) {
      one().archive([&](auto&... ones) { ((ok = ok && arrays.size() == n * ones.size()), ...); });
    });
    return ok;
  }

  // A state of one particle: each array's width (1 or 3 entries per particle).
  static Particles& one() {
    static Particles p = [] {
      Particles q;
      q.add(0, 0, 1, 1, 1, Eigen::Vector3d::Zero());
      return q;
    }();
    return p;
  }

  template <class... Arrays>
  static void permute_each(const std::vector<int>& old_of_new, int width, Arrays&... arrays) {
    (permute_array(old_of_new, width, arrays), ...);
  }
  template <class T>
  static void permute_array(const std::vector<int>& old_of_new, int width, std::vector<T>& a) {
    // On the threads for a large bed (at 10^6 elements the arrays are 200 MB, sorted at every list
    // build), through a buffer the threads write first (not zeroed by one thread before).
    const long n = static_cast<long>(old_of_new.size());
    const std::unique_ptr<T[]> buffer(new T[n * width]);
    T* out = buffer.get();
    const int* from = old_of_new.data();
#pragma omp parallel for schedule(static) if (n > kThreadedFrom)
    for (long k = 0; k < n; ++k)
      for (int c = 0; c < width; ++c) out[width * k + c] = a[width * static_cast<std::size_t>(from[k]) + c];
    // Copied back, so that the arrays keep their memory (the Python module's numpy views of them
    // stay valid) where the count stays.
    a.resize(n * width);
    T* to = a.data();
#pragma omp parallel for schedule(static) if (n > kThreadedFrom)
    for (long k = 0; k < n * width; ++k) to[k] = out[k];
  }
  static constexpr long kThreadedFrom = 1 << 15;  // elements: fewer are permuted faster on one thread

  // The same re-ordering (a whole permutation: new index = new_of_old[old index]) for an array
  // whose rows of `width` doubles are nearly all zero, the contact springs of walls and patterns
  // that few elements touch: only the other rows move, the array keeps its memory and needs no
  // buffer (at 10^6 elements the walls' springs are 72 MB, which permute_array gathered into a
  // buffer mapped afresh at every list build and copied back). Bit for bit permute_array's result
  // (a row of -0.0 is not zero).
  static void permute_sparse_rows(const std::vector<int>& new_of_old, int width, std::vector<double>& a) {
    const long n = static_cast<long>(new_of_old.size());
    const std::size_t w = static_cast<std::size_t>(width);
    auto is_zero = [](double v) { return v == 0 && !std::signbit(v); };
#pragma omp parallel if (n > kThreadedFrom)
    {
      std::vector<std::pair<long, std::vector<double>::size_type>> moving;  // (old row, at in kept)
      std::vector<double> kept;
#pragma omp for schedule(static) nowait
      for (long k = 0; k < n; ++k) {
        double* row = &a[w * k];
        if (std::all_of(row, row + w, is_zero)) continue;
        moving.emplace_back(k, kept.size());
        kept.insert(kept.end(), row, row + w);
        std::fill(row, row + w, 0.0);
      }
#pragma omp barrier
      for (const auto& [old, at] : moving) std::copy_n(&kept[at], w, &a[w * new_of_old[old]]);
    }
  }

  Eigen::Map<Eigen::Vector3d> x(std::size_t i) { return Eigen::Map<Eigen::Vector3d>(&pos[3 * i]); }
  Eigen::Map<const Eigen::Vector3d> x(std::size_t i) const { return Eigen::Map<const Eigen::Vector3d>(&pos[3 * i]); }
  Eigen::Map<Eigen::Vector3d> v(std::size_t i) { return Eigen::Map<Eigen::Vector3d>(&vel[3 * i]); }
  Eigen::Map<const Eigen::Vector3d> v(std::size_t i) const { return Eigen::Map<const Eigen::Vector3d>(&vel[3 * i]); }
  Eigen::Map<Eigen::Vector3d> w(std::size_t i) { return Eigen::Map<Eigen::Vector3d>(&omega[3 * i]); }
  Eigen::Map<const Eigen::Vector3d> w(std::size_t i) const { return Eigen::Map<const Eigen::Vector3d>(&omega[3 * i]); }
};

}  // namespace gsdem
