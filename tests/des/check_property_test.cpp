// des check's one entry point: each property reaches its check, and the report names the
// conflicting subset as the caller names the inputs, else by position; undecided
// nonconflict is a ResourceLimit.

#include <catch2/catch.hpp>

#include <string>
#include <vector>

#include "build_automaton.h"
#include "des/checks/check_property.h"
#include "des/support/error.h"

using namespace des;

namespace {

// a then b, and b then a: together they block at once.
Automaton sequence(const std::string& name, const std::string& first, const std::string& second) {
  return test::build(name, 3, {{0, first, 1}, {1, second, 2}}, {2});
}

}  // namespace

TEST_CASE("check_property names a conflicting subset by the caller's names or positions") {
  const Automaton a = sequence("A", "a", "b"), b = sequence("B", "b", "a");
  const Automaton c = test::build("C", 1, {{0, "c", 0}}, {0});
  CheckRequest request;
  request.property = Property::nonconflicting;
  request.inputs = {&a, &b, &c};
  const CheckResult by_position = check_property(request);
  const nlohmann::json line = to_json(by_position);
  CHECK(line["holds"] == false);
  CHECK(line["method"] == "explicit");
  CHECK(line["witness"] == nlohmann::json::array());
  CHECK(line["conflicting_subset"] == nlohmann::json::array({0, 1}));
  CHECK(failure_message(by_position) ==
        "nonconflicting: does not hold: " + by_position.verdict.explanation +
            "; these conflict by themselves: 0 1");
  request.names.inputs = {"a.json", "b.json", "c.json"};
  const CheckResult by_name = check_property(request);
  CHECK(to_json(by_name)["conflicting_subset"] == nlohmann::json::array({"a.json", "b.json"}));
  CHECK(failure_message(by_name).find("themselves: a.json b.json") != std::string::npos);
}

TEST_CASE("check_property's line has only property and holds when the property holds") {
  const Automaton a = sequence("A", "a", "b");
  CheckRequest request;
  request.property = Property::equivalent;
  request.inputs = {&a, &a};
  const CheckResult result = check_property(request);
  CHECK(to_json(result) == nlohmann::json({{"property", "equivalent"}, {"holds", true}}));
  CHECK(failure_message(result).empty());
}

TEST_CASE("check_property names the supervisor with an event no plant has as the caller does") {
  const Automaton plant = sequence("G", "a", "b");
  const Automaton supervisor = test::build("S", 1, {{0, "zz", 0}}, {0});
  CheckRequest request;
  request.property = Property::normal;
  request.plants = {&plant};
  request.supervisor = &supervisor;
  request.names.supervisor = "sup.json";
  try {
    check_property(request);
    FAIL("accepted a supervisor event that no plant has");
  } catch (const InputError& e) {
    CHECK(e.file() == "sup.json");
    CHECK(e.reason() == "event 'zz' is in no plant component's alphabet");
  }
}

TEST_CASE("nonconflict undecided within the bounds is a ResourceLimit") {
  // Nondeterministic, so the symbolic check cannot decide what the bounds leave open.
  const Automaton n = test::build("N", 3, {{0, "a", 1}, {0, "a", 2}, {1, "b", 0}, {2, "c", 0}}, {0});
  CheckRequest request;
  request.property = Property::nonconflicting;
  request.inputs = {&n, &n};
  request.max_states = 1;
  CHECK_THROWS_WITH(check_property(request), Catch::StartsWith("nonconflicting: undecided: "));
}

TEST_CASE("parse_property takes the subcommands' names and lists them otherwise") {
  for (Property p : {Property::controllable, Property::normal, Property::observable,
                     Property::nonblocking, Property::nonconflicting, Property::equivalent,
                     Property::control_equivalent})
    CHECK(parse_property(property_name(p), "check") == p);
  CHECK_THROWS_WITH(parse_property("blocking", "check"),
                    Catch::Contains("unknown property 'blocking'") && Catch::Contains("control-equivalent"));
}
