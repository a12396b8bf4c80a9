// The flask (its bottom and side: a cylinder or a rectangular molding box, scene/flask.hpp) and the
// squeeze plate, as a table of analytic walls. Each wall gives the contact geometry of a sphere
// against it; the contact law is the particles' own (contact_law.hpp, with the class's wall row
// of the contact table). The force loop walks the table and knows no wall by name; mesh walls (a
// pattern read from STL) are apart, in mesh_wall.hpp.
#pragma once
#include <Eigen/Core>
#include <cmath>
#include <vector>

#include "contact/contact_law.hpp"
#include "scene/flask.hpp"

namespace gsdem {

struct Plate {
  bool present = false;   // lowered onto the bed when the squeeze starts
  double z_m = 0;         // height of its lower face
  double vz_m_per_s = 0;  // current velocity (negative: down)
};

// What a wall is to the run: its loads are summed by role into the pressures, and the walls'
// output names it by role (cell data `wall`: 0 bottom, 1 side, 2 plate).
// A pattern (mesh_wall.hpp) is 3.
enum class WallRole { kBottom = 0, kSide = 1, kPlate = 2, kPattern = 3 };
const char* wall_role_name(WallRole r);  // "the bottom", "the flask's side wall", "the squeeze plate", "a pattern"

// One analytic wall: a plane (the sphere on the side its normal points to) or the inside of a
// cylinder around the z axis.
struct AnalyticWall {
  enum class Shape { kPlane, kCylinder } shape = Shape::kPlane;
  WallRole role = WallRole::kBottom;
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();  // plane: unit normal into the flask
  double offset_m = 0;                                // plane: normal . x on the wall
  double radius_m = 0;                                // cylinder
  bool present = true;                                // the plate: only while it is lowered
  Eigen::Vector3d velocity_m_per_s = Eigen::Vector3d::Zero();
};

// The flask's walls and the plate: bottom first, then the side (one cylinder, or the box's four
// planes), the plate last. A wall's index is its slot in the per-element wall history.
constexpr int kMaxAnalyticWalls = 8;
struct WallTable {
  std::vector<AnalyticWall> walls;  // at most kMaxAnalyticWalls
  int plate = -1;  // the plate's index
  // Moves the plate's wall to where the plate is (its height, speed, whether it is there).
  void follow(const Plate& p);
  int size() const { return static_cast<int>(walls.size()); }
};
WallTable flask_walls(const Flask& f);

// Force sums on the walls, for pressures and the plate servo (N, positive: pushed outward).
struct WallLoads {
  double plate_N = 0;   // upward force on the plate
  double side_N = 0;    // sum of the normal forces on the side wall
  double bottom_N = 0;  // downward force on the bottom
  void add(WallRole r, double load_N) {  // the flask's and the plate's roles
    (r == WallRole::kPlate ? plate_N : r == WallRole::kSide ? side_N : bottom_N) += load_N;
  }
};

// The signed distance of a centre from a plane wall (positive: on the flask's side).
inline double plane_gap_m(const AnalyticWall& w, const Eigen::Vector3d& x) { return w.normal.dot(x) - w.offset_m; }

inline ContactGeometry plane_contact(const AnalyticWall& w, const Eigen::Vector3d& x, double radius) {
  return {w.normal, radius - plane_gap_m(w, x), radius, 0};
}

inline ContactGeometry cylinder_contact(const AnalyticWall& w, const Eigen::Vector3d& x, double radius) {
  const double rho = std::sqrt(x.x() * x.x() + x.y() * x.y());  // not hypot: a libm call
  // At the axis any direction is as good; the overlap there is negative unless R > the radius.
  const Eigen::Vector3d n = rho > 0 ? Eigen::Vector3d(-x.x() / rho, -x.y() / rho, 0) : Eigen::Vector3d(-1, 0, 0);
  return {n, radius - (w.radius_m - rho), radius, 0};
}

inline ContactGeometry wall_contact(const AnalyticWall& w, const Eigen::Vector3d& x, double radius) {
  return w.shape == AnalyticWall::Shape::kPlane ? plane_contact(w, x, radius) : cylinder_contact(w, x, radius);
}

}  // namespace gsdem
