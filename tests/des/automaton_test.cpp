#include <catch2/catch.hpp>

#include "des/automaton.h"
#include "des/error.h"
#include "des/trim.h"

using namespace des;

TEST_CASE("builder sorts transitions by (source, event, target) and drops duplicates") {
  AutomatonBuilder b("a");
  EventId x = b.add_event({"x"});
  EventId y = b.add_event({"y"});
  StateId s0 = b.add_state("s0"), s1 = b.add_state("s1");
  b.add_transition(s0, y, s1);
  b.add_transition(s0, x, s1);
  b.add_transition(s0, x, s0);
  b.add_transition(s0, x, s0);
  b.add_initial(s0);
  Automaton a = std::move(b).build();
  REQUIRE(a.num_transitions() == 3);
  auto r = a.transitions_from(s0);
  std::vector<Transition> got(r.begin(), r.end());
  CHECK(got == std::vector<Transition>{{x, s0}, {x, s1}, {y, s1}});
  CHECK_FALSE(a.is_deterministic());
  CHECK(a.successor(s0, y) == s1);
  CHECK(a.successor(s1, x) == kNoState);
}

TEST_CASE("builder rejects transitions on unknown states") {
  AutomatonBuilder b;
  EventId x = b.add_event({"x"});
  b.add_states(1);
  b.add_transition(0, x, 3);
  CHECK_THROWS_AS(std::move(b).build(), ModelError);
}

TEST_CASE("trim keeps states that are reachable and coreachable") {
  // 0 -a-> 1 -b-> 2(marked); 1 -c-> 3 (blocking); 4 unreachable
  AutomatonBuilder b;
  EventId a = b.add_event({"a"}), bb = b.add_event({"b"}), c = b.add_event({"c"});
  b.add_states(5);
  b.add_initial(0);
  b.set_marked(2);
  b.set_marked(4);
  b.add_transition(0, a, 1);
  b.add_transition(1, bb, 2);
  b.add_transition(1, c, 3);
  b.add_transition(4, a, 0);
  Automaton g = std::move(b).build();
  Automaton t = trim(g);
  CHECK(t.num_states() == 3);
  CHECK(t.num_transitions() == 2);
  CHECK(t.initial_state() == 0);
  CHECK(t.is_marked(2));
  auto rev = reverse_index(g);
  CHECK(rev.offsets[1] == 1);  // state 0 has one predecessor (4)
  CHECK(rev.sources[0] == 4);
}
