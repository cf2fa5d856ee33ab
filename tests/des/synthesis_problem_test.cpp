#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>

#include "des/core/automaton.h"
#include "des/io/synthesis_problem.h"
#include "des/support/error.h"

using namespace des;
namespace fs = std::filesystem;

namespace {

// A problem directory with two component files, removed afterwards.
struct ProblemDir {
  fs::path path;
  explicit ProblemDir(const std::string& tag)
      : path(fs::temp_directory_path() /
             ("des_problem_test_" + std::to_string(::getpid()) + "_" + tag)) {
    fs::remove_all(path);
    fs::create_directories(path / "models");
    put("models/machine1.json", R"({"name": "M1",
      "events": [{"name": "a1", "controllable": true}, {"name": "b1", "controllable": false},
                 {"name": "f1", "controllable": false}],
      "states": ["idle", "busy", "down"], "initial": "idle", "marked": ["idle"],
      "transitions": [["idle", "a1", "busy"], ["busy", "b1", "idle"], ["busy", "f1", "down"]]})");
    put("models/machine2.gen", R"(<Generator name="M2">
<Alphabet> a2 +C+ b2 +c+ </Alphabet>
<States> idle busy </States>
<TransRel> idle a2 busy busy b2 idle </TransRel>
<InitStates> idle </InitStates>
<MarkedStates> idle </MarkedStates>
</Generator>
)");
    put("models/buffer.json", R"({"name": "B", "events": ["b1", "a2"], "states": 2,
      "initial": 0, "marked": [0], "transitions": [[0, "b1", 1], [1, "a2", 0]]})");
  }
  ~ProblemDir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
  std::string put(const std::string& name, const std::string& text) const {
    std::ofstream(path / name, std::ios::binary) << text;
    return (path / name).string();
  }
};

const char* const kInline = R"({"name": "M3", "events": ["a3", "b3"], "states": ["s", "t"],
  "initial": "s", "transitions": [["s", "a3", "t"], ["t", "b3", "s"]]})";

// Expects an InputError on `file` at `place` whose reason contains `reason`.
void require_error(const std::string& problem, const std::string& file, const std::string& place,
                   const std::string& reason) {
  try {
    read_synthesis_problem_file(problem);
    FAIL("no InputError");
  } catch (const InputError& e) {
    CHECK(e.file() == file);
    CHECK(e.place() == place);
    CHECK_THAT(e.reason(), Catch::Contains(reason));
  }
}

}  // namespace

TEST_CASE("a problem file names its components relative to its own directory") {
  ProblemDir dir("full");
  const std::string problem = dir.put("problem.json", std::string(R"({"name": "small factory",
    "plant": ["models/machine1.json", "models/machine2.gen", )") + kInline + R"(],
    "spec": ["models/buffer.json"],
    "controllable": ["a1", "a2"],
    "forbidden": [{"M1": "down", "M2": "busy"}, {"M3": "t"}],
    "options": {"closed": true, "minimize": true, "max_states": 5000}})");
  // Run from elsewhere: paths must not depend on the working directory.
  const fs::path cwd = fs::current_path();
  fs::current_path(fs::temp_directory_path());
  const SynthesisProblem p = read_synthesis_problem_file(problem);
  fs::current_path(cwd);

  CHECK(p.name == "small factory");
  REQUIRE(p.plants.size() == 3);
  CHECK(p.plants[0].name() == "M1");
  CHECK(p.plants[0].num_transitions() == 3);
  CHECK(p.plants[0].alphabet()[0].control == Control::controllable);
  CHECK(p.plants[1].name() == "M2");
  CHECK(p.plants[1].num_states() == 2);
  CHECK(p.plants[1].num_transitions() == 2);
  CHECK(p.plants[1].alphabet()[p.plants[1].alphabet().find("a2")].control == Control::controllable);
  CHECK(p.plants[2].name() == "M3");
  CHECK(p.plants[2].state_names() == std::vector<std::string>{"s", "t"});
  REQUIRE(p.specs.size() == 1);
  CHECK(p.specs[0].name() == "B");
  CHECK(p.specs[0].num_states() == 2);
  REQUIRE(p.controllable);
  CHECK(*p.controllable == std::vector<std::string>{"a1", "a2"});
  REQUIRE(p.forbidden.size() == 2);
  // Resolved to (plant index, state id): M1's "down" is state 2, M2's "busy" state 1.
  CHECK(p.forbidden[0] == ForbiddenStates{{0, 2}, {1, 1}});
  CHECK(p.forbidden[1] == ForbiddenStates{{2, 1}});
  CHECK(p.closed);
  CHECK(p.minimize);
  CHECK(p.max_states == 5000);
}

TEST_CASE("optional parts of a problem have defaults") {
  ProblemDir dir("minimal");
  const std::string problem = dir.put("p.json", R"({"plant": ["models/machine1.json"]})");
  const SynthesisProblem p = read_synthesis_problem_file(problem);
  CHECK(p.name.empty());
  CHECK(p.plants.size() == 1);
  CHECK(p.specs.empty());
  CHECK_FALSE(p.controllable);
  CHECK(p.forbidden.empty());
  CHECK_FALSE(p.closed);
  CHECK_FALSE(p.minimize);
  CHECK(p.max_states == 0);
  // Anonymous states are named by their id in forbidden patterns.
  const std::string anonymous = dir.put(
      "q.json", R"({"plant": ["models/buffer.json"], "forbidden": [{"B": "1"}]})");
  CHECK(read_synthesis_problem_file(anonymous).forbidden == std::vector<ForbiddenStates>{{{0, 1}}});
}

TEST_CASE("malformed problems are rejected with the pointer of the offending value") {
  ProblemDir dir("errors");
  auto check = [&](const std::string& text, const std::string& place, const std::string& reason) {
    INFO(text);
    const std::string file = dir.put("p.json", text);
    require_error(file, file, place, reason);
  };
  const std::string m1 = R"("models/machine1.json")";
  check(R"({"plant": [)" + m1 + R"(, "models/machine2.txt"]})", "/plant/1", ".json, .gen, .ads or .fsm");
  check(R"({"plant": [)" + m1 + R"(, {"events": [{"name": "x", "controlable": true}], "states": [], "transitions": []}]})",
        "/plant/1/events/0/controlable", "unknown key");
  check(R"({"plant": [)" + m1 + R"(, {"events": [], "states": []}]})", "/plant/1",
        "missing required key \"transitions\"");
  check(R"({"plant": [)" + m1 + R"(], "spec": [7]})", "/spec/0", "expected a file name or an automaton");
  check(R"({"spec": [)" + m1 + "]}", "", "missing required key \"plant\"");
  check(R"({"plant": []})", "/plant", "at least one");
  check(R"({"plant": )" + m1 + "}", "/plant", "expected an array");
  check(R"({"plant": [)" + m1 + R"(], "optons": {}})", "/optons", "unknown key");
  check(R"({"plant": [)" + m1 + R"(], "options": {"closed": 1}})", "/options/closed", "expected a boolean");
  check(R"({"plant": [)" + m1 + R"(], "options": {"minimize": "yes"}})", "/options/minimize",
        "expected a boolean");
  check(R"({"plant": [)" + m1 + R"(], "options": {"max_states": -3}})", "/options/max_states",
        "non-negative integer");
  check(R"({"plant": [)" + m1 + R"(], "options": {"max_states": 2.5}})", "/options/max_states",
        "non-negative integer");
  check(R"({"plant": [)" + m1 + R"(], "options": {"limit": 2}})", "/options/limit", "unknown key");
  check(R"({"plant": [)" + m1 + R"(], "options": [1]})", "/options", "expected an object");
  check(R"({"plant": [)" + m1 + R"(], "controllable": ["a1", "zz"]})", "/controllable/1",
        "event \"zz\" is in no plant or spec alphabet");
  check(R"({"plant": [)" + m1 + R"(], "controllable": ["a1", "a1"]})", "/controllable/1", "duplicate");
  check(R"({"plant": [)" + m1 + R"(], "controllable": [3]})", "/controllable/0", "expected a string");
  check(R"({"plant": [)" + m1 + R"(], "forbidden": [{"M1": "down"}, {"M9": "down"}]})",
        "/forbidden/1/M9", "no plant component is named \"M9\"");
  check(R"({"plant": [)" + m1 + R"(], "forbidden": [{"M1": "sleeping"}]})", "/forbidden/0/M1",
        "has no state \"sleeping\"");
  check(R"({"plant": [)" + m1 + R"(], "forbidden": [{"M1": 2}]})", "/forbidden/0/M1", "expected a string");
  check(R"({"plant": [)" + m1 + R"(], "forbidden": [{}]})", "/forbidden/0", "at least one");
  check(R"({"plant": [)" + m1 + ", " + m1 + R"(], "forbidden": [{"M1": "down"}]})",
        "/forbidden/0/M1", "more than one");
  check(R"({"plant": [)" + m1 + R"(], "forbidden": {"M1": "down"}})", "/forbidden", "expected an array");
  check(R"({"plant": [)" + m1 + R"(], "name": 5})", "/name", "expected a string");
  check(R"({"plant": [)" + m1 + R"(], "plant": []})", "/plant", "duplicate key");
  check(R"({"plant": [)" + m1 + R"(], "options": {"closed": true, "closed": false}})",
        "/options/closed", "duplicate key");
  check(R"({"plant": [)" + m1 + R"(, {"events": [], "states": [], "states": [], "transitions": []}]})",
        "/plant/1/states", "duplicate key");
  check(R"({"plant": [)" + m1 + R"(], "forbidden": [{"M1": "busy", "M1": "down"}]})", "/forbidden/0/M1",
        "duplicate key");
  check(R"({"plant": [)" + m1 + R"(, {"events": [{"name": "x", "name": "y"}], "states": [], "transitions": []}]})",
        "/plant/1/events/0/name", "duplicate key");
  check(R"({"plant": [)" + m1 + R"(], "options": {"max_states": )" + std::string(400, '9') + "}}",
        "/options/max_states", "number too large");
  check(R"({"plant": [)" + m1 + R"(], "options": {"max_states": 18446744073709551616}})",
        "/options/max_states", "non-negative integer");
  check("[1]", "", "expected an object");
  check("{\"plant\": [\n  " + m1 + ",\n  ", "line 3, column 3", "unexpected end of input");
}

TEST_CASE("errors inside a component file name that file") {
  ProblemDir dir("component");
  const std::string bad = dir.put("models/bad.json", R"({"events": ["a"], "states": ["p"],
    "transitions": [["p", "a", "q"]]})");
  const std::string problem = dir.put("p.json", R"({"plant": ["models/bad.json"]})");
  require_error(problem, bad, "/transitions/0/2", "undeclared state \"q\"");
  const std::string bad_gen = dir.put("models/bad.gen", "<Generator>\n<TransRel> p a </TransRel>\n</Generator>\n");
  const std::string problem2 = dir.put("p2.json", R"({"plant": ["models/bad.gen"]})");
  try {
    read_synthesis_problem_file(problem2);
    FAIL("no InputError");
  } catch (const InputError& e) {
    CHECK(e.file() == bad_gen);
    CHECK_THAT(e.place(), Catch::StartsWith("line "));
  }
  const std::string problem3 = dir.put("p3.json", R"({"plant": ["models/absent.json"]})");
  try {
    read_synthesis_problem_file(problem3);
    FAIL("no InputError");
  } catch (const InputError& e) {
    CHECK(e.file() == (dir.path / "models/absent.json").string());
  }
  try {
    read_synthesis_problem_file((dir.path / "nothing.json").string());
    FAIL("no InputError");
  } catch (const InputError& e) {
    CHECK(e.file() == (dir.path / "nothing.json").string());
    CHECK_THAT(e.reason(), Catch::Contains("cannot open"));
  }
}
