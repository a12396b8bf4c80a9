#include "scene/flask.hpp"

#include <cmath>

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

}  // namespace gsdem
