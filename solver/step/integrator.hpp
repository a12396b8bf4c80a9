// Time integration of paper eq. 1-3.
//  - symplectic (semi-implicit) Euler, the paper's scheme: v = v0 + a dt, r = r0 + v dt (eq. 2-3);
//  - velocity Verlet (second order), for the accuracy-versus-cost study (bench/).
// Both do the same for the spin: w = w0 + T / I dt. A step is split around the force evaluation,
// before_forces() then forces then after_forces(), each over a range of particles: every thread
// integrates its own share (forces.hpp) inside the step's one parallel region.
#pragma once
#include <Eigen/Core>
#include <string>

#include "step/particles.hpp"

namespace gsdem {

enum class Scheme { kSymplecticEuler, kVelocityVerlet };

Scheme parse_scheme(const std::string& name);  // "symplectic_euler" | "velocity_verlet"
std::string scheme_name(Scheme s);

class Integrator {
 public:
  Integrator(Scheme scheme, const Eigen::Vector3d& gravity_m_per_s2) : scheme_(scheme), g_(gravity_m_per_s2) {}
  void before_forces(Particles& p, double dt_s, int begin, int end) const;
  void after_forces(Particles& p, double dt_s, int begin, int end) const;
  // Whether before_forces moves particles (then the forces must wait for every thread's share).
  bool moves_before_forces() const { return scheme_ == Scheme::kVelocityVerlet; }
  Scheme scheme() const { return scheme_; }

 private:
  void kick(Particles& p, double dt_s, int begin, int end) const;  // v += a dt, w += T/I dt
  static void drift(Particles& p, double dt_s, int begin, int end);  // x += v dt
  Scheme scheme_;
  Eigen::Vector3d g_;
};

}  // namespace gsdem
