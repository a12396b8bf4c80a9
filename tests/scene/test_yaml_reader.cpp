// The YAML reading shared by scene and study files: keys used, refused by name and line.
#include <catch2/catch.hpp>

#include "scene/yaml_reader.hpp"

using namespace gsdem;
using Catch::Matchers::Contains;

TEST_CASE("a map read key by key: unknown and repeated keys, bad values, by name and line", "[yaml_reader]") {
  const std::string source = "f.yaml";
  const YAML::Node root = YAML::Load("a: 1\nb: {c: x}\n");
  MapReader top(root, "", source, "study");
  CHECK(top.get<double>("a", 0) == 1);
  MapReader b(top.child("b"), "b", source, "study");
  CHECK_THROWS_WITH(b.get<double>("c", 0), Contains("study 'f.yaml' line 2: b.c: expected a number, got 'x'"));
  CHECK_NOTHROW(top.check_all_used());
  MapReader typo(YAML::Load("a: 1\nzz: 2\n"), "", source);
  typo.get<double>("a", 0);
  CHECK_THROWS_WITH(typo.check_all_used(), Contains("scene 'f.yaml' line 2: zz: unknown key (known here: a)"));
  CHECK_THROWS_WITH(MapReader(YAML::Load("x: 1\ny: 2\nx: 3\n"), "", source), Contains("line 3: x: given twice (first on line 1)"));
  // A check made from the top names the key's own line.
  const YAML::Node deep = YAML::Load("top: 0\nmaterial:\n  restitution: 7\n");
  MapReader t(deep, "", source);
  CHECK_THROWS_WITH(t.fail("material.restitution", "bad"), Contains("scene 'f.yaml' line 3: material.restitution: bad"));
}

TEST_CASE("values given by --set carry no line of their own", "[yaml_reader]") {
  YAML::Node root = YAML::Load("a: 1\n");
  apply_override(root, "b.c=2");
  MapReader b(root["b"], "b", "f.yaml");
  CHECK_THROWS_WITH(b.fail("b.c", "bad"), Contains("scene 'f.yaml' (--set): b.c: bad"));
  CHECK_THROWS_WITH(apply_override(root, "a.x=1"), Contains("--set a.x: 'a' is a value (1), not a section"));
  CHECK_THROWS_WITH(load_yaml_file("no_such.yaml", "study"), Contains("study 'no_such.yaml': cannot open file"));
}
