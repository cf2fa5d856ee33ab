// rename_events: the same automaton under new event names, and its refusals.

#include <catch2/catch.hpp>

#include "des/build_automaton.h"
#include "des/checks/language.h"
#include "des/operations/event_renaming.h"
#include "des/support/error.h"

using namespace des;
using des::test::build;

TEST_CASE("rename_events keeps everything but the names") {
  const Automaton a = build("A", 3, {{0, "a", 1}, {1, "b", 2}, {2, "a", 0}}, {2}, {"a"});
  const Automaton r = rename_events(a, {"x.a", "x.b"});
  REQUIRE(r.alphabet().size() == 2);
  CHECK(r.alphabet()[0].name == "x.a");
  CHECK(r.alphabet()[1].name == "x.b");
  CHECK(r.alphabet()[0].controllable());
  CHECK_FALSE(r.alphabet()[1].controllable());
  CHECK(r.alphabet().find("x.b") == 1);
  CHECK(r.num_states() == a.num_states());
  CHECK(r.initial_states() == a.initial_states());
  for (StateId s = 0; s < a.num_states(); ++s) {
    CHECK(r.is_marked(s) == a.is_marked(s));
    CHECK(r.state_label(s) == a.state_label(s));
    for (EventId e = 0; e < 2; ++e) CHECK(r.successor(s, e) == a.successor(s, e));
  }
  // Renamed back, the languages are the original ones.
  CHECK(languages_equal(rename_events(r, {"a", "b"}), a).holds);
}

TEST_CASE("rename_events refuses a wrong count and a repeated name") {
  const Automaton a = build("A", 2, {{0, "a", 1}, {1, "b", 0}}, {0});
  CHECK_THROWS_AS(rename_events(a, {"x"}), ModelError);
  CHECK_THROWS_AS(rename_events(a, {"x", "x"}), ModelError);
}
