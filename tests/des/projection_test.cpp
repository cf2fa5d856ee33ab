#include <catch2/catch.hpp>

#include <random>

#include "des/operations/determinize.h"
#include "des/operations/minimize.h"
#include "des/operations/projection.h"
#include "des/support/error.h"
#include "random_automata.h"

using namespace des;

namespace {

std::vector<std::string> event_names(const Automaton& a) {
  std::vector<std::string> names;
  for (const Event& e : a.alphabet()) names.push_back(e.name);
  return names;
}

/// Strings of length <= bound of `a` with the `silent` events erased: a lower bound of the
/// projected languages found by a route that does not use subsets at all.
void erase_and_collect(const Automaton& a, StateId s, std::size_t depth, test::Word& projected,
                       const std::set<std::string>& silent, std::size_t max_projected,
                       test::BoundedLanguage& out) {
  out.closed.insert(projected);
  if (a.is_marked(s)) out.marked.insert(projected);
  if (depth == 0) return;
  for (const Transition& t : a.transitions_from(s)) {
    const std::string& name = a.alphabet()[t.event].name;
    const bool erased = silent.count(name) != 0;
    if (!erased && projected.size() == max_projected) continue;
    if (!erased) projected.push_back(name);
    erase_and_collect(a, t.target, depth - 1, projected, silent, max_projected, out);
    if (!erased) projected.pop_back();
  }
}

}  // namespace

TEST_CASE("project: hand example with silent loops and a marked state behind them") {
  // Keep {a, b}; u and c are erased.
  // 0 -a-> 1, 0 -u-> 2, 2 -a-> 3, 3 -b-> 4(marked), 1 -c-> 0.
  AutomatonBuilder b("G");
  EventId a = b.add_event({"a", Control::controllable, true});
  EventId u = b.add_event({"u", Control::uncontrollable, false});
  EventId bb = b.add_event({"b", Control::uncontrollable, true});
  EventId c = b.add_event({"c", Control::controllable, false});
  for (int s = 0; s < 5; ++s) b.add_state("s" + std::to_string(s));
  b.add_initial(0);
  b.set_marked(4);
  b.add_transition(0, a, 1);
  b.add_transition(0, u, 2);
  b.add_transition(2, a, 3);
  b.add_transition(3, bb, 4);
  b.add_transition(1, c, 0);
  Automaton g = std::move(b).build();

  // By hand: {0,2} -a-> closure{1,3} = {0,1,2,3}; that set loops on a and goes to {4} on b.
  Automaton p = project(g, {"b", "a"});
  REQUIRE(p.num_states() == 3);
  REQUIRE(p.alphabet().size() == 2);
  CHECK(p.alphabet()[0].name == "a");
  CHECK(p.alphabet()[0].control == Control::controllable);
  CHECK(p.alphabet()[1].name == "b");
  CHECK(p.alphabet()[1].control == Control::uncontrollable);
  CHECK(p.is_deterministic());
  REQUIRE(p.initial_state() == 0);
  CHECK(p.state_names() == std::vector<std::string>{"{s0,s2}", "{s0,s1,s2,s3}", "{s4}"});
  CHECK(p.successor(0, 0) == 1);
  CHECK(p.successor(0, 1) == kNoState);
  CHECK(p.successor(1, 0) == 1);
  CHECK(p.successor(1, 1) == 2);
  CHECK(p.transitions_from(2).empty());
  CHECK(p.marked() == std::vector<std::uint8_t>{0, 0, 1});

  // Erasing everything leaves the empty string, marked because state 4 is reachable.
  Automaton none = project(g, {});
  CHECK(none.num_states() == 1);
  CHECK(none.num_transitions() == 0);
  CHECK(none.is_marked(0));

  CHECK_THROWS_AS(project(g, {"a", "z"}), ModelError);
}

TEST_CASE("project: subset blow-up of 'a at position n from the end'") {
  // 0 loops on a, b and guesses silently (u) that the current a is n-th from the end.
  const StateId n = 8;
  AutomatonBuilder b("nth");
  EventId a = b.add_event({"a"}), bb = b.add_event({"b"}), u = b.add_event({"u"});
  b.add_states(n + 2);
  b.add_initial(0);
  b.add_transition(0, a, 0);
  b.add_transition(0, bb, 0);
  b.add_transition(0, u, 1);
  b.add_transition(1, a, 2);
  for (StateId s = 2; s <= n; ++s) {
    b.add_transition(s, a, s + 1);
    b.add_transition(s, bb, s + 1);
  }
  b.set_marked(n + 1);
  Automaton g = std::move(b).build();
  CHECK(g.is_deterministic());
  // The minimal DFA of Sigma* a Sigma^(n-1) has 2^n states (one per window of n letters).
  Automaton p = project(g, {"a", "b"});
  CHECK(minimize(p).num_states() == (1u << n));
  CHECK(p.num_states() == (1u << n));
  CHECK_THROWS_AS(project(g, {"a", "b"}, 100), ResourceLimit);
  CHECK_NOTHROW(project(g, {"a", "b"}, p.num_states()));
  CHECK_THROWS_AS(project(g, {"a", "b"}, p.num_states() - 1), ResourceLimit);
}

TEST_CASE("determinize: small NFA by hand, named subsets") {
  // 0 -a-> {0, 1}, 1 -b-> 2(marked), initial {0}: subsets {0}, {0,1}, {2}.
  AutomatonBuilder b("N");
  EventId a = b.add_event({"a"}), bb = b.add_event({"b"});
  b.add_state("x");
  b.add_state("y");
  b.add_state("z");
  b.add_initial(0);
  b.set_marked(2);
  b.add_transition(0, a, 0);
  b.add_transition(0, a, 1);
  b.add_transition(1, bb, 2);
  Automaton d = determinize(std::move(b).build());
  REQUIRE(d.num_states() == 3);
  CHECK(d.state_names() == std::vector<std::string>{"{x}", "{x,y}", "{z}"});
  CHECK(d.successor(0, a) == 1);
  CHECK(d.successor(1, a) == 1);
  CHECK(d.successor(1, bb) == 2);
  CHECK(d.num_transitions() == 3);
  CHECK(d.marked() == std::vector<std::uint8_t>{0, 0, 1});
}

TEST_CASE("determinize and project: brute-force languages on random automata") {
  std::mt19937_64 rng(77);
  const std::size_t bound = 6;
  for (int round = 0; round < 300; ++round) {
    test::RandomAutomatonOptions o;
    o.states = 1 + static_cast<StateId>(test::random_below(rng, 6));
    o.events = 1 + static_cast<EventId>(test::random_below(rng, 4));
    o.density = 0.2 + 0.1 * static_cast<double>(test::random_below(rng, 6));
    o.deterministic = round % 3 == 0;
    o.initial_states = 1 + static_cast<StateId>(test::random_below(rng, 2));
    o.named_states = round % 2 == 0;
    Automaton g = test::random_automaton(rng, o);
    INFO("round " << round);

    Automaton d = determinize(g);
    CHECK(d.is_deterministic());
    CHECK(d.alphabet().size() == g.alphabet().size());
    const test::BoundedLanguage lg = test::bounded_language(g, bound);
    const test::BoundedLanguage ld = test::bounded_language(d, bound);
    CHECK(lg.closed == ld.closed);
    CHECK(lg.marked == ld.marked);

    std::vector<std::string> keep;
    std::set<std::string> silent;
    for (const std::string& name : event_names(g)) {
      if (test::random_chance(rng, 0.5))
        keep.push_back(name);
      else
        silent.insert(name);
    }
    Automaton p = project(g, keep);
    CHECK(p.is_deterministic());
    REQUIRE(p.alphabet().size() == keep.size());
    for (const Event& e : p.alphabet()) {
      const Event& original = g.alphabet()[g.alphabet().find(e.name)];
      CHECK(e.control == original.control);
      CHECK(e.observable == original.observable);
    }
    const test::BoundedLanguage reference = test::bounded_language(g, bound, silent);
    const test::BoundedLanguage lp = test::bounded_language(p, bound);
    CHECK(reference.closed == lp.closed);
    CHECK(reference.marked == lp.marked);

    // Erasing events from explicit strings of g only finds projected strings.
    test::BoundedLanguage erased;
    test::Word scratch;
    for (StateId s : g.initial_states())
      erase_and_collect(g, s, 7, scratch, silent, bound, erased);
    for (const test::Word& w : erased.closed) CHECK(lp.closed.count(w) == 1);
    for (const test::Word& w : erased.marked) CHECK(lp.marked.count(w) == 1);
  }
}
