// A surface as the scene holds it (scene/surface_mesh.hpp): its open edges, degenerate triangles and
// enclosed volume on a hand-made tetrahedron, and the reader the scene reads its files through.
// (Files read by VTK: tests/input/test_surface_file.cpp.)
#include <catch2/catch.hpp>

#include "scene/surface_mesh.hpp"

using namespace gsdem;

namespace {
// The corner tetrahedron 0, a e_x, a e_y, a e_z, its faces facing out.
SurfaceMesh tetrahedron(double a) {
  SurfaceMesh m;
  m.vertices = {{0, 0, 0}, {a, 0, 0}, {0, a, 0}, {0, 0, a}};
  m.triangles = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  return m;
}
}  // namespace

TEST_CASE("a closed tetrahedron: no open edge, its volume a^3/6; without a face, three open edges", "[surface_mesh]") {
  SurfaceMesh m = tetrahedron(0.02);
  CHECK(open_edges(m).empty());
  CHECK(enclosed_volume_m3(m) == Approx(0.02 * 0.02 * 0.02 / 6).epsilon(1e-12));
  CHECK(first_degenerate_triangle(m, 1e-12) == -1);
  // Open at its base (z = 0): the volume down to z = 0 is still the whole (the base adds nothing).
  m.triangles.erase(m.triangles.begin());
  CHECK(open_edges(m).size() == 3);
  CHECK(enclosed_volume_m3(m) == Approx(0.02 * 0.02 * 0.02 / 6).epsilon(1e-12));
  // Turned inside out, the volume is negative.
  SurfaceMesh inside_out = tetrahedron(0.02);
  for (auto& t : inside_out.triangles) std::swap(t[1], t[2]);
  CHECK(enclosed_volume_m3(inside_out) == Approx(-0.02 * 0.02 * 0.02 / 6).epsilon(1e-12));
}

TEST_CASE("an edge of three triangles, or run the same way by both, is not one outward surface", "[surface_mesh]") {
  CHECK(first_bad_edge(tetrahedron(0.02)).triangles == 0);
  // A face given twice: its edges belong to three triangles each.
  SurfaceMesh twice = tetrahedron(0.02);
  twice.triangles.push_back(twice.triangles[3]);
  const BadEdge doubled = first_bad_edge(twice);
  CHECK(doubled.triangles == 3);
  CHECK((doubled.edge == std::array<int, 2>{1, 2} || doubled.edge == std::array<int, 2>{1, 3} ||
         doubled.edge == std::array<int, 2>{2, 3}));
  // One face turned inward: closed, no edge of three, but the volume is no longer the
  // tetrahedron's; its edges are run the same way by both of their triangles.
  SurfaceMesh flipped = tetrahedron(0.02);
  std::swap(flipped.triangles[3][1], flipped.triangles[3][2]);
  CHECK(open_edges(flipped).empty());
  CHECK(enclosed_volume_m3(flipped) != Approx(0.02 * 0.02 * 0.02 / 6));
  const BadEdge inward = first_bad_edge(flipped);
  CHECK(inward.triangles == 2);
  // Open (a base left out): an edge of one triangle is not wrong here (the scene decides).
  SurfaceMesh open = tetrahedron(0.02);
  open.triangles.erase(open.triangles.begin());
  CHECK(first_bad_edge(open).triangles == 0);
}

TEST_CASE("a triangle smaller than the bound is found degenerate", "[surface_mesh]") {
  SurfaceMesh m = tetrahedron(0.02);
  m.vertices.push_back({0.02, 1e-9, 0});  // a sliver: area 1e-11 m^2 with vertices 0 and 1
  m.triangles.push_back({0, 1, 4});
  CHECK(first_degenerate_triangle(m, 1e-10) == 4);
  CHECK(first_degenerate_triangle(m, 1e-12) == -1);
}

TEST_CASE("the scene reads surface files through the reader set, and says so when none is", "[surface_mesh]") {
  static int calls = 0;
  const SurfaceFileReader fake = [](const std::string&) {
    ++calls;
    return tetrahedron(0.01);
  };
  const SurfaceFileReader before = set_surface_file_reader(fake);
  CHECK(read_surface_mesh("any.stl").triangles.size() == 4);
  CHECK(calls == 1);
  set_surface_file_reader(nullptr);
  CHECK_THROWS_WITH(read_surface_mesh("pattern.stl"),
                    Catch::Contains("pattern.stl") && Catch::Contains("reads no surface files"));
  set_surface_file_reader(before);  // what the test program's main set (VTK's readers, where built)
}
