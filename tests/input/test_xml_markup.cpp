// The markup check before VTK's XML parser reads a file (input/xml_markup.hpp): the nesting depth
// and the NumberOf... counts, from the markup before any appended binary data.
#include <catch2/catch.hpp>

#include <fstream>
#include <string>

#include "input/xml_markup.hpp"

using namespace gsdem;

namespace {
std::string written(const std::string& name, const std::string& text) {
  std::ofstream(name, std::ios::binary) << text;
  return name;
}

std::string nested(int depth) {
  std::string t = "<?xml version=\"1.0\"?>\n<!-- a comment <b> -->\n";
  for (int k = 0; k < depth; ++k) t += "<a n=\"1\">";
  t += "<leaf/>";
  for (int k = 0; k < depth; ++k) t += "</a>";
  return t;
}
}  // namespace

TEST_CASE("XML nested up to the limit passes, one level more is named", "[xml_markup]") {
  // The declaration, the comment and the empty <leaf/> open no level.
  CHECK(xml_markup_problem(written("depth_ok.vtp", nested(kMaxXmlDepth))).empty());
  CHECK(xml_markup_problem(written("depth_over.vtp", nested(kMaxXmlDepth + 1))) ==
        "depth_over.vtp: XML elements nested more than 64 deep: damaged");
  // Siblings do not add up: a thousand pieces one after another are 2 deep.
  std::string siblings = "<VTKFile>";
  for (int k = 0; k < 1000; ++k) siblings += "<Piece NumberOfPoints=\"3\"></Piece>";
  CHECK(xml_markup_problem(written("siblings.pvtp", siblings + "</VTKFile>")).empty());
}

TEST_CASE("a NumberOf attribute must be a count", "[xml_markup]") {
  const std::string piece = "<VTKFile><PolyData><Piece NumberOfPoints=\"%\" NumberOfVerts=\"0\">";
  const auto with = [&](const std::string& v) {
    std::string t = piece;
    return written("count.vtp", t.replace(t.find('%'), 1, v));
  };
  CHECK(xml_markup_problem(with("300")).empty());
  CHECK(xml_markup_problem(with("-7")) == "count.vtp: NumberOfPoints=\"-7\" is not a count: damaged");
  CHECK_THAT(xml_markup_problem(with("1e9")), Catch::Contains("is not a count"));
  CHECK_THAT(xml_markup_problem(with("")), Catch::Contains("is not a count"));
  CHECK_THAT(xml_markup_problem(with("99999999999999999999")), Catch::Contains("is not a count"));
}

TEST_CASE("the appended binary data is not markup", "[xml_markup]") {
  // Bytes after <AppendedData may be anything, '<' and NumberOf text included.
  std::string t = "<VTKFile><PolyData><Piece NumberOfPoints=\"1\"></Piece></PolyData><AppendedData encoding=\"raw\">_";
  t += std::string(200, '<') + "NumberOfPoints=\"-1\"" + "</AppendedData></VTKFile>";
  CHECK(xml_markup_problem(written("appended.vtp", t)).empty());
}
