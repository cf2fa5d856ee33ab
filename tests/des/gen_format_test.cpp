#include <catch2/catch.hpp>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <random>
#include <set>
#include <sstream>
#include <tuple>

#include "des/core/automaton.h"
#include "des/io/gen_format.h"
#include "des/support/error.h"

using namespace des;
using Catch::Matchers::Contains;

namespace {

Automaton read(const std::string& text) {
  std::istringstream in(text);
  return read_gen(in, "t.gen");
}

std::string write(const Automaton& a) {
  std::ostringstream out;
  write_gen(out, a);
  return out.str();
}

StateId state(const Automaton& a, const std::string& name) {
  const auto& names = a.state_names();
  const auto it = std::find(names.begin(), names.end(), name);
  REQUIRE(it != names.end());
  return static_cast<StateId>(it - names.begin());
}

EventId event(const Automaton& a, const std::string& name) {
  const EventId e = a.alphabet().find(name);
  REQUIRE(e != Alphabet::kNoEvent);
  return e;
}

using NamedTriple = std::tuple<std::string, std::string, std::string>;

std::set<NamedTriple> named_transitions(const Automaton& a) {
  std::set<NamedTriple> out;
  for (StateId s = 0; s < a.num_states(); ++s)
    for (const Transition& t : a.transitions_from(s))
      out.emplace(a.state_label(s), a.alphabet()[t.event].name, a.state_label(t.target));
  return out;
}

std::set<std::string> labels(const Automaton& a, const std::vector<StateId>& states) {
  std::set<std::string> out;
  for (StateId s : states) out.insert(a.state_label(s));
  return out;
}

std::vector<StateId> marked_states(const Automaton& a) {
  std::vector<StateId> out;
  for (StateId s = 0; s < a.num_states(); ++s)
    if (a.is_marked(s)) out.push_back(s);
  return out;
}

// Same name, alphabet (names and attributes by id), states, initial, marked and
// transitions by id. Anonymous states of `expected` must come back named id + 1.
void require_same(const Automaton& expected, const Automaton& got) {
  CHECK(got.name() == expected.name());
  REQUIRE(got.alphabet().size() == expected.alphabet().size());
  for (EventId e = 0; e < expected.alphabet().size(); ++e) {
    INFO("event " << expected.alphabet()[e].name);
    CHECK(got.alphabet()[e].name == expected.alphabet()[e].name);
    CHECK(got.alphabet()[e].control == expected.alphabet()[e].control);
    CHECK(got.alphabet()[e].observable == expected.alphabet()[e].observable);
  }
  REQUIRE(got.num_states() == expected.num_states());
  if (expected.has_state_names()) {
    CHECK(got.state_names() == expected.state_names());
  } else {
    std::vector<std::string> numbers;
    for (StateId s = 0; s < expected.num_states(); ++s) numbers.push_back(std::to_string(s + 1));
    CHECK(got.state_names() == numbers);
  }
  CHECK(got.initial_states() == expected.initial_states());
  CHECK(got.marked() == expected.marked());
  CHECK(got.offsets() == expected.offsets());
  CHECK(got.transitions() == expected.transitions());
}

void check_error(const std::string& text, int line, const std::string& fragment) {
  INFO(text);
  try {
    read(text);
    FAIL("no InputError");
  } catch (const InputError& e) {
    CHECK(e.file() == "t.gen");
    CHECK(e.place() == "line " + std::to_string(line));
    CHECK_THAT(e.reason(), Contains(fragment));
  }
}

}  // namespace

TEST_CASE("gen: native layout with attributes, comments, entities and CRLF") {
  const std::string text =
      "% a leading comment\r\n"
      "<Generator name=\"overridden\">\r\n"
      "\"m&amp;c &lt;1&gt;\"\r\n"
      "<Alphabet>\r\n"
      "alpha +C+ beta +c+ \"gam ma\" +Co+ delta +o+ % comment inside a section\r\n"
      "eps 0x3 zeta 0x0 eta +YP+ theta <Extra> junk <Deep> 1 2 </Deep> </Extra>\r\n"
      "</Alphabet>\r\n"
      "<States> idle +QYpYe+ 'busy one' down </States>\r\n"
      "<TransRel>\r\n"
      "idle alpha \"busy one\"\r\n"
      "\"busy one\" beta idle +Flag+\r\n"
      "'busy one' \"gam ma\" down\r\n"
      "down delta idle\r\n"
      "idle eps idle\r\n"
      "</TransRel>\r\n"
      "<InitStates> idle </InitStates>\r\n"
      "<MarkedStates> idle down </MarkedStates>\r\n"
      "</Generator>\r\n";
  const Automaton a = read(text);
  CHECK(a.name() == "m&c <1>");

  struct Expected {
    const char* name;
    Control control;
    bool observable;
  };
  const Expected events[] = {
      {"alpha", Control::controllable, true},    {"beta", Control::uncontrollable, true},
      {"gam ma", Control::controllable, false},  {"delta", Control::unspecified, false},
      {"eps", Control::controllable, true},      {"zeta", Control::uncontrollable, false},
      {"eta", Control::unspecified, true},       {"theta", Control::unspecified, true}};
  REQUIRE(a.alphabet().size() == 8);
  for (EventId e = 0; e < 8; ++e) {
    INFO(events[e].name);
    CHECK(a.alphabet()[e].name == events[e].name);
    CHECK(a.alphabet()[e].control == events[e].control);
    CHECK(a.alphabet()[e].observable == events[e].observable);
  }
  CHECK(a.state_names() == std::vector<std::string>{"idle", "busy one", "down"});
  CHECK(named_transitions(a) == std::set<NamedTriple>{{"idle", "alpha", "busy one"},
                                                      {"busy one", "beta", "idle"},
                                                      {"busy one", "gam ma", "down"},
                                                      {"down", "delta", "idle"},
                                                      {"idle", "eps", "idle"}});
  CHECK(a.initial_states() == std::vector<StateId>{state(a, "idle")});
  CHECK(labels(a, marked_states(a)) == std::set<std::string>{"idle", "down"});
}

TEST_CASE("gen: the name= attribute names the generator when no name token follows") {
  const Automaton a = read("<Generator name=\"plant A\"> <TransRel> </TransRel> </Generator>");
  CHECK(a.name() == "plant A");
  CHECK(a.num_states() == 0);
}

TEST_CASE("gen: numeric states are indices, ordered by index and named by it") {
  const Automaton a = read(
      "<Generator>\n<States> 1 7 3 </States>\n"
      "<TransRel> 1 a 7  7 b 3  3 a 1 </TransRel>\n<InitStates> 7 </InitStates>\n"
      "<MarkedStates> 3 </MarkedStates>\n</Generator>\n");
  CHECK(a.state_names() == std::vector<std::string>{"1", "3", "7"});
  CHECK(a.initial_states() == std::vector<StateId>{2});
  CHECK(a.is_marked(1));
  CHECK(a.successor(0, event(a, "a")) == 2);
  CHECK(a.successor(2, event(a, "b")) == 1);
  CHECK(a.successor(1, event(a, "a")) == 0);
  // Events without any attribute in a plain generator say nothing about control.
  for (const Event& e : a.alphabet()) CHECK(e.control == Control::unspecified);

  // The writer keeps the numbers, so the file stays numeric.
  const std::string text = write(a);
  CHECK_THAT(text, Contains("<States>\n1\n3\n7\n</States>"));
  CHECK_THAT(text, Contains("\n7 b 3\n"));
  require_same(a, read(text));
}

TEST_CASE("gen: an integer in TransRel refers to a named state by its implicit index") {
  // Named states get indices 1, 2, 3 in order of declaration (libFAUDES's rule).
  const Automaton a = read(
      "<Generator> <States> a b c </States>\n"
      "<TransRel> a x 2  2 y 3 </TransRel> <InitStates> 1 </InitStates> </Generator>");
  CHECK(named_transitions(a) == std::set<NamedTriple>{{"a", "x", "b"}, {"b", "y", "c"}});
  CHECK(labels(a, a.initial_states()) == std::set<std::string>{"a"});
}

TEST_CASE("gen: name#index and Consecutive declare explicit indices") {
  const Automaton a = read(
      "<Generator> <States> s0#1 s5#5 s2#3 </States>\n"
      "<TransRel> s0 a s2  3 b 5  s5 a s0 </TransRel> </Generator>");
  // Sorted by index: s0 (1), s2 (3), s5 (5).
  CHECK(a.state_names() == std::vector<std::string>{"s0", "s2", "s5"});
  CHECK(named_transitions(a) ==
        std::set<NamedTriple>{{"s0", "a", "s2"}, {"s2", "b", "s5"}, {"s5", "a", "s0"}});

  const Automaton c = read(
      "<Generator> <States> 9 <Consecutive> 1 4 </Consecutive> </States>\n"
      "<TransRel> 4 a 9 </TransRel> <MarkedStates> 2 </MarkedStates> </Generator>");
  CHECK(c.state_names() == std::vector<std::string>{"1", "2", "3", "4", "9"});
  CHECK(c.successor(3, event(c, "a")) == 4);
  CHECK(c.is_marked(1));
  CHECK(c.num_marked() == 1);
}

TEST_CASE("gen: short tags, implicit alphabet and states, nondeterminism") {
  const Automaton a = read(
      "<Generator name=\"nd\">\n<T>\n1 a 22\n1 a 3\n22 b 22 +X+\n3 tau 1\n</T>\n"
      "<I> 1 3 </I>\n<M> 3 </M>\n</Generator>\n");
  CHECK(a.state_names() == std::vector<std::string>{"1", "3", "22"});
  CHECK(a.alphabet().size() == 3);
  CHECK(a.num_transitions() == 4);
  CHECK(a.initial_states() == std::vector<StateId>{0, 1});
  CHECK_FALSE(a.is_deterministic());
  CHECK(named_transitions(a) == std::set<NamedTriple>{{"1", "a", "22"},
                                                      {"1", "a", "3"},
                                                      {"22", "b", "22"},
                                                      {"3", "tau", "1"}});
}

TEST_CASE("gen: without InitStates there is no initial state") {
  const Automaton a = read("<Generator> <TransRel> x a y </TransRel> </Generator>");
  CHECK(a.num_states() == 2);
  CHECK(a.initial_states().empty());
  CHECK(a.initial_state() == kNoState);
  CHECK(a.num_marked() == 0);
}

TEST_CASE("gen: states listed only in InitStates are created when States is absent") {
  const Automaton a = read("<Generator> <T> </T> <I> 1 </I> <M> 1 </M> </Generator>");
  CHECK(a.num_states() == 1);
  CHECK(a.initial_states() == std::vector<StateId>{0});
  CHECK(a.is_marked(0));
}

TEST_CASE("gen: legacy cGenerator lists the controllable and observable events") {
  const std::string inner =
      "<Generator> \"legacy\" <Alphabet> a b c </Alphabet>\n"
      "<States> p q </States> <TransRel> p a q q b p q c q </TransRel>\n"
      "<InitStates> p </InitStates> <MarkedStates> p </MarkedStates> </Generator>\n";
  SECTION("inside EventAttributes") {
    const Automaton g = read("<cGenerator>\n" + inner +
                             "<EventAttributes> <Controllable> a c </Controllable> "
                             "</EventAttributes>\n</cGenerator>\n");
    CHECK(g.name() == "legacy");
    CHECK(g.alphabet()[event(g, "a")].control == Control::controllable);
    CHECK(g.alphabet()[event(g, "b")].control == Control::uncontrollable);
    CHECK(g.alphabet()[event(g, "c")].control == Control::controllable);
    for (const Event& e : g.alphabet()) CHECK(e.observable);
  }
  SECTION("directly, with an Observable list") {
    const Automaton g = read("<cGenerator>\n" + inner +
                             "<Controllable> b </Controllable>\n"
                             "<Observable> a b </Observable>\n</cGenerator>\n");
    CHECK(g.alphabet()[event(g, "a")].control == Control::uncontrollable);
    CHECK(g.alphabet()[event(g, "b")].control == Control::controllable);
    CHECK(g.alphabet()[event(g, "c")].control == Control::uncontrollable);
    CHECK(g.alphabet()[event(g, "a")].observable);
    CHECK_FALSE(g.alphabet()[event(g, "c")].observable);
  }
  SECTION("an event in Controllable must be in the alphabet") {
    check_error("<cGenerator>\n" + inner + "<Controllable>\nzz\n</Controllable>\n</cGenerator>",
                6, "event 'zz' in <Controllable> is not in the alphabet");
  }
}

TEST_CASE("gen: a System file declares its unflagged events uncontrollable") {
  const Automaton g = read(
      "<Generator name=\"sup\" ftype=\"System\"> <Alphabet> a +C+ b </Alphabet>\n"
      "<TransRel> 1 a 2 2 b 1 </TransRel> </Generator>");
  CHECK(g.alphabet()[event(g, "a")].control == Control::controllable);
  CHECK(g.alphabet()[event(g, "b")].control == Control::uncontrollable);
}

TEST_CASE("gen: the XML variant reads like the native layout") {
  const Automaton xml = read(
      "<?xml version=\"1.0\" encoding=\"utf-8\"?>\n<!DOCTYPE Generator>\n"
      "<!-- written by hand -->\n"
      "<Generator name=\"x\" ftype=\"Generator\">\n"
      "<Alphabet> <Event name=\"a\"/> <Event name=\"c\"> <Controllable/> </Event>\n"
      "<Event name=\"h\"> <Unobservable/> </Event> </Alphabet>\n"
      "<StateSet> <State id=\"1\" name=\"idle\"> <Initial/> </State>\n"
      "<State id=\"2\" name=\"busy\"> <Marked/> </State> <State id=\"4\"/> </StateSet>\n"
      "<TransitionRelation> <Transition x1=\"1\" event=\"a\" x2=\"2\"/>\n"
      "<Transition x1=\"2\" event=\"c\" x2=\"4\"/> <Transition x1=\"4\" event=\"h\" x2=\"1\"/>\n"
      "</TransitionRelation>\n</Generator>\n");
  const Automaton native = read(
      "<Generator name=\"x\"> <Alphabet> a c +C+ h +o+ </Alphabet>\n"
      "<States> idle busy 4 </States> <TransRel> idle a busy busy c 4 4 h idle </TransRel>\n"
      "<InitStates> idle </InitStates> <MarkedStates> busy </MarkedStates> </Generator>");
  CHECK(native.state_names() == std::vector<std::string>{"idle", "busy", "4"});
  require_same(native, xml);
}

TEST_CASE("gen: malformed input gives InputError at the right line") {
  SECTION("truncated: missing </Generator>") {
    check_error("<Generator>\n<TransRel>\na x b\n</TransRel>\n", 4,
                "file ends before </Generator> (opened on line 1)");
  }
  SECTION("truncated: missing </TransRel>") {
    check_error("<Generator>\n<TransRel>\na x b\n", 3,
                "file ends before </TransRel> (opened on line 2)");
    check_error("<Generator>\n<TransRel>\na x b\n<InitStates> a </InitStates>\n</Generator>\n", 5,
                "stray </Generator> inside <TransRel> (opened on line 2)");
  }
  SECTION("undeclared event or state") {
    check_error("<Generator> <Alphabet> a </Alphabet>\n<TransRel>\ns a t\ns b t\n</TransRel>\n"
                "</Generator>",
                4, "event 'b' is not in the alphabet");
    check_error("<Generator>\n<States> s t </States>\n<TransRel>\ns a t\nt a u\n</TransRel>\n"
                "</Generator>",
                5, "unknown state 'u'");
    check_error("<Generator>\n<States> 1 2 </States>\n<TransRel>\n1 a 3\n</TransRel>\n</Generator>",
                4, "unknown state 3");
  }
  SECTION("duplicate states") {
    check_error("<Generator>\n<States>\nx y\nx\n</States>\n<TransRel> </TransRel>\n</Generator>", 4,
                "state 'x' declared twice");
    check_error("<Generator>\n<States> 1 2\n2 </States>\n<TransRel> </TransRel>\n</Generator>", 3,
                "state 2 declared twice");
  }
  SECTION("incomplete transition triple") {
    check_error("<Generator>\n<TransRel>\n1 a 2\n2 b\n</TransRel>\n</Generator>", 4,
                "incomplete transition (2 'b')");
    check_error("<Generator>\n<TransRel>\n1 a 2\n\n3\n</TransRel>\n</Generator>", 5,
                "incomplete transition (3)");
  }
  SECTION("stray end tag") {
    check_error("<Generator>\n</Alphabet>\n<TransRel> </TransRel>\n</Generator>", 2,
                "stray </Alphabet> inside <Generator>");
    check_error("<Generator> <TransRel> </TransRel> </Generator>\n</Generator>", 2,
                "unexpected </Generator> after the generator");
  }
  SECTION("unterminated quoted string") {
    check_error("<Generator>\n<TransRel>\n\"a x b\n</TransRel>\n</Generator>", 3,
                "unterminated quoted string");
  }
  SECTION("unknown InitStates entry") {
    check_error("<Generator>\n<States> a b </States>\n<TransRel> a x b </TransRel>\n"
                "<InitStates>\nc\n</InitStates>\n</Generator>",
                5, "unknown state 'c'");
  }
  SECTION("line numbers count CRLF lines, comments and multi-line tags") {
    check_error("% one\r\n<Generator\r\n name=\"g\">\r\n% four\r\n<TransRel> % five\r\n"
                "1 e 2 3.5 e 1\r\n</TransRel>\r\n</Generator>\r\n",
                6, "expected a state or an event, found number 3.5");
  }
  SECTION("layout errors") {
    check_error("<Automaton> </Automaton>", 1, "expected <Generator>, found <Automaton>");
    check_error("<Generator>\n<TransRel> </TransRel>\n<States> </States>\n</Generator>", 3,
                "<States> out of place");
    check_error("<Generator>\n<Alphabet> a </Alphabet>\n</Generator>", 3,
                "generator has no <TransRel> section");
    check_error("<Generator>\n<TransRel>\n1 2 3\n</TransRel>\n</Generator>", 3,
                "expected an event name, found number 2");
    check_error("<Generator>\n<Alphabet> +C+ a </Alphabet>\n<T> </T>\n</Generator>", 2,
                "attribute +C+ before any event");
    check_error("<Generator>\n<Alphabet> a b\na </Alphabet>\n<T> </T>\n</Generator>", 3,
                "event 'a' declared twice");
    check_error("<Generator>\n<States> s0#1\ns1 </States>\n<T> </T>\n</Generator>", 3,
                "mixes name#index and plain state names");
    check_error("<Generator>\n<States> <Consecutive> 5 2 </Consecutive> </States>\n<T> </T>\n"
                "</Generator>",
                2, "empty range 5..2");
    check_error("<Generator>\n<T> a b c </T>\nstray\n</Generator>", 3, "unexpected 'stray' between the sections");
  }
  SECTION("a quoted name that is also an anonymous state's index") {
    check_error("<Generator>\n<States> 1\n\"1\" </States>\n<T> </T>\n</Generator>", 3,
                "state name '1' is also the index of an anonymous state");
  }
}

TEST_CASE("gen: read_gen_file names the path when the file cannot be opened") {
  try {
    read_gen_file("/nonexistent/dir/x.gen");
    FAIL("no InputError");
  } catch (const InputError& e) {
    CHECK(e.file() == "/nonexistent/dir/x.gen");
    CHECK(e.place().empty());
    CHECK(e.reason() == "cannot open");
  }
}

TEST_CASE("gen: write_gen writes the native layout") {
  AutomatonBuilder b("m \"1\"");
  const EventId a = b.add_event({"a", Control::controllable, true});
  const EventId bc = b.add_event({"b c", Control::uncontrollable, false});
  const EventId d = b.add_event({"d"});
  const StateId idle = b.add_state("idle"), x = b.add_state("x#1"), n7 = b.add_state("7");
  b.add_transition(idle, a, x);
  b.add_transition(x, bc, n7);
  b.add_transition(n7, d, idle);
  b.add_initial(idle);
  b.set_marked(n7);
  const Automaton g = std::move(b).build();
  const std::string expected =
      "<Generator name=\"m &quot;1&quot;\">\n\n"
      "<Alphabet>\na +C+\n\"b c\" +co+\nd\n</Alphabet>\n\n"
      "<States>\nidle\n\"x#1\"\n\"7\"\n</States>\n\n"
      "<TransRel>\nidle a \"x#1\"\n\"x#1\" \"b c\" \"7\"\n\"7\" d idle\n</TransRel>\n\n"
      "<InitStates>\nidle\n</InitStates>\n\n"
      "<MarkedStates>\n\"7\"\n</MarkedStates>\n\n</Generator>\n";
  CHECK(write(g) == expected);
  require_same(g, read(expected));
}

TEST_CASE("gen: anonymous states are written as a Consecutive range from 1") {
  AutomatonBuilder b;
  const EventId e = b.add_event({"e"});
  b.add_states(3);
  b.add_transition(0, e, 2);
  b.add_initial(1);
  const Automaton g = std::move(b).build();
  const std::string text = write(g);
  CHECK_THAT(text, Contains("<Consecutive> 1 3 </Consecutive>"));
  CHECK_THAT(text, Contains("\n1 e 3\n"));
  require_same(g, read(text));
}

TEST_CASE("gen: write_gen rejects names the format cannot hold") {
  AutomatonBuilder b("dup");
  b.add_state("x");
  b.add_state("x");
  std::ostringstream out;
  CHECK_THROWS_AS(write_gen(out, std::move(b).build()), ModelError);
  AutomatonBuilder c("empty");
  c.add_state("");
  CHECK_THROWS_AS(write_gen(out, std::move(c).build()), ModelError);
}

TEST_CASE("gen: random automata survive write_gen then read_gen") {
  // Names chosen to trip a writer that quotes too little: numbers, keywords libFAUDES
  // reads as numbers, markup, entities, option syntax, name#index, control characters.
  const std::vector<std::string> pool = {
      "a",     "b c",    "q\"uote", "x#1",  "%pct",  "<lt>",     "&amp;",  "12",
      "true",  "+C+",    "tab\tx",  "nl\nx", "\xC3\xBCml", "_u", "a-b[1].c", "0x3",
      "-1",    "1.5",    "'s",      "inf",  "",      "cr\rx",    "a+",     "07"};
  std::mt19937 rng(20240607);
  for (int round = 0; round < 300; ++round) {
    INFO("round " << round);
    auto pick = [&](int n) { return std::uniform_int_distribution<int>(0, n - 1)(rng); };
    const int mode = pick(3);  // 0 anonymous, 1 names from the pool, 2 increasing numbers
    const auto num_states = static_cast<StateId>(pick(7));
    AutomatonBuilder b(pick(2) != 0 ? pool[static_cast<std::size_t>(pick(20))] : "");
    const int num_events = pick(5);
    for (int e = 0; e < num_events; ++e) {
      std::string name = pool[static_cast<std::size_t>(pick(20))] + std::to_string(e);
      b.add_event({name, static_cast<Control>(pick(3)), pick(3) != 0});
    }
    std::uint64_t number = 0;
    if (mode == 0) b.add_states(num_states);
    for (StateId s = 0; mode != 0 && s < num_states; ++s) {
      if (mode == 1) {
        // The digit suffix keeps names unique and makes "x#1" + "3" look like name#index.
        b.add_state(pool[s == 0 ? 20 : static_cast<std::size_t>(pick(24))] + std::to_string(s));
      } else {
        number += static_cast<std::uint64_t>(1 + pick(3));
        b.add_state(std::to_string(number));
      }
    }
    for (StateId s = 0; s < num_states; ++s) {
      if (pick(3) == 0) b.set_marked(s);
      if (pick(4) == 0) b.add_initial(s);
    }
    const int num_transitions = num_events == 0 || num_states == 0 ? 0 : pick(15);
    for (int t = 0; t < num_transitions; ++t)
      b.add_transition(static_cast<StateId>(pick(static_cast<int>(num_states))),
                       static_cast<EventId>(pick(num_events)),
                       static_cast<StateId>(pick(static_cast<int>(num_states))));
    const Automaton g = std::move(b).build();
    const std::string text = write(g);
    INFO(text);
    require_same(g, read(text));
  }
}

TEST_CASE("gen: the fixture files in the layouts libFAUDES writes") {
  const std::filesystem::path dir = DES_SOURCE_DIR "/tests/data/gen";
  std::vector<std::string> names;
  for (const auto& entry : std::filesystem::directory_iterator(dir))
    if (entry.path().extension() == ".gen") names.push_back(entry.path().filename().string());
  std::sort(names.begin(), names.end());
  CHECK(names == std::vector<std::string>{"arm.gen", "legacy_valve.gen", "lift_plant.gen",
                                          "lift_spec.gen", "press.gen", "ring.gen",
                                          "short_form.gen", "tank.gen"});
  for (const std::string& name : names) {
    INFO(name);
    const Automaton a = read_gen_file((dir / name).string());
    CHECK(a.num_states() > 0);
    require_same(a, read(write(a)));
  }

  const auto fixture = [&](const char* name) { return read_gen_file((dir / name).string()); };
  const auto count_control = [](const Automaton& a, Control c) {
    return std::count_if(a.alphabet().begin(), a.alphabet().end(),
                         [c](const Event& e) { return e.control == c; });
  };
  SECTION("quoted names, the name as a string after the tag, tabs and CRLF") {
    const Automaton a = fixture("press.gen");
    CHECK(a.name() == "hydraulic press");
    CHECK(a.state_names() == std::vector<std::string>{"up", "down", "stuck"});
    CHECK(a.num_transitions() == 3);
    CHECK(a.alphabet()[event(a, "lower")].control == Control::controllable);
    CHECK(a.alphabet()[event(a, "raise")].control == Control::controllable);
    CHECK(a.alphabet()[event(a, "jam")].control == Control::unspecified);
    CHECK(a.successor(state(a, "down"), event(a, "jam")) == state(a, "stuck"));
    CHECK(a.is_marked(state(a, "up")));
    const Automaton tank = fixture("tank.gen");
    CHECK(tank.name() == "tank");
    CHECK(tank.num_states() == 2);
    CHECK(tank.num_transitions() == 2);
    CHECK(count_control(tank, Control::unspecified) == 2);
  }
  SECTION("the legacy <cGenerator> with <EventAttributes><Controllable>") {
    const Automaton a = fixture("legacy_valve.gen");
    CHECK(a.name() == "valve");
    CHECK(a.alphabet()[event(a, "open")].control == Control::controllable);
    CHECK(a.alphabet()[event(a, "close")].control == Control::controllable);
    CHECK(a.alphabet()[event(a, "leak")].control == Control::uncontrollable);
    CHECK(a.successor(state(a, "flowing"), event(a, "leak")) == state(a, "flowing"));
  }
  SECTION("name= attribute, bare names, +C+ and +o+, name#index out of order") {
    const Automaton a = fixture("arm.gen");
    CHECK(a.name() == "robot arm");
    // Numbered by index: rest#2, hold#3, reach#5, carry#8.
    CHECK(a.state_names() == std::vector<std::string>{"rest", "hold", "reach", "carry"});
    CHECK(a.num_transitions() == 7);
    CHECK(count_control(a, Control::controllable) == 3);
    CHECK(a.alphabet()[event(a, "grab")].control == Control::unspecified);
    CHECK_FALSE(a.alphabet()[event(a, "slip")].observable);
    CHECK_FALSE(a.alphabet()[event(a, "sense")].observable);
    CHECK(a.alphabet()[event(a, "drop")].observable);
    CHECK(a.successor(state(a, "carry"), event(a, "drop")) == state(a, "rest"));
  }
  SECTION("short tags, implicit states and events, numeric states, nondeterminism") {
    const Automaton a = fixture("short_form.gen");
    CHECK(a.state_names() ==
          std::vector<std::string>{"1", "3", "4", "5", "6", "7", "10", "12", "50"});
    CHECK(a.num_transitions() == 11);
    CHECK(a.alphabet().size() == 4);
    CHECK(a.initial_states() == std::vector<StateId>{state(a, "1")});
    CHECK(a.num_marked() == 2);
    CHECK(a.is_marked(state(a, "4")));
    CHECK(a.is_marked(state(a, "7")));
    CHECK_FALSE(a.is_deterministic());
  }
  SECTION("comments inside sections, +c+, a named state referred to by its index") {
    const Automaton a = fixture("ring.gen");
    CHECK(a.num_states() == 7);
    CHECK(a.num_transitions() == 9);
    CHECK(a.alphabet()[event(a, "c")].control == Control::controllable);
    CHECK(a.alphabet()[event(a, "u")].control == Control::uncontrollable);
    CHECK(a.successor(state(a, "p5"), event(a, "c")) == state(a, "p6"));
    CHECK(a.num_marked() == 2);
  }
  SECTION("machine-written files: statistics comments, <Consecutive>, numeric relations") {
    // Counts from the statistics comment at the top of each file.
    const Automaton plant = fixture("lift_plant.gen");
    CHECK(plant.num_states() == 36);
    CHECK(plant.num_transitions() == 198);
    CHECK(plant.alphabet().size() == 9);
    CHECK(plant.initial_states() == std::vector<StateId>{state(plant, "7")});
    CHECK(plant.num_marked() == 4);
    CHECK(count_control(plant, Control::controllable) == 3);
    CHECK(plant.is_deterministic());
    const Automaton spec = fixture("lift_spec.gen");
    CHECK(spec.num_states() == 18);
    CHECK(spec.num_transitions() == 108);
    CHECK(spec.alphabet().size() == 10);
    CHECK(spec.num_marked() == 2);
    CHECK(count_control(spec, Control::unspecified) == 10);
    CHECK_FALSE(plant.alphabet().contains("l_door"));
  }
}

TEST_CASE("gen: reading a large numeric file", "[.][perf]") {
  // 10^5 states x 10 events: the 10^6-transition size the reader is meant to handle fast.
  const int n = 100000, k = 10;
  std::string text = "<Generator name=\"big\">\n<Alphabet>\n";
  for (int e = 0; e < k; ++e) text += "ev" + std::to_string(e) + (e % 2 ? " +C+\n" : "\n");
  text += "</Alphabet>\n<States> <Consecutive> 1 " + std::to_string(n) +
          " </Consecutive> </States>\n<TransRel>\n";
  std::mt19937 rng(7);
  for (int s = 1; s <= n; ++s)
    for (int e = 0; e < k; ++e)
      text += std::to_string(s) + " ev" + std::to_string(e) + " " +
              std::to_string(1 + static_cast<int>(rng() % n)) + "\n";
  text += "</TransRel>\n<InitStates> 1 </InitStates>\n<MarkedStates> 1 </MarkedStates>\n"
          "</Generator>\n";
  const auto start = std::chrono::steady_clock::now();
  const Automaton a = read(text);
  const auto middle = std::chrono::steady_clock::now();
  const std::string again = write(a);
  const auto stop = std::chrono::steady_clock::now();
  using ms = std::chrono::milliseconds;
  WARN("read " << text.size() / 1000000 << " MB in "
               << std::chrono::duration_cast<ms>(middle - start).count() << " ms, wrote in "
               << std::chrono::duration_cast<ms>(stop - middle).count() << " ms");
  CHECK(a.num_states() == static_cast<StateId>(n));
  CHECK(a.num_transitions() == static_cast<std::size_t>(n) * k);
  require_same(a, read(again));
}
