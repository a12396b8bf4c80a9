// Surfaces read from files (input/surface_file.hpp): STL (ASCII and binary) and VTK polydata,
// points merged so that the triangles share their edges, and the volume a closed surface encloses.
#include <catch2/catch.hpp>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>

#include <vtkPolyData.h>
#include <vtkSTLReader.h>
#include <vtkSTLWriter.h>
#include <vtkSmartPointer.h>
#include <vtkXMLPolyDataWriter.h>

#include "input/surface_file.hpp"
#include "support.hpp"

using namespace gsdem;

TEST_CASE("the example step pattern is read closed, with the volume of its profile", "[surface_file]") {
  const SurfaceMesh m = read_surface_file(test::example("patterns/step.stl"));  // binary STL
  CHECK(m.triangles.size() == 3272);
  // Closed: the points each triangle repeats in the file are merged, so the triangles share edges
  // (a closed triangulated surface of genus 0 has V - E + F = 2, E = 3F / 2).
  CHECK(open_edges(m).empty());
  CHECK(static_cast<double>(m.vertices.size()) == m.triangles.size() / 2.0 + 2);
  CHECK(first_degenerate_triangle(m, 1e-12) == -1);
  // 70 x 12 + 35 x 12 mm^2 of profile, 40 mm long; the facets face out: positive.
  CHECK(enclosed_volume_m3(m) == Approx((70 * 12 + 35 * 12) * 40.0).epsilon(1e-12));
}

TEST_CASE("ASCII STL and VTK polydata read as the binary STL does", "[surface_file]") {
  const std::string binary = test::example("patterns/pocket.stl");
  const SurfaceMesh a = read_surface_file(binary);
  auto reader = vtkSmartPointer<vtkSTLReader>::New();
  reader->SetFileName(binary.c_str());
  auto ascii = vtkSmartPointer<vtkSTLWriter>::New();
  ascii->SetInputConnection(reader->GetOutputPort());
  ascii->SetFileTypeToASCII();
  ascii->SetFileName("pocket_ascii.stl");
  REQUIRE(ascii->Write() == 1);
  auto vtp = vtkSmartPointer<vtkXMLPolyDataWriter>::New();
  vtp->SetInputConnection(reader->GetOutputPort());
  vtp->SetFileName("pocket.vtp");
  REQUIRE(vtp->Write() == 1);
  for (const char* file : {"pocket_ascii.stl", "pocket.vtp"}) {
    const SurfaceMesh b = read_surface_file(file);
    INFO(file);
    CHECK(b.triangles.size() == a.triangles.size());
    CHECK(b.vertices.size() == a.vertices.size());
    CHECK(open_edges(b).empty());
    CHECK(enclosed_volume_m3(b) == Approx(enclosed_volume_m3(a)).epsilon(1e-6));  // ASCII: 6 digits
  }
  CHECK(enclosed_volume_m3(a) == Approx((60 * 36 - 12 * 30) * 40.0).epsilon(1e-12));
}

TEST_CASE("an open surface shows its open edges; a missing or foreign file is an error naming it", "[surface_file]") {
  const SurfaceMesh m = read_surface_file(test::source_file("tests/fixtures/patterns/open_cube.stl"));
  CHECK(m.triangles.size() == 10);
  CHECK(open_edges(m).size() == 4);  // the missing top's four edges
  // Open at its top, the divergence theorem gives the volume up to a cap through the origin's
  // plane: not the cube's, which is why the scene refuses open patterns off the bottom.
  CHECK_THROWS_WITH(read_surface_file("no_such.stl"), Catch::Contains("no such file: no_such.stl"));
  {
    std::ofstream("not_a_mesh.txt") << "hello\n";
  }
  CHECK_THROWS_WITH(read_surface_file("not_a_mesh.txt"), Catch::Contains("not a surface file gsdem reads"));
  {
    std::ofstream("empty.stl") << "solid empty\nendsolid empty\n";
  }
  CHECK_THROWS_WITH(read_surface_file("empty.stl"), Catch::Contains("no triangles"));
}

TEST_CASE("a damaged surface file is refused with what is wrong, before VTK reads it", "[surface_file]") {
  const std::string step = test::example("patterns/step.stl");  // binary, 3272 triangles
  std::string bytes;
  {
    std::ifstream in(step, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), {});
  }
  const auto write = [](const std::string& name, const std::string& data) {
    std::ofstream(name, std::ios::binary) << data;
    return name;
  };
  const auto with_count = [&](std::uint32_t count, std::string header) {
    std::string b = bytes;
    header.resize(80, ' ');
    b.replace(0, 80, header);
    std::memcpy(&b[80], &count, 4);
    return b;
  };
  // A count beyond the file: refused, also behind a header that begins with "solid".
  CHECK_THROWS_WITH(read_surface_file(write("count_high.stl", with_count(2147483647u, "binary"))),
                    Catch::Contains("header counts 2147483647 triangles") && Catch::Contains("cut short or damaged"));
  CHECK_THROWS_WITH(read_surface_file(write("count_high_solid.stl", with_count(4000, "solid exported by CAD"))),
                    Catch::Contains("header counts 4000 triangles"));
  // A count below it (files in the wild say 0): read to the end, as VTK does.
  CHECK(read_surface_file(write("count_zero.stl", with_count(0, "solid exported by CAD"))).triangles.size() == 3272);
  CHECK_THROWS_WITH(read_surface_file(write("cut_short.stl", bytes.substr(0, bytes.size() - 20))),
                    Catch::Contains("cut short or damaged"));
  // VTK's complaint in one line, without its banner.
  try {
    read_surface_file(write("not_xml.vtp", "hello\n"));
    FAIL("read");
  } catch (const std::exception& e) {
    const std::string what = e.what();
    CHECK_THAT(what, Catch::StartsWith("not_xml.vtp: not readable: "));
    CHECK_THAT(what, !Catch::Contains("ERROR: In") && !Catch::Contains("\n"));
  }
  // ASCII keywords in capitals count their facets too: a triangle with two equal corners is found.
  const std::string capitals =
      "SOLID T\nFACET NORMAL 0 0 1\nOUTER LOOP\nVERTEX 0 0 0\nVERTEX 1 0 0\nVERTEX 0 1 0\nENDLOOP\nENDFACET\n"
      "FACET NORMAL 0 0 1\nOUTER LOOP\nVERTEX 0 0 0\nVERTEX 0 0 0\nVERTEX 0 1 0\nENDLOOP\nENDFACET\nENDSOLID T\n";
  CHECK_THROWS_WITH(read_surface_file(write("capitals.stl", capitals)), Catch::Contains("1 triangles have two equal corners"));
  CHECK_THROWS_WITH(read_surface_file("."), Catch::Contains(".: is a directory"));
  // XML nested 100000 deep overflowed VTK's parser (a segfault); a negative count it allocated for.
  std::string deep = "<?xml version=\"1.0\"?><VTKFile type=\"PolyData\">";
  for (int k = 0; k < 100000; ++k) deep += "<a>";
  CHECK_THROWS_WITH(read_surface_file(write("deep.vtp", deep)), Catch::Contains("deep.vtp: XML elements nested more than 64"));
  CHECK_THROWS_WITH(read_surface_file(write("negative.vtp", "<VTKFile><PolyData><Piece NumberOfPoints=\"-8\">")),
                    Catch::Contains("negative.vtp: NumberOfPoints=\"-8\" is not a count"));
}

TEST_CASE("a sliver triangle is found by its area", "[surface_file]") {
  SurfaceMesh m;
  m.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {2, 0, 0}};
  m.triangles = {{0, 1, 2}, {0, 1, 3}};  // the second is a line
  CHECK(first_degenerate_triangle(m, 1e-12) == 1);
}
