// A cloud of elements every rank can make alone, each element's state a function of its id: what
// the tests of the migration and the ghosts check the elements that arrive against.
#pragma once
#include <cstdint>
#include <random>
#include <vector>

#include "step/particles.hpp"

namespace gsdem::test {

// Element id's state: at random in a 60 x 60 x 30 mm box, every array set.
inline void add_cloud_element(Particles& p, std::int64_t id) {
  std::mt19937 rng(static_cast<unsigned>(id) * 2654435761u + 1);
  std::uniform_real_distribution<double> u(0, 1);
  const double r = 0.5e-3 + 1.5e-3 * u(rng);
  p.add(id, static_cast<int>(id % 4), r, 0.8 * r, 1e-5 * (1 + u(rng)),
        Eigen::Vector3d(0.06 * (u(rng) - 0.5), 0.06 * (u(rng) - 0.5), 0.03 * u(rng)));
  const std::size_t i = p.size() - 1;
  for (int c = 0; c < 3; ++c) {
    p.vel[3 * i + c] = u(rng) - 0.5;
    p.omega[3 * i + c] = 100 * (u(rng) - 0.5);
    p.force[3 * i + c] = u(rng);
    p.torque[3 * i + c] = 1e-3 * u(rng);
  }
  p.layer[i] = static_cast<int>(id % 7);
}

// Every element of a cloud of n, in id order (what each rank knows of the whole).
inline Particles whole_cloud(int n) {
  Particles p;
  for (int id = 0; id < n; ++id) add_cloud_element(p, id);
  return p;
}

// Element i of p equals its id's element of the cloud in every array (moved by moved_x_m in x).
inline bool equals_cloud_element(Particles& p, std::size_t i, double moved_x_m = 0) {
  Particles one;
  add_cloud_element(one, p.id[i]);
  one.pos[0] += moved_x_m;
  std::vector<double> a, b;
  p.append_row(i, a);
  one.append_row(0, b);
  return a == b;
}

}  // namespace gsdem::test
