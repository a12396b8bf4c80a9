// The flask's footprint (scene/flask.hpp): the cross-section the plate's and the bottom's pressures
// divide by, the perimeter the side's divides by per height, and which points lie inside.
#include <catch2/catch.hpp>

#include <cmath>

#include "scene/flask.hpp"

using namespace gsdem;

TEST_CASE("a box flask: its cross-section, perimeter, footprint and outline", "[flask]") {
  Flask box;
  box.shape = FlaskShape::kBox;
  box.width_m = 0.1;
  box.depth_m = 0.06;
  CHECK(flask_shape_name(box.shape) == std::string("box"));
  CHECK(cross_section_m2(box) == Approx(0.006));
  CHECK(perimeter_m(box) == Approx(0.32));
  CHECK(inside_footprint(box, 0.049, -0.029, 0));
  CHECK_FALSE(inside_footprint(box, 0.049, -0.029, 0.002));  // not 2 mm inside the +x side
  CHECK(inside_footprint(box, 0.051, 0, -0.002));            // 1 mm outside: within 2 mm outside
  CHECK(footprint_half_size_m(box).isApprox(Eigen::Vector2d(0.05, 0.03)));
  const auto outline = footprint_outline(box, 64);
  REQUIRE(outline.size() == 4);  // the corners, counter-clockwise
  CHECK(outline[0].isApprox(Eigen::Vector2d(-0.05, -0.03)));
  CHECK(outline[2].isApprox(Eigen::Vector2d(0.05, 0.03)));
}

TEST_CASE("the paper's cylinder: phi 50 mm, and its outline on the circle", "[flask]") {
  const Flask cylinder;
  CHECK(flask_shape_name(cylinder.shape) == std::string("cylinder"));
  CHECK(cross_section_m2(cylinder) == Approx(M_PI * 0.025 * 0.025));
  CHECK(perimeter_m(cylinder) == Approx(2 * M_PI * 0.025));
  CHECK(inside_footprint(cylinder, 0.0176, 0.0176, 0));        // r = 24.9 mm
  CHECK_FALSE(inside_footprint(cylinder, 0.0176, 0.0176, 0.001));
  CHECK_FALSE(inside_footprint(cylinder, 0, 0, 0.03));         // a margin wider than the radius
  const auto outline = footprint_outline(cylinder, 12);
  REQUIRE(outline.size() == 12);
  for (const auto& p : outline) CHECK(p.norm() == Approx(0.025));
  // Counter-clockwise: each point a twelfth of a turn on.
  CHECK(std::atan2(outline[3].y(), outline[3].x()) == Approx(M_PI / 2));
}
