#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <numeric>
#include <random>
#include <sstream>

#include <nlohmann/json.hpp>

#include "automaton_equality.h"
#include "des/io/automaton_json.h"
#include "des/io/fsm_format.h"
#include "des/support/error.h"
#include "random_automata.h"
#include "line_refusals.h"
#include "rebuilt_automaton.h"
#include "textbook_sizes.h"

using namespace des;
using Catch::Matchers::Contains;

namespace {

Automaton read(const std::string& text, const std::string& name = {}) {
  std::istringstream in(text);
  return read_fsm(in, "t.fsm", name);
}

std::string write(const Automaton& a) {
  std::ostringstream out;
  write_fsm(out, a);
  return out.str();
}

// What read_fsm gives for an automaton write_fsm accepts (read with its name): states
// with the initial one first and named by their labels, events in order of first use in
// the file, undeclared controllability written as uncontrollable.
Automaton as_read_back(const Automaton& a) {
  const std::vector<StateId> states = test::initial_first(a);
  std::vector<EventId> events;
  std::vector<bool> seen(a.alphabet().size());
  for (StateId s : states)
    for (const Transition& t : a.transitions_from(s))
      if (!seen[t.event]) {
        seen[t.event] = true;
        events.push_back(t.event);
      }
  Automaton expected = test::rebuilt(a, states, events, test::event_names(a, events));
  for (EventId e = 0; e < expected.alphabet().size(); ++e)
    if (expected.alphabet()[e].control == Control::unspecified)
      expected.alphabet()[e].control = Control::uncontrollable;
  return expected;
}

}  // namespace

TEST_CASE("fsm: a machine as DESUMA writes it, tabs or spaces") {
  const Automaton a = read(
      "3\n\n"
      "idle\t1\t1\nstart\tbusy\tc\to\n\n"
      "busy\t0\t2\nfinish\tidle\tuc\to\nfault\tbroken\tuc\tuo\n\n"
      "broken 0 1\n  repair   idle c o  \r\n",
      "MACHINE");
  CHECK(a.name() == "MACHINE");
  CHECK(a.state_names() == std::vector<std::string>{"idle", "busy", "broken"});
  CHECK(a.initial_states() == std::vector<StateId>{0});
  CHECK(a.marked() == std::vector<std::uint8_t>{1, 0, 0});
  REQUIRE(a.alphabet().size() == 4);
  const std::vector<std::tuple<std::string, Control, bool>> events{
      {"start", Control::controllable, true},
      {"finish", Control::uncontrollable, true},
      {"fault", Control::uncontrollable, false},
      {"repair", Control::controllable, true}};
  for (EventId e = 0; e < 4; ++e) {
    CHECK(a.alphabet()[e].name == std::get<0>(events[e]));
    CHECK(a.alphabet()[e].control == std::get<1>(events[e]));
    CHECK(a.alphabet()[e].observable == std::get<2>(events[e]));
  }
  CHECK(a.successor(1, a.alphabet().find("fault")) == 2);
  CHECK(a.num_transitions() == 4);
  CHECK(read("0\n").num_states() == 0);
  const Automaton nd = read("2\na 0 2\nx b c o\nx a c o\nb 1 0\n");
  CHECK_FALSE(nd.is_deterministic());
}

TEST_CASE("fsm: malformed input is refused with file, line and reason") {
  const test::LineRefusals cases{
      {"", 1, "expected the number of states"},
      {"x\n", 1, "expected the number of states, found 'x'"},
      {"1 2\n", 1, "expected the number of states alone on the first line"},
      {"4294967295\n", 1, "expected the number of states, found '4294967295'"},
      {"2\n\na\t1\t0\n", 3, "expected 2 states, found 1 before the end of the file"},
      {"1\na 1\n", 2, "expected a state 'name marked transitions', found 'a 1'"},
      {"1\na 2 0\n", 2, "state 'a': marked must be 0 or 1, found '2'"},
      {"1\na 1 -1\n", 2, "expected the number of transitions, found '-1'"},
      {"2\na 1 0\na 0 0\n", 3, "state 'a' declared twice"},
      {"1\na 1 2\ne a c o\n", 3, "state 'a' declares 2 transitions, the file ends after 1"},
      {"1\na 1 1\ne a c\n", 3, "expected a transition 'event target c|uc o|uo', found 'e a c'"},
      {"1\na 1 1\ne a c o 0.5\n", 3, "more (such as a probability) are not supported"},
      {"1\na 1 1\ne a x o\n", 3, "expected c or uc for the controllability of 'e', found 'x'"},
      {"1\na 1 1\ne a c yes\n", 3, "expected o or uo for the observability of 'e', found 'yes'"},
      {"2\na 1 1\ne b c o\nb 0 1\ne a uc o\n", 5, "event 'e' is uc o here but c o at line 3"},
      {"2\na 1 1\ne b c o\nb 0 1\ne a c uo\n", 5, "event 'e' is c uo here but c o at line 3"},
      {"1\na 1 1\n\ne nowhere c o\n", 4, "unknown target state 'nowhere'"},
      {"1\na 1 0\nb 0 0\n", 3, "the first line declares 1 states, but more follow: 'b 0 0'"},
  };
  test::check_line_refusals([](const std::string& text) { return read(text); }, "t.fsm", cases);
}

TEST_CASE("fsm: read_fsm_file names the automaton by the file and the path on errors") {
  const std::string dir = DES_SOURCE_DIR "/tests/data/umdes/";
  CHECK(read_fsm_file(dir + "MACH1.fsm").name() == "MACH1");
  try {
    read_fsm_file("/nonexistent/x.fsm");
    FAIL("opened");
  } catch (const InputError& e) {
    CHECK(e.file() == "/nonexistent/x.fsm");
    CHECK(e.reason() == "cannot open");
  }
}

TEST_CASE("fsm: write_fsm writes tabs, the initial state first, the attributes of each event") {
  AutomatonBuilder b("M");
  const EventId go = b.add_event(Event{"go", Control::controllable});
  const EventId tick = b.add_event(Event{"tick", Control::unspecified, false});
  for (const char* name : {"a", "b", "c"}) b.add_state(name);
  b.add_initial(1);
  b.set_marked(0);
  b.add_transition(1, go, 0);
  b.add_transition(0, tick, 2);
  b.add_transition(2, tick, 1);
  const Automaton a = std::move(b).build();
  const std::string text = write(a);
  CHECK(text ==
        "3\n\nb\t0\t1\ngo\ta\tc\to\n\na\t1\t1\ntick\tc\tuc\tuo\n\nc\t0\t1\ntick\tb\tuc\tuo\n\n");
  test::require_equal(read(text, "M"), as_read_back(a));
  CHECK(write(Automaton()) == "0\n\n");
}

TEST_CASE("fsm: write_fsm refuses what an .fsm cannot hold, naming it") {
  const auto one = [](const std::string& event, const std::string& state, bool with_transition) {
    AutomatonBuilder b("G");
    const EventId e = b.add_event(Event{event});
    b.add_state(state);
    b.add_initial(0);
    if (with_transition) b.add_transition(0, e, 0);
    return std::move(b).build();
  };
  const std::vector<std::pair<Automaton, std::string>> cases{
      {one("e", "s", false), "event 'e' has no transition, and .fsm declares events only on transitions"},
      {one("two words", "s", true), "event 'two words' has a name that is empty or holds blanks"},
      {one("e", "a\tb", true), "state 'a\tb' has a name that is empty or holds blanks"},
      {one("e", "", true), "state '' has a name that is empty or holds blanks"},
  };
  for (const auto& [automaton, reason] : cases) {
    INFO(reason);
    CHECK_THROWS_WITH(write(automaton), Contains("automaton 'G' cannot be written as .fsm: " + reason));
  }
  AutomatonBuilder twins("twins");
  twins.add_state("s");
  twins.add_state("s");
  twins.add_initial(0);
  CHECK_THROWS_WITH(write(std::move(twins).build()), Contains("two states are named 's'"));
  AutomatonBuilder none("none");
  none.add_states(2);
  CHECK_THROWS_WITH(write(std::move(none).build()), Contains("no initial state"));
  AutomatonBuilder two("two");
  two.add_states(2);
  two.add_initial(0);
  two.add_initial(1);
  CHECK_THROWS_WITH(write(std::move(two).build()), Contains("2 initial states"));
}

TEST_CASE("fsm: 1000 random automata survive JSON -> .fsm -> JSON") {
  std::mt19937_64 rng(0xF5A);
  for (int round = 0; round < 1000; ++round) {
    test::RandomAutomatonOptions o;
    o.states = static_cast<StateId>(test::random_below(rng, 9));
    o.events = static_cast<EventId>(1 + test::random_below(rng, 6));
    o.named_states = test::random_chance(rng, 0.5);
    o.deterministic = test::random_chance(rng, 0.7);
    o.observable_probability = 0.7;
    const Automaton raw = test::random_automaton(rng, o);
    const std::vector<EventId> used = test::used_events(raw);
    std::vector<StateId> order(raw.num_states());
    std::iota(order.begin(), order.end(), StateId{0});
    std::shuffle(order.begin(), order.end(), rng);
    const Automaton a = test::through_json(test::rebuilt(raw, order, used, test::event_names(raw, used)));
    INFO("round " << round);
    const std::string text = write(a);
    INFO(text);
    test::require_equal(test::through_json(read(text, a.name())), as_read_back(a));
  }
}

TEST_CASE("fsm: every automaton of specs/ survives the trip") {
  const std::filesystem::path root = DES_SOURCE_DIR "/specs/des";
  int carried = 0;
  for (const auto& dir : std::filesystem::directory_iterator(root))
    for (const auto& entry : std::filesystem::directory_iterator(dir.path())) {
      std::ifstream in(entry.path());
      if (nlohmann::json::parse(in).contains("plant")) continue;  // a problem, not an automaton
      INFO(entry.path());
      const Automaton a = read_automaton_json_file(entry.path().string());
      test::require_equal(test::through_json(read(write(a), a.name())), as_read_back(a));
      ++carried;
    }
  CHECK(carried == 8);
}

TEST_CASE("fsm: the textbook files of tests/data/umdes") {
  const std::string dir = DES_SOURCE_DIR "/tests/data/umdes/";
  CHECK(std::distance(std::filesystem::directory_iterator(dir), {}) ==
        static_cast<std::ptrdiff_t>(test::textbook_sizes().size()));
  for (const test::TextbookSize& size : test::textbook_sizes()) {
    INFO(size.name);
    const Automaton a = read_fsm_file(dir + size.name + ".fsm");
    test::check_textbook_size(a, size);
    test::require_equal(read(write(a), a.name()), a);
  }
}
