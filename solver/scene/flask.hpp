// The flask a scene names: a cylinder (the paper's phi 50 x 170 mm) or a rectangular molding box,
// and its footprint's geometry, which the scene's checks, the insertion and the walls share. Its
// walls as contact geometry are the step's (step/walls.hpp).
#pragma once
#include <Eigen/Core>
#include <vector>

namespace gsdem {

enum class FlaskShape { kCylinder, kBox };
const char* flask_shape_name(FlaskShape s);  // the scene's word: cylinder, box

struct Flask {
  FlaskShape shape = FlaskShape::kCylinder;
  double radius_m = 0.025;  // cylinder: inner radius (paper: phi 50 mm)
  double width_m = 0.05;    // box: inner size along x, centred on the axis
  double depth_m = 0.05;    // box: inner size along y
  double height_m = 0.170;  // (paper: 170 mm)
};

// The flask's inner cross-section (m^2) and its perimeter (m): the plate's and the bottom's area,
// and the side wall's area per height.
double cross_section_m2(const Flask& f);
double perimeter_m(const Flask& f);
// Whether a point (x, y) is at least `margin` inside the side walls (a negative margin: at most
// that far outside).
bool inside_footprint(const Flask& f, double x, double y, double margin);
// The half sizes of the smallest box around the footprint, centred on the axis (m).
Eigen::Vector2d footprint_half_size_m(const Flask& f);
// The footprint's outline, counter-clockwise: `cylinder_segments` points on the circle or the
// box's four corners (for the walls' output).
std::vector<Eigen::Vector2d> footprint_outline(const Flask& f, int cylinder_segments);

}  // namespace gsdem
