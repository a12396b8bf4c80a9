#include "step/walls.hpp"

#include <algorithm>

namespace gsdem {

const char* wall_role_name(WallRole r) {
  switch (r) {
    case WallRole::kBottom: return "the bottom";
    case WallRole::kSide: return "the flask's side wall";
    case WallRole::kPlate: return "the squeeze plate";
    case WallRole::kPattern: return "a pattern";
  }
  return "a wall";
}

namespace {
AnalyticWall plane(WallRole role, const Eigen::Vector3d& normal, double offset_m) {
  AnalyticWall w;
  w.role = role;
  w.normal = normal;
  w.offset_m = offset_m;
  return w;
}
}  // namespace

WallTable flask_walls(const Flask& f) {
  WallTable t;
  t.walls.push_back(plane(WallRole::kBottom, Eigen::Vector3d::UnitZ(), 0));
  if (f.shape == FlaskShape::kCylinder) {
    AnalyticWall side;
    side.shape = AnalyticWall::Shape::kCylinder;
    side.role = WallRole::kSide;
    side.radius_m = f.radius_m;
    t.walls.push_back(side);
  } else {  // the four sides, normals inward: n . x >= -half size inside
    t.walls.push_back(plane(WallRole::kSide, Eigen::Vector3d::UnitX(), -f.width_m / 2));
    t.walls.push_back(plane(WallRole::kSide, -Eigen::Vector3d::UnitX(), -f.width_m / 2));
    t.walls.push_back(plane(WallRole::kSide, Eigen::Vector3d::UnitY(), -f.depth_m / 2));
    t.walls.push_back(plane(WallRole::kSide, -Eigen::Vector3d::UnitY(), -f.depth_m / 2));
  }
  t.plate = static_cast<int>(t.walls.size());
  AnalyticWall plate = plane(WallRole::kPlate, -Eigen::Vector3d::UnitZ(), 0);
  plate.present = false;
  t.walls.push_back(plate);
  return t;
}

void WallTable::follow(const Plate& p) {
  AnalyticWall& w = walls[plate];
  w.present = p.present;
  w.offset_m = -p.z_m;  // n = -z: n . x - offset = z_plate - z, the gap below the plate
  w.velocity_m_per_s = Eigen::Vector3d(0, 0, p.vz_m_per_s);
}

}  // namespace gsdem
