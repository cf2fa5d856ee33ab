#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <numeric>
#include <random>
#include <sstream>

#include <nlohmann/json.hpp>

#include "automaton_equality.h"
#include "des/io/ads_format.h"
#include "des/io/automaton_json.h"
#include "des/support/error.h"
#include "random_automata.h"
#include "line_refusals.h"
#include "rebuilt_automaton.h"
#include "textbook_sizes.h"

using namespace des;
using Catch::Matchers::Contains;

namespace {

Automaton read(const std::string& text) {
  std::istringstream in(text);
  return read_ads(in, "t.ads");
}

std::string write(const Automaton& a) {
  std::ostringstream out;
  write_ads(out, a);
  return out.str();
}

// What read_ads gives for an automaton write_ads accepts: states renumbered with the
// initial one first, events in the order of their numbers, declared by parity.
Automaton as_read_back(const Automaton& a) {
  std::vector<EventId> events = test::used_events(a);
  std::sort(events.begin(), events.end(), [&](EventId x, EventId y) {
    return std::stoul(a.alphabet()[x].name) < std::stoul(a.alphabet()[y].name);
  });
  Automaton expected = test::rebuilt(a, test::initial_first(a), events, test::event_names(a, events));
  for (EventId e = 0; e < expected.alphabet().size(); ++e) {
    Event& event = expected.alphabet()[e];
    if (event.control == Control::unspecified)
      event.control = std::stoul(event.name) % 2 == 1 ? Control::controllable : Control::uncontrollable;
  }
  return expected;
}

// Comment lines as CTCT writes them under each heading.
const char* const kPlant =
    "# CTCT ADS auto-generated\n\nPLANT5\n\n"
    "State size (State set will be (0,1....,size-1)):\n"
    "# <-- Enter state size, in range 0 to 2000000, on line below.\n3\n\n"
    "Marker states:\n# <-- Enter marker states, one per line.\n# To mark all states, enter *.\n"
    "0\n2\n\n"
    "Vocal states:\n# <-- Enter vocal output states, one per line.\n"
    "# If no vocal states, leave line blank.\n\n"
    "Transitions:\n# Format: Exit_(Source)_State  Transition_Label  Entrance_(Target)_State.\n"
    "0     25  1    \n1     10  0\n1     12  2\n2 13 0\n";

}  // namespace

TEST_CASE("ads: a description as CTCT writes it") {
  const Automaton a = read(kPlant);
  CHECK(a.name() == "PLANT5");
  REQUIRE(a.num_states() == 3);
  CHECK(a.state_names() == std::vector<std::string>{"0", "1", "2"});
  CHECK(a.initial_states() == std::vector<StateId>{0});
  CHECK(a.marked() == std::vector<std::uint8_t>{1, 0, 1});
  REQUIRE(a.alphabet().size() == 4);
  const std::vector<std::pair<std::string, Control>> events{{"10", Control::uncontrollable},
                                                            {"12", Control::uncontrollable},
                                                            {"13", Control::controllable},
                                                            {"25", Control::controllable}};
  for (EventId e = 0; e < 4; ++e) {
    CHECK(a.alphabet()[e].name == events[e].first);
    CHECK(a.alphabet()[e].control == events[e].second);
    CHECK(a.alphabet()[e].observable);
  }
  CHECK(a.num_transitions() == 4);
  CHECK(a.successor(0, a.alphabet().find("25")) == 1);
  CHECK(a.successor(2, a.alphabet().find("13")) == 0);
}

TEST_CASE("ads: '*' marks every state; lists hold several numbers a line; no name is no name") {
  const Automaton a = read(
      "\xEF\xBB\xBFState size\r\n4\r\nMarker states:\r\n*\r\nVocal states:\r\nTransitions:\r\n"
      "0 1 3 # a comment after a transition\r\n");
  CHECK(a.name().empty());
  CHECK(a.marked() == std::vector<std::uint8_t>(4, 1));
  CHECK(a.num_transitions() == 1);
  const Automaton b = read("B\nState size\n5\nMarker states:\n1 3   4\nVocal states:\nTransitions:\n");
  CHECK(b.marked() == std::vector<std::uint8_t>{0, 1, 0, 1, 1});
  CHECK(b.alphabet().empty());
  const Automaton empty = read("E\nState size\n0\nMarker states:\nVocal states:\nTransitions:\n");
  CHECK(empty.num_states() == 0);
  CHECK(empty.initial_states().empty());
}

TEST_CASE("ads: malformed input is refused with file, line and reason") {
  const std::string head = "N\nState size\n3\nMarker states:\n0\nVocal states:\nTransitions:\n";
  const test::LineRefusals cases{
      {"", 1, "expected 'State size:' before the end of the file"},
      {"# only a comment\n", 1, "expected 'State size:' before the end of the file"},
      {"N\nM\n", 2, "expected 'State size:', found 'M'"},
      {"N\nState size\n", 2, "expected the number of states after 'State size'"},
      {"N\nState size\nthree\n", 3, "expected the number of states (0 to 2000000), found 'three'"},
      {"N\nState size\n2000001\n", 3, "expected the number of states (0 to 2000000)"},
      {"N\nState size\n-1\n", 3, "expected the number of states"},
      {"N\nState size\n2\nTransitions:\n", 4, "expected 'Marker states:', found 'Transitions:'"},
      {"N\nState size\n2\nMarker states:\n2\n", 5, "state 2 is not below the state size 2"},
      {"N\nState size\n2\nMarker states:\n0 x\n", 5, "expected a state number, found 'x'"},
      {"N\nState size\n2\nMarker states:\n0\n", 5, "expected 'Vocal states:' before the end"},
      {"N\nState size\n2\nMarker states:\nVocal states:\n1 10\nTransitions:\n", 6,
       "vocal output '1 10' is not supported"},
      {"N\nState size\n2\nMarker states:\nVocal states:\n", 5, "expected 'Transitions:' before"},
      {head + "0 1\n", 8, "expected a transition 'source event target', found '0 1'"},
      {head + "0 1 2 3\n", 8, "expected a transition 'source event target'"},
      {head + "0 10000 1\n", 8, "expected an event number (0 to 9999), found '10000'"},
      {head + "0 a 1\n", 8, "expected an event number"},
      {head + "0 1 1\n\n# c\n3 1 1\n", 11, "state 3 is not below the state size 3"},
      {head + "0 1 99999999999999999999\n", 8, "expected a state number, found '99999999999999999999'"},
  };
  test::check_line_refusals([](const std::string& text) { return read(text); }, "t.ads", cases);
}

TEST_CASE("ads: read_ads_file names the path when the file cannot be opened") {
  try {
    read_ads_file("/nonexistent/x.ads");
    FAIL("opened");
  } catch (const InputError& e) {
    CHECK(e.file() == "/nonexistent/x.ads");
    CHECK(e.reason() == "cannot open");
  }
}

TEST_CASE("ads: write_ads numbers the initial state 0 and keeps the others in order") {
  AutomatonBuilder b("R");
  const EventId go = b.add_event(Event{"1", Control::controllable});
  const EventId back = b.add_event(Event{"2"});  // unspecified: even, so uncontrollable
  for (const char* name : {"a", "b", "c"}) b.add_state(name);
  b.add_initial(2);
  b.set_marked(0);
  b.add_transition(2, go, 0);
  b.add_transition(0, back, 2);
  b.add_transition(1, back, 1);
  const Automaton a = std::move(b).build();
  const std::string text = write(a);
  CHECK_THAT(text, Contains("R\n\nState size (State set will be (0,1....,size-1)):\n3\n\n"
                            "Marker states:\n1\n\nVocal states:\n\nTransitions:\n"
                            "0 1 1\n1 2 0\n2 2 2\n"));
  const Automaton again = read(text);
  test::require_equal(again, as_read_back(a), false);
  CHECK(again.alphabet()[1].control == Control::uncontrollable);
}

TEST_CASE("ads: write_ads refuses what a TCT description cannot hold, naming it") {
  const auto one = [](Event event, bool with_transition = true) {
    AutomatonBuilder b("G");
    const EventId e = b.add_event(event);
    b.add_states(1);
    b.add_initial(0);
    if (with_transition) b.add_transition(0, e, 0);
    return std::move(b).build();
  };
  const std::vector<std::pair<Automaton, std::string>> cases{
      {one(Event{"a1"}), "event 'a1' is not a TCT event number (0 to 9999 in plain decimal)"},
      {one(Event{"011"}), "event '011' is not a TCT event number"},
      {one(Event{"10000"}), "event '10000' is not a TCT event number"},
      {one(Event{"-1"}), "event '-1' is not a TCT event number"},
      {one(Event{"10", Control::controllable}),
       "event '10' is controllable, but even TCT events are uncontrollable"},
      {one(Event{"11", Control::uncontrollable}),
       "event '11' is uncontrollable, but odd TCT events are controllable"},
      {one(Event{"11", Control::controllable, false}), "event '11' is unobservable"},
      {one(Event{"12"}, false), "event '12' has no transition"},
  };
  for (const auto& [automaton, reason] : cases) {
    INFO(reason);
    CHECK_THROWS_WITH(write(automaton),
                      Contains("automaton 'G' cannot be written as TCT .ads: " + reason));
  }
  AutomatonBuilder two("two starts");
  two.add_states(2);
  two.add_initial(0);
  two.add_initial(1);
  CHECK_THROWS_AS(write(std::move(two).build()), ModelError);
  AutomatonBuilder none("no start");
  none.add_states(1);
  CHECK_THROWS_WITH(write(std::move(none).build()), Contains("no initial state"));
  AutomatonBuilder bad_name("two\nlines");
  CHECK_THROWS_WITH(write(std::move(bad_name).build()), Contains("its name does not fit"));
  CHECK(read(write(Automaton())).num_states() == 0);
}

TEST_CASE("ads: 1000 random automata survive JSON -> .ads -> JSON") {
  std::mt19937_64 rng(0xAD5);
  for (int round = 0; round < 1000; ++round) {
    test::RandomAutomatonOptions o;
    o.states = static_cast<StateId>(test::random_below(rng, 9));
    o.events = static_cast<EventId>(1 + test::random_below(rng, 6));
    o.named_states = test::random_chance(rng, 0.5);
    o.deterministic = test::random_chance(rng, 0.7);
    const Automaton raw = test::random_automaton(rng, o);
    // TCT numbers, increasing, odd for the controllable events.
    const std::vector<EventId> used = test::used_events(raw);
    std::vector<std::string> numbers;
    std::uint64_t next = test::random_below(rng, 3);
    for (EventId e : used) {
      if ((next % 2 == 1) != raw.alphabet()[e].controllable()) ++next;
      numbers.push_back(std::to_string(next));
      next += 1 + test::random_below(rng, 4);
    }
    // A random numbering, so that the initial state is anywhere.
    std::vector<StateId> order(raw.num_states());
    std::iota(order.begin(), order.end(), StateId{0});
    std::shuffle(order.begin(), order.end(), rng);
    const Automaton a = test::through_json(test::rebuilt(raw, order, used, numbers));
    INFO("round " << round);
    const std::string text = write(a);
    INFO(text);
    const Automaton again = test::through_json(read(text));
    test::require_equal(again, as_read_back(a), false);
  }
}

TEST_CASE("ads: the automata of specs/ survive the trip or are refused with the reason") {
  const std::map<std::string, std::string> refused{
      {"small_factory/buffer.json", "event 'b1' is not a TCT event number"},
      {"small_factory/machine1.json", "event 'a1' is not a TCT event number"},
      {"small_factory/machine2.json", "event 'a2' is not a TCT event number"}};
  const std::filesystem::path root = DES_SOURCE_DIR "/specs/des";
  int carried = 0, seen_refused = 0;
  for (const auto& dir : std::filesystem::directory_iterator(root))
    for (const auto& entry : std::filesystem::directory_iterator(dir.path())) {
      const std::string relative = entry.path().lexically_relative(root).generic_string();
      std::ifstream in(entry.path());
      if (nlohmann::json::parse(in).contains("plant")) continue;  // a problem, not an automaton
      INFO(relative);
      const Automaton a = read_automaton_json_file(entry.path().string());
      const auto why = refused.find(relative);
      if (why != refused.end()) {
        CHECK_THROWS_WITH(write(a), Contains(why->second));
        ++seen_refused;
        continue;
      }
      test::require_equal(test::through_json(read(write(a))), as_read_back(a), false);
      ++carried;
    }
  CHECK(carried == 5);  // the transfer line's automata, which are numbered as in TCT
  CHECK(seen_refused == 3);
}

TEST_CASE("ads: the textbook files of tests/data/tct") {
  const std::string dir = DES_SOURCE_DIR "/tests/data/tct/";
  CHECK(std::distance(std::filesystem::directory_iterator(dir), {}) ==
        static_cast<std::ptrdiff_t>(test::textbook_sizes().size()));
  for (const test::TextbookSize& size : test::textbook_sizes()) {
    INFO(size.name);
    const Automaton a = read_ads_file(dir + size.name + ".ads");
    CHECK(a.name() == size.name);
    test::check_textbook_size(a, size);
    CHECK(a.marked()[0] == 1);
    test::require_equal(read(write(a)), a);
  }
}
