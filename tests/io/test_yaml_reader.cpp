// The YAML reader (io/yaml_reader.h) on its own, on text written here: each refusal names the
// file, the line and the dotted field, and each typed read gives the value the text holds.
#include <catch2/catch.hpp>

#include "input_refusal.h"
#include "io/yaml_reader.h"

using namespace amr;

namespace {
const char* const kFile = "test.yaml";
const Range kMetres{0, 10, "m", "a test's bound"};

YamlMap mapOf(const std::string& text) { return YamlMap(parseYaml(text, kFile), kFile, ""); }

void refused(const std::function<void()>& read, int line, const std::string& field,
             const std::string& expected) {
  test::refusedAt(read, {kFile, line, field}, expected);
}
}  // namespace

TEST_CASE("yaml reader: typed values as the text gives them") {
  const YamlMap m = mapOf(
      "dt_s: 0.002\n"
      "name: square\n"
      "steps: -12\n"
      "on: true\n"
      "points: [[0, 0], [1.5, 2]]\n"
      "values: [1, 2.5]\n"
      "names: [a, b]\n"
      "floor:\n"
      "  grade_percent: 5\n");
  CHECK(m.number("dt_s") == 0.002);
  CHECK(m.number("missing", 7.5) == 7.5);
  CHECK(m.text("name") == "square");
  CHECK(m.choice("name", {"circle", "square"}, "circle") == "square");
  CHECK(m.integer("steps", 0, {-100, 100, "", "a test's bound"}) == -12);
  CHECK(m.flag("on", false));
  const auto p = m.points("points", kMetres);
  REQUIRE(p.size() == 2);
  CHECK(p[1].x() == 1.5);
  CHECK(p[1].y() == 2);
  CHECK(m.numbers("values", kMetres) == std::vector<double>{1, 2.5});
  CHECK(m.texts("names") == std::vector<std::string>{"a", "b"});
  CHECK(m.keys().front() == "dt_s");
  const YamlMap floor = m.map("floor");
  CHECK(floor.number("grade_percent") == 5);
  CHECK(floor.pathOf("grade_percent") == "floor.grade_percent");
  CHECK(floor.at("grade_percent").line == 9);
  CHECK_NOTHROW(floor.finish());
  CHECK_NOTHROW(m.finish());  // every key was read
}

TEST_CASE("yaml reader: wrong types are refused at their line and field") {
  const YamlMap m = mapOf(
      "dt_s: fast\n"             // 1
      "steps: 2.5\n"             // 2
      "on: maybe\n"              // 3
      "floor:\n"                 // 4
      "  friction: [1]\n"        // 5
      "points: [[0, 0], [1]]\n"  // 6
      "mode: round\n"            // 7
      "values: [1, x]\n");       // 8
  refused([&] { m.number("dt_s"); }, 1, "dt_s", "a number");
  refused([&] { m.integer("steps", 1, {0, 9, "", "a test's bound"}); }, 2, "steps", "an integer");
  refused([&] { m.flag("on", false); }, 3, "on", "true or false");
  refused([&] { m.map("floor").number("friction"); }, 5, "floor.friction", "a number");
  refused([&] { m.points("points", kMetres); }, 6, "points[1]", "a point [x, y]");
  refused(
      [&] {
        m.choice("mode", {"sharp", "smooth"}, "sharp");
      },
      7, "mode", "one of sharp | smooth");
  refused([&] { m.numbers("values", kMetres); }, 8, "values[1]", "a number");
  refused([&] { m.text("floor"); }, 5, "floor", "a text value");
}

TEST_CASE("yaml reader: ranges, required and unknown keys, repeats, empty values") {
  const YamlMap m = mapOf(
      "length_m: 12\n"
      "count: 10\n"
      "speed: .inf\n"
      "typo_key: 1\n");
  refused([&] { m.number("length_m", kMetres); }, 1, "length_m", "[0, 10] m");
  refused([&] { m.integer("count", 1, {0, 9, "", "a test's bound"}); }, 2, "count", "[0, 9]");
  refused([&] { m.number("speed"); }, 3, "speed", "finite");
  refused([&] { m.number("absent"); }, 1, "absent", "required");  // at its mapping's line
  // Every key above was asked for, refused or not; the misspelt one never was.
  refused([&] { m.finish(); }, 4, "typo_key", "a known key");
  refused([&] { mapOf("a: 1\nb: 2\na: 3\n"); }, 3, "a", "each key once (first given on line 1)");
  refused([&] { mapOf("a: 1\nb:\n"); }, 2, "b", "a value");
}

TEST_CASE("yaml reader: what the parser refuses, with the line") {
  refused([] { parseYaml("a: 1\n  b: [\n", kFile); }, 2, "", "valid YAML");
  refused([] { parseYaml("- 1\n- 2\n", kFile); }, 1, "", "a YAML mapping");
  refused([] { parseYaml("a: 1\n---\nb: 2\n", kFile); }, 2, "", "one YAML document");
  refused([] { parseYaml("a: !!binary aGk=\n", kFile); }, 1, "", "without YAML tags");
  std::string deep = "a: ";
  for (int i = 0; i < 20; ++i) deep += "[";
  for (int i = 0; i < 20; ++i) deep += "]";
  refused([&] { parseYaml(deep + "\n", kFile); }, 1, "", "nested at most 16 deep");
}
