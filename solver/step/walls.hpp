// The flask (inner cylinder and bottom) and the squeeze plate, as analytic walls.
// Each gives the contact geometry of a sphere against it; the contact law is the particles' own
// (contact_model.hpp, with the class's wall row of the contact table).
#pragma once
#include <Eigen/Core>
#include <cmath>

#include "contact/contact_model.hpp"

namespace gsdem {

struct Flask {
  double radius_m = 0.025;  // inner radius (paper: phi 50 mm)
  double height_m = 0.170;  // (paper: 170 mm)
};

struct Plate {
  bool present = false;   // lowered onto the bed when the squeeze starts
  double z_m = 0;         // height of its lower face
  double vz_m_per_s = 0;  // current velocity (negative: down)
};

enum Wall { kBottomWall = 0, kCylinderWall = 1, kPlateWall = 2, kWallCount = 3 };

// Force sums on the walls, for pressures and the plate servo (N, positive: pushed outward).
struct WallLoads {
  double plate_N = 0;   // upward force on the plate
  double side_N = 0;    // sum of radial forces on the cylinder
  double bottom_N = 0;  // downward force on the bottom
};

inline ContactGeometry bottom_contact(const Eigen::Vector3d& x, double radius) {
  return {Eigen::Vector3d(0, 0, 1), radius - x.z(), radius, 0};
}

inline ContactGeometry plate_contact(const Eigen::Vector3d& x, double radius, const Plate& plate) {
  return {Eigen::Vector3d(0, 0, -1), radius - (plate.z_m - x.z()), radius, 0};
}

inline ContactGeometry cylinder_contact(const Eigen::Vector3d& x, double radius, const Flask& flask) {
  const double rho = std::sqrt(x.x() * x.x() + x.y() * x.y());  // not hypot: a libm call
  // At the axis any direction is as good; the overlap there is negative unless R > flask radius.
  const Eigen::Vector3d n = rho > 0 ? Eigen::Vector3d(-x.x() / rho, -x.y() / rho, 0) : Eigen::Vector3d(-1, 0, 0);
  return {n, radius - (flask.radius_m - rho), radius, 0};
}

inline double disc_area_m2(const Flask& f) { return M_PI * f.radius_m * f.radius_m; }

}  // namespace gsdem
