#include <catch2/catch.hpp>

#include <algorithm>
#include <random>

#include "des/checks/language.h"
#include "des/operations/determinize.h"
#include "des/support/error.h"
#include "random_automata.h"

using namespace des;
using test::Word;

namespace {

/// Builds a DFA from (source, event name, target) triples; events are added in the
/// order given by `alphabet`.
Automaton dfa(const std::string& name, const std::vector<std::string>& alphabet, StateId states,
              const std::vector<std::tuple<StateId, std::string, StateId>>& edges,
              const std::vector<StateId>& marked, bool initial = true) {
  AutomatonBuilder b(name);
  for (const std::string& e : alphabet) b.add_event({e});
  b.add_states(states);
  if (initial && states > 0) b.add_initial(0);
  for (StateId s : marked) b.set_marked(s);
  for (const auto& [from, event, to] : edges) b.add_transition(from, b.alphabet().find(event), to);
  return std::move(b).build();
}

enum class Kind { closed, marked, equal };

Verdict run(Kind kind, const Automaton& a, const Automaton& b) {
  switch (kind) {
    case Kind::closed: return closed_language_included(a, b);
    case Kind::marked: return marked_language_included(a, b);
    case Kind::equal: return languages_equal(a, b);
  }
  return {};
}

/// Whether `w` witnesses the failure of the property, by direct simulation.
bool witnesses(Kind kind, const Automaton& a, const Automaton& b, const Word& w) {
  const bool ca = test::in_closed(a, w), cb = test::in_closed(b, w);
  const bool ma = test::in_marked(a, w), mb = test::in_marked(b, w);
  switch (kind) {
    case Kind::closed: return ca && !cb;
    case Kind::marked: return ma && !mb;
    case Kind::equal: return ca != cb || ma != mb;
  }
  return false;
}

/// Length of the shortest witness among all strings of length <= bound (enumerated from
/// both languages), or bound + 1 when there is none.
std::size_t shortest_witness(Kind kind, const test::BoundedLanguage& la,
                             const test::BoundedLanguage& lb, std::size_t bound) {
  std::size_t best = bound + 1;
  auto consider = [&](const std::set<Word>& in, const std::set<Word>& out) {
    for (const Word& w : in)
      if (!out.count(w)) best = std::min(best, w.size());
  };
  consider(kind == Kind::marked ? la.marked : la.closed, kind == Kind::marked ? lb.marked : lb.closed);
  if (kind == Kind::equal) {
    consider(lb.closed, la.closed);
    consider(la.marked, lb.marked);
    consider(lb.marked, la.marked);
  }
  return best;
}

/// A copy of `a` over its alphabet in reverse id order (same names), with extra
/// transitions on undefined (state, event) pairs and extra marked states: its closed and
/// marked languages contain a's, and it stays deterministic when a is.
Automaton enlarge(const Automaton& a, std::mt19937_64& rng) {
  AutomatonBuilder b("larger");
  const EventId k = static_cast<EventId>(a.alphabet().size());
  for (EventId e = k; e-- > 0;) b.add_event(a.alphabet()[e]);
  b.add_states(a.num_states());
  for (StateId s : a.initial_states()) b.add_initial(s);
  for (StateId s = 0; s < a.num_states(); ++s) {
    b.set_marked(s, a.is_marked(s) || test::random_chance(rng, 0.2));
    for (const Transition& t : a.transitions_from(s))
      b.add_transition(s, k - 1 - t.event, t.target);
    for (EventId e = 0; e < k; ++e)
      if (a.successor(s, e) == kNoState && test::random_chance(rng, 0.3))
        b.add_transition(s, k - 1 - e,
                         static_cast<StateId>(test::random_below(rng, a.num_states())));
  }
  return std::move(b).build();
}

struct Tally {
  int holds = 0, fails = 0;
};

/// Compares one library answer with brute force. `exact` means every string that could be
/// a shortest witness has length <= bound, so the enumeration decides the property.
void compare(Kind kind, const Automaton& a, const Automaton& b, const test::BoundedLanguage& la,
             const test::BoundedLanguage& lb, std::size_t bound, bool exact, Tally& tally) {
  const Verdict r = run(kind, a, b);
  const std::size_t shortest = shortest_witness(kind, la, lb, bound);
  INFO("kind " << static_cast<int>(kind) << ", bound " << bound);
  if (r.holds) {
    ++tally.holds;
    CHECK(shortest == bound + 1);
    CHECK(r.witness.empty());
    CHECK(r.explanation.empty());
    return;
  }
  ++tally.fails;
  CHECK(witnesses(kind, a, b, r.witness));
  CHECK_FALSE(r.explanation.empty());
  if (shortest <= bound)
    CHECK(r.witness.size() == shortest);
  else
    CHECK_FALSE(exact);
}

}  // namespace

TEST_CASE("language: hand example with shortest counterexamples") {
  // A: 0 -a-> 1 -b-> 2(marked).  B (events listed c, b, a): 0 -a-> 1(marked), 1 -b-> 2(marked),
  // 1 -c-> 3.
  Automaton a = dfa("A", {"a", "b"}, 3, {{0, "a", 1}, {1, "b", 2}}, {2});
  Automaton b = dfa("B", {"c", "b", "a"}, 4, {{0, "a", 1}, {1, "b", 2}, {1, "c", 3}}, {1, 2});
  CHECK(closed_language_included(a, b).holds);
  CHECK(marked_language_included(a, b).holds);

  Verdict r = closed_language_included(b, a);
  CHECK_FALSE(r.holds);
  CHECK(r.witness == Word{"a", "c"});
  CHECK(r.explanation.find("closed language of 'B'") != std::string::npos);
  CHECK(r.explanation.find("'c' is not in its alphabet") != std::string::npos);

  r = marked_language_included(b, a);
  CHECK_FALSE(r.holds);
  CHECK(r.witness == Word{"a"});

  r = languages_equal(a, b);
  CHECK_FALSE(r.holds);
  CHECK(r.witness == Word{"a"});
  CHECK(r.explanation.find("marked language of 'B'") != std::string::npos);
  CHECK(languages_equal(a, a).holds);
}

TEST_CASE("language: automata without initial state have empty languages") {
  Automaton none = dfa("E", {"a"}, 2, {{0, "a", 1}}, {0}, false);
  Automaton unmarked_start = dfa("U", {"a"}, 2, {{0, "a", 1}}, {1});
  CHECK(closed_language_included(none, unmarked_start).holds);
  CHECK(marked_language_included(none, unmarked_start).holds);
  CHECK(languages_equal(none, none).holds);

  Verdict r = closed_language_included(unmarked_start, none);
  CHECK_FALSE(r.holds);
  CHECK(r.witness.empty());
  r = marked_language_included(unmarked_start, none);
  CHECK_FALSE(r.holds);
  CHECK(r.witness == Word{"a"});
  CHECK(r.explanation.find("not even in its closed language") != std::string::npos);
  r = languages_equal(none, unmarked_start);
  CHECK_FALSE(r.holds);
  CHECK(r.witness.empty());
  CHECK(r.explanation.find("closed language of 'U'") != std::string::npos);
}

TEST_CASE("language: nondeterministic inputs are compared by their languages") {
  // N: 0 -a-> {1, 2}, 1 -b-> 3(marked), 2 -c-> 3; D is its determinization by hand.
  AutomatonBuilder nb("N");
  EventId a = nb.add_event({"a"}), b = nb.add_event({"b"}), c = nb.add_event({"c"});
  nb.add_states(4);
  nb.add_initial(0);
  nb.set_marked(3);
  nb.add_transition(0, a, 1);
  nb.add_transition(0, a, 2);
  nb.add_transition(1, b, 3);
  nb.add_transition(2, c, 3);
  Automaton n = std::move(nb).build();
  Automaton d = dfa("D", {"a", "b", "c"}, 3, {{0, "a", 1}, {1, "b", 2}, {1, "c", 2}}, {2});
  CHECK(languages_equal(n, d).holds);
  Automaton d2 = dfa("D2", {"a", "b", "c"}, 3, {{0, "a", 1}, {1, "b", 2}}, {2});
  Verdict r = languages_equal(n, d2);
  CHECK_FALSE(r.holds);
  CHECK(r.witness == Word{"a", "c"});
  CHECK(closed_language_included(d2, n).holds);

  LanguageOptions tight;
  tight.max_states = 2;
  CHECK_THROWS_AS(languages_equal(n, d, tight), ResourceLimit);
}

TEST_CASE("language: small random DFA pairs against exhaustive enumeration") {
  std::mt19937_64 rng(99);
  const std::vector<std::string> pool{"x", "y", "z"};
  Tally tally;
  for (int round = 0; round < 500; ++round) {
    test::RandomAutomatonOptions o;
    o.states = 1 + static_cast<StateId>(test::random_below(rng, 3));
    o.density = 0.4 + 0.1 * static_cast<double>(test::random_below(rng, 5));
    o.event_names = {pool[test::random_below(rng, 2)], pool[1 + test::random_below(rng, 2)]};
    Automaton a = test::random_automaton(rng, o);
    Automaton b;
    if (round % 2 == 0) {
      b = enlarge(a, rng);
    } else {
      o.states = 1 + static_cast<StateId>(test::random_below(rng, 3));
      std::shuffle(o.event_names.begin(), o.event_names.end(), rng);
      b = test::random_automaton(rng, o);
    }
    // A shortest witness walks through distinct product pairs before its last event:
    // at most na * nb pairs of states for closed languages and equality, na * (nb + 1)
    // for marked inclusion, where b may have lost the string already.
    const std::size_t na = a.num_states(), nb = b.num_states();
    const std::size_t bound = na * nb + std::max(na, nb) - 1;
    const test::BoundedLanguage la = test::bounded_language(a, bound);
    const test::BoundedLanguage lb = test::bounded_language(b, bound);
    INFO("round " << round);
    for (Kind kind : {Kind::closed, Kind::marked, Kind::equal}) {
      compare(kind, a, b, la, lb, bound, true, tally);
      compare(kind, b, a, lb, la, bound, true, tally);
    }
  }
  CHECK(tally.holds > 300);
  CHECK(tally.fails > 300);
}

TEST_CASE("language: random nondeterministic pairs against bounded enumeration") {
  std::mt19937_64 rng(4242);
  Tally tally;
  const std::size_t bound = 6;
  for (int round = 0; round < 300; ++round) {
    test::RandomAutomatonOptions o;
    o.deterministic = false;
    o.states = 1 + static_cast<StateId>(test::random_below(rng, 4));
    o.initial_states = 1 + static_cast<StateId>(test::random_below(rng, 2));
    o.events = 2;
    o.density = 0.3 + 0.1 * static_cast<double>(test::random_below(rng, 5));
    Automaton a = test::random_automaton(rng, o);
    Automaton b = round % 3 == 0 ? determinize(a) : test::random_automaton(rng, o);
    const test::BoundedLanguage la = test::bounded_language(a, bound);
    const test::BoundedLanguage lb = test::bounded_language(b, bound);
    INFO("round " << round);
    for (Kind kind : {Kind::closed, Kind::marked, Kind::equal}) {
      compare(kind, a, b, la, lb, bound, false, tally);
      compare(kind, b, a, lb, la, bound, false, tally);
    }
  }
  CHECK(tally.holds > 200);
  CHECK(tally.fails > 200);
}
