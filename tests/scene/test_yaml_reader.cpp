// The YAML reading shared by scene and study files: keys used, refused by name and line.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>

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

TEST_CASE("an unknown key close to a known one: did you mean", "[yaml_reader]") {
  MapReader r(YAML::Load("friciton: 0.3\nrestitution: 0.5\n"), "material", "f.yaml");
  r.get<double>("friction", 0.5);
  r.get<double>("restitution", 0.5);
  CHECK_THROWS_WITH(r.check_all_used(), Contains("material.friciton: unknown key (did you mean 'friction'? known here: "
                                                 "friction, restitution)"));
  MapReader far(YAML::Load("colour: red\n"), "", "f.yaml");
  far.get<double>("friction", 0.5);
  CHECK_THROWS_WITH(far.check_all_used(), Contains("colour: unknown key (known here: friction)"));
}

TEST_CASE("the record: what was read, defaults included, sections and list elements in place", "[yaml_reader]") {
  const YAML::Node root = YAML::Load("a: 2\nsec: {b: x}\nlist: [{c: 1}, {c: 2}]\n");
  MapReader top(root, "", "f.yaml");
  top.get<double>("a", 0);
  top.get<int>("default_only", 7);  // not in the file: recorded at its default
  CHECK_FALSE(top.optional<double>("absent"));
  {
    MapReader sec = top.section("sec");
    sec.get<std::string>("b", "");
    sec.resolve("b", std::string("resolved"));
    sec.check_all_used();
  }
  {
    MapReader missing = top.section("missing");  // an absent section: all defaults
    missing.get<double>("d", 0.5);
    missing.check_all_used();
  }
  for (std::size_t k = 0; k < 2; ++k) {
    MapReader e = top.element("list", k);
    CHECK(e.get<int>("c", 0) == static_cast<int>(k + 1));
    CHECK_THROWS_WITH(e.fail(e.key("c"), "bad"), Contains("line 3: list." + std::to_string(k) + ".c: bad"));
    e.check_all_used();
  }
  top.check_all_used();
  const YAML::Node r = top.record();
  CHECK(r["a"].as<double>() == 2);
  CHECK(r["default_only"].as<int>() == 7);
  CHECK_FALSE(r["absent"]);
  CHECK(r["sec"]["b"].as<std::string>() == "resolved");
  CHECK(r["missing"]["d"].as<double>() == 0.5);
  REQUIRE(r["list"].size() == 2);
  CHECK(r["list"][1]["c"].as<int>() == 2);
}

TEST_CASE("a text that is not YAML is refused in a writer's words, with its line; a long value shown short", "[yaml_reader]") {
  // A file of this process's own in the temporary directory, removed again: nothing left behind,
  // and the test programs that share this test can run at once.
  const std::string file =
      (std::filesystem::temp_directory_path() / ("gsdem_test_bad_yaml_" + std::to_string(::getpid()) + ".yaml")).string();
  const auto refusal = [&](const std::string& text) {
    std::ofstream(file) << text;
    std::string said = "accepted";
    try {
      load_yaml_file(file, "scene");
    } catch (const SceneError& e) {
      said = e.what();
    }
    std::filesystem::remove(file);
    return said;
  };
  CHECK_THAT(refusal("a: {b: 1\nc: 2\n"), Contains("line") && Contains("a '{' without its closing '}'"));
  CHECK_THAT(refusal("a: [1, 2\n"), Contains("a '[' without its closing ']'"));
  CHECK_THAT(refusal("a: \"x\\q\"\n"), Contains("line 1") && Contains("unknown escape") && Contains("q"));
  CHECK_THAT(refusal("a: b: c\n"), Contains("line 1") && Contains("a ':' where no value can begin"));
  CHECK_THAT(refusal("a: *nothing\n"), Contains("'*name' with no '&name'"));
  // Nested 1000 deep.
  CHECK_THAT(refusal("a: " + std::string(1000, '[') + std::string(1000, ']') + "\n"),
             Contains("line 1: nested") && Contains("deeper than a scene can be"));
  // None of yaml-cpp's own words.
  for (const std::string& text : {"a: {b: 1\nc: 2\n", "a: [1, 2\n", "a: b: c\n"})
    CHECK_THAT(refusal(text), !Contains("not found") && !Contains("illegal") && !Contains("flow"));
  // A value 100 KB long is shown by its start and its length.
  const YAML::Node root = YAML::Load("a: " + std::string(100000, 'x') + "\n");
  MapReader r(root, "", "f.yaml");
  CHECK_THROWS_WITH(r.get<double>("a", 0), Contains("got 'xxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxx... (100000 characters)'"));
}
