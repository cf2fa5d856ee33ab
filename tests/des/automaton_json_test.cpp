#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdint>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "automaton_equality.h"
#include "des/core/automaton.h"
#include "des/io/automaton_json.h"
#include "des/support/error.h"

using namespace des;

namespace {

using des::test::require_equal;

Automaton parse(const std::string& text) {
  std::istringstream in(text);
  return read_automaton_json(in, "t.json");
}

std::string write(const Automaton& a, bool state_names = true) {
  std::ostringstream out;
  write_automaton_json(out, a, JsonWriteOptions{state_names});
  return out.str();
}

// Expects an InputError on t.json at `place` whose reason contains `reason`.
void require_error(const std::string& text, const std::string& place, const std::string& reason) {
  INFO("input: " << text);
  try {
    parse(text);
    FAIL("no InputError");
  } catch (const InputError& e) {
    CHECK(e.file() == "t.json");
    CHECK(e.place() == place);
    CHECK_THAT(e.reason(), Catch::Contains(reason));
  }
}

Event event(const std::string& name, Control control, bool observable = true) {
  Event e{name};
  e.control = control;
  e.observable = observable;
  return e;
}

}  // namespace

TEST_CASE("the named form is read as written") {
  Automaton a = parse(R"({"name": "M1",
    "events": [{"name": "a1", "controllable": true, "observable": true}, {"name": "b1"},
               {"name": "f", "controllable": false, "observable": false}, "r"],
    "states": ["idle", "busy", "down"],
    "initial": "idle",
    "marked": ["idle"],
    "transitions": [["idle", "a1", "busy"], ["busy", "b1", "idle"], ["busy", "f", "down"],
                    ["down", "r", "idle"]]})");
  CHECK(a.name() == "M1");
  REQUIRE(a.alphabet().size() == 4);
  CHECK(a.alphabet()[0].name == "a1");
  CHECK(a.alphabet()[0].control == Control::controllable);
  CHECK(a.alphabet()[1].control == Control::unspecified);
  CHECK(a.alphabet()[1].observable);
  CHECK(a.alphabet()[2].control == Control::uncontrollable);
  CHECK_FALSE(a.alphabet()[2].observable);
  CHECK(a.alphabet()[3].name == "r");
  CHECK(a.alphabet()[3].control == Control::unspecified);
  CHECK(a.state_names() == std::vector<std::string>{"idle", "busy", "down"});
  CHECK(a.initial_states() == std::vector<StateId>{0});
  CHECK(a.marked() == std::vector<std::uint8_t>{1, 0, 0});
  CHECK(a.num_transitions() == 4);
  CHECK(a.successor(0, 0) == 1);
  CHECK(a.successor(1, 1) == 0);
  CHECK(a.successor(1, 2) == 2);
  CHECK(a.successor(2, 3) == 0);
  CHECK(a.successor(0, 1) == kNoState);
}

TEST_CASE("initial may be one state, several, none or absent") {
  const std::string head = R"({"events": ["x"], "states": ["p", "q", "r"], "transitions": [])";
  CHECK(parse(head + "}").initial_states().empty());
  CHECK(parse(head + R"(, "initial": []})").initial_states().empty());
  CHECK(parse(head + R"(, "initial": "q"})").initial_states() == std::vector<StateId>{1});
  Automaton n = parse(head + R"(, "initial": ["r", "p"]})");
  CHECK(n.initial_states() == std::vector<StateId>{0, 2});
  CHECK_FALSE(n.is_deterministic());
  CHECK(parse(head + "}").name().empty());
}

TEST_CASE("the compact form takes events by name or by index") {
  Automaton a = parse(R"({"events": ["a", {"name": "b", "controllable": true}],
    "states": 3, "initial": 0, "marked": [2, 1],
    "transitions": [[0, "a", 1], [1, 1, 2], [2, 0, 0], [0, 0, 2]]})");
  AutomatonBuilder b;
  b.add_event({"a"});
  b.add_event(event("b", Control::controllable));
  b.add_states(3);
  b.add_initial(0);
  b.set_marked(1);
  b.set_marked(2);
  b.add_transition(0, 0, 1);
  b.add_transition(1, 1, 2);
  b.add_transition(2, 0, 0);
  b.add_transition(0, 0, 2);
  require_equal(a, std::move(b).build());
  CHECK_FALSE(a.has_state_names());
  CHECK(parse(R"({"events": [], "states": 2, "initial": [1, 0], "transitions": []})")
            .initial_states() == std::vector<StateId>{0, 1});
}

TEST_CASE("the order of the top-level keys does not matter") {
  // Every order of the six keys, so that each reference is read both before and after
  // the declarations it names (the reader defers and resolves at the end).
  for (bool compact : {false, true}) {
    std::vector<std::string> members =
        compact ? std::vector<std::string>{
                      R"("name": "K")", R"("events": [{"name": "u", "controllable": false}, "v"])",
                      R"("states": 4)", R"("initial": [3, 1])", R"("marked": [0, 3])",
                      R"("transitions": [[0, "u", 1], [1, 1, 2], [3, "v", 0], [3, 0, 3]])"}
                : std::vector<std::string>{
                      R"("name": "K")", R"("events": [{"name": "u", "controllable": false}, "v"])",
                      R"("states": ["s0", "s1", "s2", "s3"])", R"("initial": ["s3", "s1"])",
                      R"("marked": ["s0", "s3"])",
                      R"("transitions": [["s0", "u", "s1"], ["s1", "v", "s2"], ["s3", "v", "s0"], ["s3", "u", "s3"]])"};
    AutomatonBuilder b("K");
    EventId u = b.add_event(event("u", Control::uncontrollable));
    EventId v = b.add_event({"v"});
    for (const char* s : {"s0", "s1", "s2", "s3"}) {
      if (compact)
        b.add_states(1);
      else
        b.add_state(s);
    }
    b.add_initial(3);
    b.add_initial(1);
    b.set_marked(0);
    b.set_marked(3);
    b.add_transition(0, u, 1);
    b.add_transition(1, v, 2);
    b.add_transition(3, v, 0);
    b.add_transition(3, u, 3);
    const Automaton expected = std::move(b).build();
    std::vector<int> order = {0, 1, 2, 3, 4, 5};
    int permutations = 0;
    do {
      std::string text = "{";
      for (int i : order) text += (text.size() > 1 ? ", " : "") + members[i];
      INFO(text);
      require_equal(parse(text + "}"), expected);
      ++permutations;
    } while (std::next_permutation(order.begin(), order.end()));
    CHECK(permutations == 720);
  }
}

TEST_CASE("malformed automata are rejected with the pointer of the offending value") {
  const std::string states = R"("states": ["p", "q"])";
  const std::string events = R"("events": ["a", "b"])";
  const std::string decl = events + ", " + states;
  // unknown keys, at every level
  require_error(R"({"events": ["a", "b", {"name": "c", "controlable": true}], "states": [], "transitions": []})",
                "/events/2/controlable", "unknown key");
  require_error("{" + decl + R"(, "transitions": [], "marking": []})", "/marking", "unknown key");
  require_error("{" + decl + R"(, "transitions": [], "a/b~": 1})", "/a~1b~0", "unknown key");
  require_error("{" + decl + R"(, "transitions": [], "states": []})", "/states", "duplicate key");
  require_error(R"({"events": [{"name": "a", "controllable": true, "controllable": false}], "states": [],
                   "transitions": []})",
                "/events/0/controllable", "duplicate key");
  require_error(R"({"name": "x", "events": [], "states": [], "transitions": [], "name": "y"})", "/name",
                "duplicate key");
  // numbers beyond a double, wherever they stand
  require_error(R"({"events": ["a"], "states": 2, "transitions": [[0, )" + std::string(400, '9') +
                    R"(, 1]]})",
                "/transitions/0/1", "number too large");
  require_error(R"({"events": [], "states": 1e400, "transitions": []})", "/states", "number too large");
  // wrong types
  require_error(R"({"events": [], "states": ["p", 3], "transitions": []})", "/states/1",
                "expected a string");
  require_error(R"({"events": [], "states": -1, "transitions": []})", "/states", "expected");
  require_error(R"({"events": [], "states": 1.5, "transitions": []})", "/states", "expected");
  require_error(R"({"events": [], "states": "p", "transitions": []})", "/states", "expected");
  require_error(R"({"events": [true], "states": [], "transitions": []})", "/events/0",
                "expected a string or an object");
  require_error(R"({"events": [{"name": "a", "controllable": 1}], "states": [], "transitions": []})",
                "/events/0/controllable", "expected a boolean");
  require_error(R"({"events": [{"name": "a", "observable": null}], "states": [], "transitions": []})",
                "/events/0/observable", "expected a boolean");
  require_error(R"({"events": [{"name": 4}], "states": [], "transitions": []})", "/events/0/name",
                "expected a string");
  require_error(R"({"events": [{"controllable": true}], "states": [], "transitions": []})",
                "/events/0", "missing required key \"name\"");
  require_error(R"({"name": ["M"], "events": [], "states": [], "transitions": []})", "/name",
                "expected a string");
  require_error(R"(["not", "an", "object"])", "", "expected an object");
  require_error("{" + decl + R"(, "transitions": {}})", "/transitions", "expected an array");
  require_error("{" + decl + R"(, "marked": "p", "transitions": []})", "/marked", "expected an array");
  require_error("{" + decl + R"(, "initial": {"p": 1}, "transitions": []})", "/initial", "expected");
  require_error("{" + decl + R"(, "initial": 0, "transitions": []})", "/initial",
                "expected a string");
  require_error(R"({"events": ["a"], "states": 2, "transitions": [[0, "a", "q"]]})",
                "/transitions/0/2", "expected a non-negative integer");
  require_error(R"({"events": ["a"], "states": 2, "transitions": [[0, -1, 1]]})",
                "/transitions/0/1", "expected an event name or a non-negative event index");
  // a state list after transitions that used ids
  require_error(R"({"events": ["a"], "transitions": [[0, "a", 1]], "states": ["p", "q"]})",
                "/states", "referred to by number");
  require_error(R"({"events": ["a"], "transitions": [["p", "a", "q"]], "states": 2})", "/states",
                "referred to by name");
  // duplicate declarations
  require_error(R"({"events": [], "states": ["p", "q", "p"], "transitions": []})", "/states/2",
                "duplicate state \"p\"");
  require_error(R"({"events": ["a", {"name": "a", "controllable": true}], "states": [], "transitions": []})",
                "/events/1/name", "duplicate event \"a\"");
  require_error(R"({"events": ["b", "b"], "states": [], "transitions": []})", "/events/1",
                "duplicate event \"b\"");
  // undeclared states and events, with declarations first and last
  require_error("{" + decl + R"(, "transitions": [["p", "a", "q"], ["q", "a", "r"]]})",
                "/transitions/1/2", "undeclared state \"r\"");
  require_error(R"({"transitions": [["p", "a", "q"], ["q", "a", "r"]], )" + decl + "}",
                "/transitions/1/2", "undeclared state \"r\"");
  require_error("{" + decl + R"(, "transitions": [["p", "a", "q"], ["x", "b", "q"]]})",
                "/transitions/1/0", "undeclared state \"x\"");
  require_error("{" + decl + R"(, "transitions": [["p", "c", "q"]]})", "/transitions/0/1",
                "undeclared event \"c\"");
  require_error(R"({"transitions": [["p", "a", "q"], ["q", "c", "p"]], )" + decl + "}",
                "/transitions/1/1", "undeclared event \"c\"");
  require_error(R"({"events": ["a"], "states": 2, "transitions": [[0, 0, 1], [1, 1, 0]]})",
                "/transitions/1/1", "event index 1 out of range");
  require_error(R"({"transitions": [[0, 0, 1], [1, 1, 0]], "events": ["a"], "states": 2})",
                "/transitions/1/1", "event index 1 out of range");
  require_error(R"({"events": ["a"], "states": 2, "transitions": [[0, 0, 1], [2, 0, 0]]})",
                "/transitions/1/0", "undeclared state 2");
  require_error(R"({"transitions": [[0, 0, 1], [2, 0, 0]], "events": ["a"], "states": 2})",
                "/transitions/1/0", "undeclared state 2");
  // initial and marked naming unknown states
  require_error("{" + decl + R"(, "initial": "z", "transitions": []})", "/initial",
                "undeclared state \"z\"");
  require_error(R"({"initial": "z", "transitions": [], )" + decl + "}", "/initial",
                "undeclared state \"z\"");
  require_error(R"({"initial": ["p", "z"], "transitions": [], )" + decl + "}", "/initial/1",
                "undeclared state \"z\"");
  require_error("{" + decl + R"(, "marked": ["q", "z"], "transitions": []})", "/marked/1",
                "undeclared state \"z\"");
  require_error(R"({"marked": ["q", "z"], "transitions": [], )" + decl + "}", "/marked/1",
                "undeclared state \"z\"");
  require_error(R"({"events": [], "states": 2, "initial": 2, "transitions": []})", "/initial",
                "undeclared state 2");
  // transitions of the wrong shape
  require_error("{" + decl + R"(, "transitions": [["p", "a", "q"], ["p", "a"]]})",
                "/transitions/1", "3-element array");
  require_error("{" + decl + R"(, "transitions": [["p", "a", "q", "p"]]})", "/transitions/0",
                "3-element array");
  require_error("{" + decl + R"(, "transitions": [["p", "a", "q", ["p"]]]})", "/transitions/0",
                "3-element array");
  require_error("{" + decl + R"(, "transitions": ["p"]})", "/transitions/0",
                "expected an array [source, event, target]");
  require_error("{" + decl + R"(, "transitions": [["p", ["a"], "q"]]})", "/transitions/0/1",
                "expected an event name");
  // missing required keys
  require_error(R"({"states": [], "transitions": []})", "", "missing required key \"events\"");
  require_error(R"({"events": [], "transitions": []})", "", "missing required key \"states\"");
  require_error(R"({"name": "x", "events": [], "states": []})", "",
                "missing required key \"transitions\"");
}

TEST_CASE("syntax errors name the line and column given by the parser") {
  try {
    parse("{\"events\": [\"a\"],\n \"states\": [\"p\"],\n \"transitions\": [[\"p\", \"a\"");
    FAIL("no InputError");
  } catch (const InputError& e) {
    CHECK(e.file() == "t.json");
    CHECK_THAT(e.place(), Catch::StartsWith("line 3, column "));
    CHECK_THAT(e.reason(), Catch::Contains("unexpected end of input"));
    CHECK_THAT(std::string(e.what()), Catch::StartsWith("t.json: line 3, column "));
  }
  for (const char* text : {"", "{", "{\"events\": [] \"states\": 1}", "{\"events\": [tru]}",
                           "{\"events\": [], \"states\": 0, \"transitions\": []} trailing"}) {
    INFO(text);
    try {
      parse(text);
      FAIL("no InputError");
    } catch (const InputError& e) {
      CHECK_THAT(e.place(), Catch::StartsWith("line 1, column "));
      CHECK_THAT(e.reason(), Catch::Contains("syntax error"));
    }
  }
}

TEST_CASE("messages read FILE: POINTER: reason") {
  try {
    parse(R"({"events": ["a", "b", {"name": "c", "controlable": true}], "states": [], "transitions": []})");
    FAIL("no InputError");
  } catch (const InputError& e) {
    CHECK(std::string(e.what()) == "t.json: /events/2/controlable: unknown key");
  }
  try {
    read_automaton_json_file("/nonexistent/dir/m.json");
    FAIL("no InputError");
  } catch (const InputError& e) {
    CHECK(e.file() == "/nonexistent/dir/m.json");
    CHECK_THAT(e.reason(), Catch::Contains("cannot open"));
  }
}

namespace {

// Random automata with awkward names: quotes, backslashes, control characters,
// multi-byte UTF-8, JSON-pointer metacharacters.
Automaton random_automaton(std::mt19937& rng, bool named) {
  static const std::vector<std::string> pieces = {
      "a", "b", "idle", "\"", "\\", "\n", "\t", "\x01", "\x1f", "/", "~", "\xc3\xa9",
      "\xe2\x86\x92", "\xf0\x9f\x99\x82", " ", "{", "]", ","};
  auto pick = [&](std::size_t n) { return std::uniform_int_distribution<std::size_t>(0, n - 1)(rng); };
  auto name = [&](std::size_t i) {
    std::string s = std::to_string(i);
    for (std::size_t k = pick(4); k > 0; --k) s += pieces[pick(pieces.size())];
    return s;
  };
  AutomatonBuilder b(pick(3) == 0 ? std::string() : name(99));
  const std::size_t num_events = pick(6);
  for (std::size_t e = 0; e < num_events; ++e)
    b.add_event(event(name(e), static_cast<Control>(pick(3)), pick(3) != 0));
  const std::size_t n = pick(9);
  for (std::size_t s = 0; s < n; ++s) {
    if (named)
      b.add_state(name(s));
    else
      b.add_states(1);
    if (pick(3) == 0) b.set_marked(static_cast<StateId>(s));
  }
  if (n > 0)
    for (std::size_t k = pick(3); k > 0; --k) b.add_initial(static_cast<StateId>(pick(n)));
  if (n > 0 && num_events > 0)
    for (std::size_t k = pick(3 * n); k > 0; --k)
      b.add_transition(static_cast<StateId>(pick(n)), static_cast<EventId>(pick(num_events)),
                       static_cast<StateId>(pick(n)));
  return std::move(b).build();
}

}  // namespace

TEST_CASE("written automata read back equal, in both forms") {
  std::mt19937 rng(7);
  for (int round = 0; round < 300; ++round) {
    const bool named = round % 3 != 0;
    const Automaton a = random_automaton(rng, named);
    const std::string text = write(a);
    INFO(text);
    // Independent evidence that the output is JSON, and of its layout: one line per
    // transition, compact form exactly when there are no state names.
    const nlohmann::json dom = nlohmann::json::parse(text);
    CHECK(dom["states"].is_number() == !a.has_state_names());
    CHECK(a.has_state_names() == (named && a.num_states() > 0));
    CHECK(static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n')) >=
          a.num_transitions());
    std::size_t transition_lines = 0;
    std::istringstream lines(text);
    for (std::string line; std::getline(lines, line);)
      if (const auto at = line.find_first_not_of(' '); at != std::string::npos && line[at] == '[')
        ++transition_lines;
    CHECK(transition_lines == a.num_transitions());
    require_equal(parse(text), a);

    const std::string compact = write(a, false);
    const Automaton c = parse(compact);
    CHECK_FALSE(c.has_state_names());
    require_equal(c, a, false);
    CHECK(nlohmann::json::parse(compact)["states"] == a.num_states());
  }
}

TEST_CASE("a compact file of 100000 transitions reads back equal") {
  // The text is produced here, not by the writer, so the reader is checked on its own.
  std::mt19937 rng(11);
  const StateId n = 20000;
  const EventId num_events = 12;
  std::ostringstream text;
  AutomatonBuilder b("big");
  text << R"({"name": "big", "events": [)";
  for (EventId e = 0; e < num_events; ++e) {
    text << (e ? ", " : "") << "{\"name\": \"e" << e << "\", \"controllable\": "
         << (e % 2 ? "true" : "false") << "}";
    b.add_event(event("e" + std::to_string(e), e % 2 ? Control::controllable : Control::uncontrollable));
  }
  b.add_states(n);
  text << "],\n \"states\": " << n << ", \"initial\": 5, \"marked\": [";
  b.add_initial(5);
  for (StateId s = 0; s < n; s += 7) {
    text << (s ? ", " : "") << s;
    b.set_marked(s);
  }
  text << "],\n \"transitions\": [";
  std::uniform_int_distribution<StateId> state(0, n - 1);
  std::uniform_int_distribution<EventId> ev(0, num_events - 1);
  for (int i = 0; i < 100000; ++i) {
    StateId s = state(rng), t = state(rng);
    EventId e = ev(rng);
    b.add_transition(s, e, t);
    text << (i ? ",\n" : "\n") << "[" << s << ", ";
    if (i % 2)
      text << e;
    else
      text << "\"e" << e << "\"";
    text << ", " << t << "]";
  }
  text << "]}";
  const Automaton expected = std::move(b).build();
  const Automaton a = parse(text.str());
  REQUIRE(a.num_transitions() == expected.num_transitions());
  require_equal(a, expected);
  require_equal(parse(write(a)), expected);
}

TEST_CASE("the writer refuses what JSON cannot carry back") {
  AutomatonBuilder b("bad");
  b.add_event({"ok"});
  b.add_state("s\xff");
  CHECK_THROWS_AS(write(std::move(b).build()), ModelError);

  AutomatonBuilder d("twins");
  d.add_state("x");
  d.add_state("x");
  const Automaton twins = std::move(d).build();
  std::ostringstream out;
  CHECK_THROWS_AS(write_automaton_json(out, twins), ModelError);
  CHECK(out.str().empty());
  // The compact form does not need the names.
  require_equal(parse(write(twins, false)), twins, false);

  AutomatonBuilder e("e");
  e.add_event({"\xe2\x82"});  // truncated 3-byte sequence
  CHECK_THROWS_AS(write(std::move(e).build()), ModelError);
}
