// Time integration of paper eq. 1-3.
//  - symplectic (semi-implicit) Euler, the paper's scheme: v = v0 + a dt, r = r0 + v dt (eq. 2-3);
//  - velocity Verlet (second order), for the accuracy-versus-cost study (bench/).
// Both do the same for the spin: w = w0 + T / I dt. A step is split around the force evaluation,
// before_forces() then forces then after_forces(), each over a range of particles: every thread
// integrates its own share (forces.hpp) inside the step's one parallel region.
#pragma once
#include <Eigen/Core>
#include <string>

#include "scene/integration_scheme.hpp"
#include "step/particles.hpp"

namespace gsdem {

class Integrator {
 public:
  Integrator(Scheme scheme, const Eigen::Vector3d& gravity_m_per_s2) : scheme_(scheme), g_(gravity_m_per_s2) {}
  void before_forces(Particles& p, double dt_s, int begin, int end) const;
  // previous_dt_s: the step before this one (this one's at the first step). Symplectic Euler's
  // velocities are half a step off the positions (it is the leapfrog scheme), so from one to the
  // next lies half of each step: its kick is (previous_dt_s + dt_s) / 2, which keeps a varying
  // (adaptive) step second order; for a fixed step it is dt_s exactly.
  void after_forces(Particles& p, double dt_s, double previous_dt_s, int begin, int end) const;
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
