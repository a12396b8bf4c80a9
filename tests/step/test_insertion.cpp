// Random insertion: inside the flask, no overlaps, the right counts, reproducible by seed.
#include <catch2/catch.hpp>

#include "step/insertion.hpp"
#include "scene/sand_presets.hpp"

using namespace gsdem;

TEST_CASE("the #650 squeeze's 942 elements go in without overlap, reproducibly", "[insertion]") {
  const auto classes = *paper_table("650", 942);
  const Flask f;
  Particles a, b, c;
  insert_random(a, classes, 2185, f, 0.17, 1);
  insert_random(b, classes, 2185, f, 0.17, 1);
  insert_random(c, classes, 2185, f, 0.17, 2);
  REQUIRE(a.size() == 942);
  CHECK(a.pos == b.pos);
  CHECK(a.pos != c.pos);
  std::vector<int> per_class(4, 0);
  for (std::size_t i = 0; i < a.size(); ++i) {
    ++per_class[a.cls[i]];
    CHECK(std::hypot(a.x(i).x(), a.x(i).y()) <= f.radius_m - a.radius[i] + 1e-15);
    CHECK(a.x(i).z() >= a.radius[i]);
    CHECK(a.x(i).z() <= 0.17 - a.radius[i]);
    for (std::size_t j = i + 1; j < a.size(); ++j) CHECK((a.x(i) - a.x(j)).norm() >= a.radius[i] + a.radius[j]);
  }
  CHECK(per_class == std::vector<int>{4, 146, 439, 353});
  CHECK(a.mass[0] == Approx(2185 * M_PI / 6 * std::pow(1.01e-2, 3)));
}

TEST_CASE("a region too small for the elements is an error that says what to do", "[insertion]") {
  const auto classes = *paper_table("650", 942);
  Particles p;
  CHECK_THROWS_WITH(insert_random(p, classes, 2185, Flask{}, 0.03, 1), Catch::Contains("insertion.height_m"));
}

TEST_CASE("a box flask is filled inside its walls, above a floor when a pattern stands on the bottom", "[insertion]") {
  const auto classes = *paper_table("650", 942);
  Flask box;
  box.shape = FlaskShape::kBox;
  box.width_m = 0.06;
  box.depth_m = 0.04;
  const double floor_m = 0.02;
  Particles p;
  insert_random(p, classes, 2185, box, 0.17, 1, floor_m);
  REQUIRE(p.size() == 942);
  Eigen::Vector2d reach = Eigen::Vector2d::Zero();  // how near the sides the elements come
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double r = p.radius[i];
    CHECK(std::abs(p.x(i).x()) <= 0.03 - r);
    CHECK(std::abs(p.x(i).y()) <= 0.02 - r);
    CHECK(p.x(i).z() >= floor_m + r);
    CHECK(p.x(i).z() <= 0.17 - r);
    reach = reach.cwiseMax(Eigen::Vector2d(std::abs(p.x(i).x()) + r, std::abs(p.x(i).y()) + r));
    for (std::size_t j = i + 1; j < p.size(); ++j) CHECK((p.x(i) - p.x(j)).norm() >= r + p.radius[j]);
  }
  // Uniform over the footprint: the corners are reached, not only a disc in it.
  CHECK(reach.x() > 0.029);
  CHECK(reach.y() > 0.019);
}
