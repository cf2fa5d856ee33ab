#include <catch2/catch.hpp>

#include <algorithm>
#include <numeric>
#include <random>

#include "des/checks/language.h"
#include "des/operations/minimize.h"
#include "des/operations/trim.h"
#include "des/support/error.h"
#include "random_automata.h"

using namespace des;

namespace {

/// Number of Myhill-Nerode classes of the reachable states, computed naively: a pair is
/// distinguishable when the marks or the sets of defined events differ, or when some
/// common event leads to a distinguishable pair; iterate to the fixpoint.
std::size_t nerode_classes(const Automaton& a) {
  const StateId n = a.num_states();
  std::vector<bool> reachable(n, false);
  std::vector<StateId> stack(a.initial_states().begin(), a.initial_states().end());
  for (StateId s : stack) reachable[s] = true;
  while (!stack.empty()) {
    StateId s = stack.back();
    stack.pop_back();
    for (const Transition& t : a.transitions_from(s))
      if (!reachable[t.target]) reachable[t.target] = true, stack.push_back(t.target);
  }
  const EventId k = static_cast<EventId>(a.alphabet().size());
  std::vector<std::vector<bool>> distinct(n, std::vector<bool>(n, false));
  for (StateId p = 0; p < n; ++p)
    for (StateId q = 0; q < n; ++q) {
      bool differ = a.is_marked(p) != a.is_marked(q);
      for (EventId e = 0; e < k; ++e)
        differ = differ || ((a.successor(p, e) == kNoState) != (a.successor(q, e) == kNoState));
      distinct[p][q] = differ;
    }
  for (bool changed = true; changed;) {
    changed = false;
    for (StateId p = 0; p < n; ++p)
      for (StateId q = 0; q < n; ++q) {
        if (distinct[p][q]) continue;
        for (EventId e = 0; e < k; ++e) {
          StateId x = a.successor(p, e), y = a.successor(q, e);
          if (x != kNoState && y != kNoState && distinct[x][y]) {
            distinct[p][q] = true;
            changed = true;
            break;
          }
        }
      }
  }
  std::size_t classes = 0;
  for (StateId p = 0; p < n; ++p) {
    if (!reachable[p]) continue;
    bool fresh = true;
    for (StateId q = 0; q < p && fresh; ++q)
      if (reachable[q] && !distinct[p][q]) fresh = false;
    if (fresh) ++classes;
  }
  return classes;
}

void require_identical(const Automaton& x, const Automaton& y) {
  REQUIRE(x.num_states() == y.num_states());
  CHECK(x.offsets() == y.offsets());
  CHECK(x.transitions() == y.transitions());
  CHECK(x.initial_states() == y.initial_states());
  CHECK(x.marked() == y.marked());
}

/// A differently numbered automaton with the same languages: every state is split into
/// `copies` clones, each transition goes to a random clone of its target, ids are
/// shuffled, and a few unreachable states are thrown in.
Automaton scrambled_copy(const Automaton& a, std::mt19937_64& rng, StateId copies) {
  const StateId n = a.num_states(), junk = 3;
  const StateId total = n * copies + junk;
  std::vector<StateId> id(total);
  std::iota(id.begin(), id.end(), 0);
  std::shuffle(id.begin(), id.end(), rng);
  auto clone = [&](StateId s, StateId c) { return id[s * copies + c]; };
  AutomatonBuilder b("scrambled", a.alphabet());
  b.add_states(total);
  for (StateId s = 0; s < n; ++s)
    for (StateId c = 0; c < copies; ++c) {
      b.set_marked(clone(s, c), a.is_marked(s));
      for (const Transition& t : a.transitions_from(s))
        b.add_transition(clone(s, c), t.event,
                         clone(t.target, static_cast<StateId>(test::random_below(rng, copies))));
    }
  for (StateId j = 0; j < junk; ++j) {
    b.set_marked(id[n * copies + j]);
    if (n > 0) b.add_transition(id[n * copies + j], 0, clone(0, 0));
  }
  if (a.initial_state() != kNoState)
    b.add_initial(clone(a.initial_state(), static_cast<StateId>(test::random_below(rng, copies))));
  return std::move(b).build();
}

/// "Even number of a's" over {a, b}, spelled out redundantly with six states.
Automaton even_as_six_states() {
  AutomatonBuilder b("even6");
  EventId a = b.add_event({"a"}), bb = b.add_event({"b"});
  b.add_states(6);
  b.add_initial(0);
  for (StateId s = 0; s < 6; ++s) {
    b.add_transition(s, a, (s + 1) % 6);
    b.add_transition(s, bb, (s + 2) % 6);
    b.set_marked(s, s % 2 == 0);
  }
  return std::move(b).build();
}

}  // namespace

TEST_CASE("minimize: six-state 'even number of a's' DFA becomes the two-state one") {
  Automaton m = minimize(even_as_six_states());
  REQUIRE(m.num_states() == 2);
  REQUIRE(m.initial_state() == 0);
  CHECK(m.is_marked(0));
  CHECK_FALSE(m.is_marked(1));
  CHECK(m.successor(0, 0) == 1);
  CHECK(m.successor(1, 0) == 0);
  CHECK(m.successor(0, 1) == 0);
  CHECK(m.successor(1, 1) == 1);
  CHECK(m.num_transitions() == 4);
  CHECK(m.alphabet().size() == 2);
  CHECK(m.alphabet()[0].name == "a");
}

TEST_CASE("minimize: canonical numbering makes equivalent automata identical") {
  // The same language with four states: parity kept in the state, numbered differently.
  AutomatonBuilder b("even4");
  EventId a = b.add_event({"a"}), bb = b.add_event({"b"});
  b.add_states(4);
  b.add_initial(3);
  b.set_marked(3);
  b.set_marked(1);
  b.add_transition(3, a, 2);
  b.add_transition(2, a, 1);
  b.add_transition(1, a, 0);
  b.add_transition(0, a, 3);
  b.add_transition(3, bb, 1);
  b.add_transition(1, bb, 3);
  b.add_transition(2, bb, 0);
  b.add_transition(0, bb, 2);
  require_identical(minimize(std::move(b).build()), minimize(even_as_six_states()));
}

TEST_CASE("minimize: blocking states stay, equivalent ones merge, unreachable ones go") {
  // 0 -a-> 1(marked) -b-> 3;  0 -b-> 2 -c-> 5;  3 and 5 are dead ends; 4 is unreachable.
  AutomatonBuilder b("dead-ends");
  EventId a = b.add_event({"a"}), bb = b.add_event({"b"}), c = b.add_event({"c"});
  b.add_states(6);
  b.add_initial(0);
  b.set_marked(1);
  b.set_marked(4);
  b.add_transition(0, a, 1);
  b.add_transition(0, bb, 2);
  b.add_transition(1, bb, 3);
  b.add_transition(2, c, 5);
  b.add_transition(4, a, 4);
  Automaton g = std::move(b).build();
  Automaton m = minimize(g);
  // Classes {0}, {1}, {2}, {3, 5}: 2 has c, the dead ends have nothing.
  REQUIRE(m.num_states() == 4);
  CHECK(trim(g).num_states() == 2);
  // Breadth-first numbering: 0 -a-> 1, 0 -b-> 2, 1 -b-> 3, 2 -c-> 3.
  CHECK(m.successor(0, a) == 1);
  CHECK(m.successor(0, bb) == 2);
  CHECK(m.successor(1, bb) == 3);
  CHECK(m.successor(2, c) == 3);
  CHECK(m.transitions_from(3).empty());
  CHECK(m.num_transitions() == 4);
  CHECK(m.num_marked() == 1);
  CHECK(m.is_marked(1));
  CHECK(languages_equal(g, m).holds);
}

TEST_CASE("minimize: a two-state dead end differs from a one-state dead end") {
  // 0 -a-> 1 -a-> 2, all unmarked: nothing merges because the closed futures differ.
  AutomatonBuilder b;
  EventId a = b.add_event({"a"});
  b.add_states(3);
  b.add_initial(0);
  b.add_transition(0, a, 1);
  b.add_transition(1, a, 2);
  CHECK(minimize(std::move(b).build()).num_states() == 3);
}

TEST_CASE("minimize: rejects nondeterministic input, empty without initial state") {
  AutomatonBuilder b;
  EventId a = b.add_event({"a"});
  b.add_states(2);
  b.add_initial(0);
  b.add_transition(0, a, 0);
  b.add_transition(0, a, 1);
  CHECK_THROWS_AS(minimize(std::move(b).build()), ModelError);

  AutomatonBuilder e;
  e.add_event({"a"});
  e.add_states(3);
  e.set_marked(1);
  Automaton m = minimize(std::move(e).build());
  CHECK(m.num_states() == 0);
  CHECK(m.initial_state() == kNoState);
  CHECK(m.alphabet().size() == 1);
}

TEST_CASE("minimize: agrees with naive Myhill-Nerode classes on random DFAs") {
  std::mt19937_64 rng(20240611);
  int nontrivial = 0;
  for (int round = 0; round < 600; ++round) {
    test::RandomAutomatonOptions o;
    o.states = 1 + static_cast<StateId>(test::random_below(rng, 8));
    o.events = 1 + static_cast<EventId>(test::random_below(rng, 3));
    o.density = 0.3 + 0.1 * static_cast<double>(test::random_below(rng, 7));
    o.marked_probability = 0.1 * static_cast<double>(test::random_below(rng, 6));
    Automaton a = test::random_automaton(rng, o);
    Automaton m = minimize(a);
    INFO("round " << round);
    REQUIRE(m.num_states() == nerode_classes(a));
    CHECK(m.is_deterministic());
    CHECK(languages_equal(a, m).holds);
    const test::BoundedLanguage la = test::bounded_language(a, 5), lm = test::bounded_language(m, 5);
    CHECK(la.closed == lm.closed);
    CHECK(la.marked == lm.marked);
    require_identical(minimize(m), m);
    require_identical(minimize(scrambled_copy(a, rng, 2)), m);
    if (m.num_states() < accessible(a).num_states()) ++nontrivial;
  }
  // The instances must exercise merging, not only reachable-part extraction.
  CHECK(nontrivial > 40);
}
