#include "step/walls.hpp"

#include <algorithm>

namespace gsdem {

const char* flask_shape_name(FlaskShape s) { return s == FlaskShape::kBox ? "box" : "cylinder"; }

double cross_section_m2(const Flask& f) {
  return f.shape == FlaskShape::kCylinder ? M_PI * f.radius_m * f.radius_m : f.width_m * f.depth_m;
}

double perimeter_m(const Flask& f) {
  return f.shape == FlaskShape::kCylinder ? 2 * M_PI * f.radius_m : 2 * (f.width_m + f.depth_m);
}

bool inside_footprint(const Flask& f, double x, double y, double margin) {
  if (f.shape == FlaskShape::kCylinder) {
    const double room = f.radius_m - margin;
    return room >= 0 && x * x + y * y <= room * room;
  }
  return std::abs(x) <= f.width_m / 2 - margin && std::abs(y) <= f.depth_m / 2 - margin;
}

Eigen::Vector2d footprint_half_size_m(const Flask& f) {
  return f.shape == FlaskShape::kCylinder ? Eigen::Vector2d(f.radius_m, f.radius_m)
                                          : Eigen::Vector2d(f.width_m / 2, f.depth_m / 2);
}

std::vector<Eigen::Vector2d> footprint_outline(const Flask& f, int cylinder_segments) {
  std::vector<Eigen::Vector2d> outline;
  if (f.shape == FlaskShape::kCylinder) {
    for (int k = 0; k < cylinder_segments; ++k) {
      const double a = 2 * M_PI * k / cylinder_segments;
      outline.emplace_back(f.radius_m * std::cos(a), f.radius_m * std::sin(a));
    }
  } else {
    const double hx = f.width_m / 2, hy = f.depth_m / 2;
    outline = {{-hx, -hy}, {hx, -hy}, {hx, hy}, {-hx, hy}};
  }
  return outline;
}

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
