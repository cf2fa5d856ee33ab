// The validating JSON layer (des/support/json_input.h): duplicate keys at any depth, numbers
// beyond a double and syntax errors as InputError with their place, and the typed views'
// failures naming the JSON pointer (RFC 6901) of the value.

#include <catch2/catch.hpp>

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "des/support/error.h"
#include "des/support/json_input.h"

using namespace des;
using json = nlohmann::json;

namespace {

const std::string kFile = "t.json";

template <typename Body>
void require_error(Body body, const std::string& place, const std::string& reason) {
  try {
    body();
    FAIL("no InputError");
  } catch (const InputError& e) {
    CHECK(e.file() == kFile);
    CHECK(e.place() == place);
    CHECK_THAT(e.reason(), Catch::Contains(reason));
  }
}

void require_parse_error(const std::string& text, const std::string& place, const std::string& reason) {
  INFO(text);
  require_error([&] { parse_json(text, kFile); }, place, reason);
}

}  // namespace

TEST_CASE("documents parse to the DOM nlohmann would build") {
  const std::string text =
      R"({"a": [1, -2, 2.5, "x", true, null, {"b": []}], "c": {}, "d": 18446744073709551615})";
  CHECK(parse_json(text, kFile) == json::parse(text));
  CHECK(parse_json("7", kFile) == json(7));
  CHECK(parse_json(R"("s")", kFile) == json("s"));
}

TEST_CASE("a key given twice in one object is refused at any depth") {
  require_parse_error(R"({"Rm": -7, "Rm": 50})", "/Rm", "duplicate key");
  require_parse_error(R"({"a": [{"b": 1}, {"c": 1, "d": 2, "c": 3}]})", "/a/1/c", "duplicate key");
  require_parse_error(R"({"a": {"b": {"c": [[], [0, {"e/~": 1, "e/~": 1}]]}}})", "/a/b/c/1/1/e~1~0",
                      "duplicate key");
  // The same key in different objects is no duplicate.
  CHECK_NOTHROW(parse_json(R"({"a": {"k": 1}, "b": {"k": 2}, "k": [{"k": 3}, {"k": 4}]})", kFile));
}

TEST_CASE("numbers beyond a double are refused at their pointer") {
  const std::string huge(400, '9');
  require_parse_error(R"({"x": [1, )" + huge + "]}", "/x/1", "number too large");
  require_parse_error(R"({"x": {"y": -)" + huge + "}}", "/x/y", "number too large");
  require_parse_error("[[0], 1e400]", "/1", "number too large");
  require_parse_error("1e400", "", "number too large");
  // Integers beyond 64 bits that a double holds are numbers, like in nlohmann.
  CHECK(parse_json("[123456789012345678901234567890]", kFile)[0].is_number_float());
}

TEST_CASE("syntax errors name line and column") {
  require_parse_error("{\"a\": [1,\n 2,\n", "line 3, column 1", "unexpected end of input");
  require_parse_error("{\"a\" 1}", "line 1, column 6", "syntax error");
  require_parse_error("", "line 1, column 1", "syntax error");
  require_parse_error("[1] 2", "line 1, column 5", "syntax error");
}

TEST_CASE("files that cannot be read name the file") {
  try {
    read_json_file("/nonexistent/dir/t.json");
    FAIL("no InputError");
  } catch (const InputError& e) {
    CHECK(e.file() == "/nonexistent/dir/t.json");
    CHECK(e.place().empty());
    CHECK_THAT(e.reason(), Catch::Contains("cannot open file"));
  }
}

TEST_CASE("typed getters name the pointer of a value that does not fit") {
  const json document = parse_json(
      R"({"s": "x", "b": true, "f": 2.5, "i": -3, "u": 300, "big": 18446744073709551615,
          "list": [0, [1, "two"]]})",
      kFile);
  JsonObject root = JsonValue(document, kFile).object();
  CHECK(root.required("s").string() == "x");
  CHECK(root.required("b").boolean());
  CHECK(root.required("f").number() == 2.5);
  CHECK(root.required("i").integer<int>() == -3);
  CHECK(root.required("u").integer<std::uint16_t>() == 300);
  CHECK(root.required("big").integer<std::uint64_t>() == std::numeric_limits<std::uint64_t>::max());
  const std::vector<JsonValue> list = root.required("list").array();
  REQUIRE(list.size() == 2);
  CHECK(list[1].array()[1].pointer() == "/list/1/1");
  CHECK(list[1].array()[1].string() == "two");

  require_error([&] { root.required("s").number(); }, "/s", "expected a number");
  require_error([&] { root.required("f").string(); }, "/f", "expected a string");
  require_error([&] { root.required("i").boolean(); }, "/i", "expected a boolean");
  require_error([&] { root.required("f").integer<int>(); }, "/f", "expected an integer");
  require_error([&] { root.required("i").integer<unsigned>(); }, "/i", "expected a non-negative integer");
  require_error([&] { root.required("f").integer<std::size_t>(); }, "/f", "expected a non-negative integer");
  require_error([&] { root.required("u").integer<std::uint8_t>(); }, "/u", "integer too large");
  require_error([&] { root.required("big").integer<std::int64_t>(); }, "/big", "integer too large");
  CHECK(root.required("i").integer<std::int8_t>() == -3);
  require_error([&] { JsonValue(json(-300), kFile, "/n").integer<std::int8_t>(); }, "/n",
                "integer too small");
  require_error([&] { list[1].array()[1].integer<int>(); }, "/list/1/1", "expected an integer");
  require_error([&] { list[0].array("expected a list of points"); }, "/list/0",
                "expected a list of points");
  require_error([&] { list[0].object(); }, "/list/0", "expected an object");
}

TEST_CASE("non-finite numbers, which only a DOM built in code holds, are refused") {
  const json nan = std::numeric_limits<double>::quiet_NaN();
  const json inf = -std::numeric_limits<double>::infinity();
  require_error([&] { JsonValue(nan, kFile, "/x").number(); }, "/x", "expected a finite number");
  require_error([&] { JsonValue(inf, kFile, "/y/0").number(); }, "/y/0", "expected a finite number");
}

TEST_CASE("an object view refuses keys its reader did not ask for") {
  const json document = parse_json(R"({"a": 1, "b": {"c": 2, "d~/": 3}, "z": 0})", kFile);
  JsonObject root = JsonValue(document, kFile).object();
  CHECK(root.required("a").integer<int>() == 1);
  CHECK_FALSE(root.optional("absent"));
  JsonObject b = root.required("b").object();
  CHECK(b.optional("c")->pointer() == "/b/c");
  require_error([&] { b.reject_other_keys(); }, "/b/d~0~1", "unknown key");
  require_error([&] { root.reject_other_keys(); }, "/z", "unknown key");
  CHECK(root.optional("z"));
  CHECK_NOTHROW(root.reject_other_keys());
  require_error([&] { b.required("e"); }, "/b", "missing required key \"e\"");
  require_error([&] { root.required("e"); }, "", "missing required key \"e\"");
  const auto members = b.members();
  REQUIRE(members.size() == 2);
  CHECK(members[1].first == "d~/");
  CHECK(members[1].second.pointer() == "/b/d~0~1");
  CHECK(members[1].second.integer<int>() == 3);
}
