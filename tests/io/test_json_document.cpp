// The JSON reader (io/json_document.h) on its own, on text written here: the line of every field,
// typed reads, and each refusal at its file, line and field.
#include <catch2/catch.hpp>

#include "input_refusal.h"
#include "io/json_document.h"

using namespace amr;

namespace {
const char* const kFile = "test.json";
const Range kMetres{0, 10, "m", "a test's bound"};
constexpr int kAllLines = 8;  // lines kept for values this deep: every value here

JsonDocument doc(const std::string& text) { return JsonDocument({kFile, text}, kAllLines); }

void refused(const std::function<void()>& read, int line, const std::string& field,
             const std::string& expected) {
  test::refusedAt(read, {kFile, line, field}, expected);
}

// Line 1 the object, 2 a name, 3 a number, 4-7 a list of two objects, 8 a flag.
const char* const kOrder =
    "{\n"
    "  \"orderId\": \"o-1\",\n"
    "  \"length\": 2.5,\n"
    "  \"nodes\": [\n"
    "    {\"x\": 1, \"seq\": 0},\n"
    "    {\"x\": 12, \"seq\": -3, \"typo\": true}\n"
    "  ],\n"
    "  \"final\": \"yes\"\n"
    "}\n";
}  // namespace

TEST_CASE("json reader: typed values and the line of each field") {
  const JsonDocument d = doc(kOrder);
  const JsonObject o(d, d.root(), {});
  CHECK(o.requiredText("orderId") == "o-1");
  CHECK(o.requiredNumber("length", kMetres) == 2.5);
  CHECK_FALSE(o.number("absent", kMetres).has_value());
  CHECK_FALSE(o.flag("absent").has_value());
  CHECK(o.at("length").line == 3);
  CHECK(o.at("length").field == "length");
  const JsonPath second = JsonPath{}.key("nodes").index(1);
  CHECK(second.pointer == "/nodes/1");
  CHECK(second.field == "nodes[1]");
  const JsonObject n(d, d.root()["nodes"][1], second);
  CHECK(n.at("x").line == 6);
  CHECK(n.at("x").field == "nodes[1].x");
  CHECK(
      JsonObject(d, d.root()["nodes"][0], JsonPath{}.key("nodes").index(0)).wholeNumber("seq", 0) ==
      0);
}

TEST_CASE("json reader: lines kept only to the depth asked, then the nearest ancestor's") {
  const JsonDocument d({kFile, kOrder}, 1);  // the top level's fields only
  CHECK(d.at(JsonPath{}.key("length")).line == 3);
  const InputLocation x = d.at(JsonPath{}.key("nodes").index(1).key("x"));
  CHECK(x.line == 4);  // "nodes" began on line 4
  CHECK(x.field == "nodes[1].x");
}

TEST_CASE("json reader: wrong types, ranges, unknown and missing fields refused at their line") {
  const JsonDocument d = doc(kOrder);
  const JsonObject o(d, d.root(), {});
  const JsonObject n(d, d.root()["nodes"][1], JsonPath{}.key("nodes").index(1));
  refused([&] { o.requiredNumber("orderId", kMetres); }, 2, "orderId", "a number");
  refused([&] { o.requiredText("length"); }, 3, "length", "a string");
  refused([&] { o.flag("final"); }, 8, "final", "true or false");
  refused([&] { n.requiredNumber("x", kMetres); }, 6, "nodes[1].x", "[0, 10] m");
  refused([&] { n.wholeNumber("seq", 0); }, 6, "nodes[1].seq", "a whole number >= 0");
  refused([&] { o.wholeNumber("length", 0); }, 3, "length", "a whole number");
  refused([&] { n.onlyKeys({"seq", "x"}, "a node"); }, 6, "nodes[1].typo", "a field of a node");
  refused([&] { o.requiredText("orderUpdateId"); }, 1, "", "'orderUpdateId' (it is required)");
  refused([&] { JsonObject(d, d.root()["nodes"], JsonPath{}.key("nodes")); }, 4, "nodes",
          "an object");
}

TEST_CASE("json reader: what the parser refuses, with the line") {
  refused([] { doc("{\n  \"a\": 1,\n  \"a\": 2\n}\n"); }, 3, "a",
          "each key once in an object (first given on line 2)");
  refused([] { doc("{\n  \"a\": [1, 2,,]\n}\n"); }, 2, "", "valid JSON");
  refused([] { doc("{\n  \"a\": 1e999\n}\n"); }, 2, "a", "a finite number");
  std::string deep = "{\"a\": ";
  for (int i = 0; i < 20; ++i) deep += "[";
  for (int i = 0; i < 20; ++i) deep += "]";
  refused([&] { doc(deep + "}"); }, 1, "a[0][0][0][0][0][0][0][0][0][0][0][0][0][0][0]",
          "nested at most 16 deep");
}
