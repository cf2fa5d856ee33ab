// supcon_observed against independent evidence: a case derived by hand from the
// definitions; supcon when every event is observable; on random small instances, the
// normal supervisor against the language formula K̄ - P^-1 P(L(G) - K̄) Σ* iterated with
// supcon (Brandt, Garg, Kumar, Lin, Marcus & Wonham 1990), and both supervisors against
// the checks of controllability, normality and observability and against relative
// observability decided on enumerated strings and on projected languages; the relative
// one contains every controllable, C-observable sublanguage met (supremality).

#include <catch2/catch.hpp>

#include <algorithm>
#include <random>
#include <tuple>

#include "des/brute_force_observation.h"
#include "des/build_automaton.h"
#include "des/checks/controllability.h"
#include "des/checks/language.h"
#include "des/checks/nonblocking.h"
#include "des/checks/normality.h"
#include "des/checks/observability.h"
#include "des/operations/projection.h"
#include "des/operations/synchronous_product.h"
#include "des/operations/trim.h"
#include "des/random_automata.h"
#include "des/support/error.h"
#include "des/synthesis/observation_synthesis.h"
#include "des/synthesis/supcon.h"

using namespace des;
using des::test::attributes;
using des::test::build;

namespace {

ObservationSynthesisResult observed(const Automaton& g, const Automaton& e, const Alphabet& alphabet,
                                    Observation observation, bool closed = false) {
  ObservationSynthesisOptions options;
  options.observation = observation;
  options.alphabet = &alphabet;
  options.prefix_closed = closed;
  return supcon_observed({&g}, {&e}, options);
}

std::vector<std::string> observable_names(const Alphabet& alphabet) {
  std::vector<std::string> names;
  for (const Event& e : alphabet)
    if (e.observable) names.push_back(e.name);
  return names;
}

/// The strings of L(G) that leave K̄, and all their continuations in G, marked: plant x
/// k with k completed by a state that follows the plant alone.
Automaton leaving(const Automaton& g, const Automaton& k) {
  AutomatonBuilder b("leaving", g.alphabet());
  std::vector<std::pair<StateId, StateId>> pairs{{g.initial_state(), k.initial_state()}};
  const StateId out = kNoState;
  b.add_states(1);
  b.add_initial(0);
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    const auto [x, y] = pairs[i];
    b.set_marked(static_cast<StateId>(i), y == out);
    for (const Transition& t : g.transitions_from(x)) {
      const EventId in_k = k.alphabet().find(g.alphabet()[t.event].name);
      const StateId y1 = y == out ? out : in_k == Alphabet::kNoEvent ? y : k.successor(y, in_k);
      const auto at = std::find(pairs.begin(), pairs.end(), std::make_pair(t.target, y1));
      StateId target = static_cast<StateId>(at - pairs.begin());
      if (at == pairs.end()) {
        pairs.emplace_back(t.target, y1);
        b.add_states(1);
      }
      b.add_transition(static_cast<StateId>(i), t.event, target);
    }
  }
  return std::move(b).build();
}

/// The supremal controllable, nonblocking, prefix-normal sublanguage by the formula:
/// K <- supcon(K), then K <- K ∩ (K̄ - P^-1 P(L(G) - K̄) Σ*), until K stays the same.
Automaton formula_normal(const Automaton& g, const Automaton& e, const Alphabet& alphabet, bool closed) {
  SupconOptions options;
  options.alphabet = &alphabet;
  options.prefix_closed = closed;
  Automaton k = supcon(g, e, options);
  for (int round = 0; round < 100; ++round) {
    if (k.num_states() == 0) return k;
    // A string is kept when no prefix of it looks like a string that leaves K̄: its
    // projection never meets a marked state of P(leaving).
    const Automaton seen = project(leaving(g, k), observable_names(alphabet));
    std::vector<std::uint8_t> clean(seen.num_states());
    for (StateId s = 0; s < seen.num_states(); ++s) clean[s] = !seen.is_marked(s);
    Automaton keep = restrict_to(seen, clean);
    AutomatonBuilder all_marked("keep", keep.alphabet());
    all_marked.add_states(keep.num_states());
    for (StateId s : keep.initial_states()) all_marked.add_initial(s);
    for (StateId s = 0; s < keep.num_states(); ++s) {
      all_marked.set_marked(s);
      for (const Transition& t : keep.transitions_from(s)) all_marked.add_transition(s, t.event, t.target);
    }
    const Automaton cut = synchronous_product(k, std::move(all_marked).build());
    const Automaton normal = closed ? accessible(cut) : trim(cut);
    Automaton next = supcon(g, normal, options);
    if (languages_equal(next, k).holds) return k;
    k = std::move(next);
  }
  FAIL("the formula did not reach its fixpoint in 100 rounds");
  return k;
}

/// Relative observability of K (automaton k) for the ambient C̄ (automaton ambient) by
/// languages: on the runs of plant x ambient x k (k completed by `out`), the strings that
/// would take part in a violation as s and as s' are the marked strings of two copies,
/// and a violation exists iff their projections meet.
bool c_observable_exact(const Automaton& g, const Automaton& ambient, const Automaton& k,
                        const Alphabet& alphabet, bool marking) {
  struct Triple {
    StateId g, c, k;  // k == kNoState: out of K̄
    bool operator==(const Triple& o) const { return g == o.g && c == o.c && k == o.k; }
  };
  const auto find = [](const Automaton& a, const Event& e) { return a.alphabet().find(e.name); };
  std::vector<Triple> states{{g.initial_state(), ambient.initial_state(), k.initial_state()}};
  std::vector<std::tuple<StateId, EventId, StateId>> edges;
  for (std::size_t i = 0; i < states.size(); ++i)
    for (EventId a = 0; a < alphabet.size(); ++a) {
      const Triple t = states[i];
      const EventId in_g = find(g, alphabet[a]), in_c = find(ambient, alphabet[a]), in_k = find(k, alphabet[a]);
      if (in_g == Alphabet::kNoEvent || in_c == Alphabet::kNoEvent) continue;
      const StateId g1 = g.successor(t.g, in_g), c1 = ambient.successor(t.c, in_c);
      if (g1 == kNoState || c1 == kNoState) continue;
      const StateId k1 = t.k == kNoState || in_k == Alphabet::kNoEvent ? kNoState : k.successor(t.k, in_k);
      const Triple next{g1, c1, k1};
      const auto at = std::find(states.begin(), states.end(), next);
      edges.emplace_back(static_cast<StateId>(i), a, static_cast<StateId>(at - states.begin()));
      if (at == states.end()) states.push_back(next);
    }
  const std::vector<std::string> seen = observable_names(alphabet);
  const auto copy = [&](const auto& marked) {
    AutomatonBuilder b("copy", alphabet);
    b.add_states(static_cast<StateId>(states.size()));
    b.add_initial(0);
    for (StateId i = 0; i < states.size(); ++i) b.set_marked(i, marked(states[i]));
    for (const auto& [from, a, to] : edges) b.add_transition(from, a, to);
    return project(std::move(b).build(), seen);
  };
  const auto meet = [&](const auto& first, const auto& second) {
    return trim(synchronous_product(copy(first), copy(second))).num_states() > 0;
  };
  const auto in_k = [&](const Triple& t) { return t.k != kNoState && k.is_marked(t.k); };
  if (marking && meet(in_k, [&](const Triple& t) { return g.is_marked(t.g) && !in_k(t); })) return false;
  for (EventId a = 0; a < alphabet.size(); ++a) {
    const EventId in_g = find(g, alphabet[a]), in_k_event = find(k, alphabet[a]);
    if (in_g == Alphabet::kNoEvent) continue;
    const auto k_does = [&](const Triple& t) {
      return t.k != kNoState && in_k_event != Alphabet::kNoEvent && k.successor(t.k, in_k_event) != kNoState;
    };
    if (meet(k_does, [&](const Triple& t) { return g.successor(t.g, in_g) != kNoState && !k_does(t); }))
      return false;
  }
  return true;
}

}  // namespace

TEST_CASE("observation synthesis: an unobservable controllable event the spec refuses") {
  // G: 0 -a-> 1, 0 -u-> 2 -a-> 3, all marked; u controllable and unobservable, a
  // observable and controllable. E allows a and refuses u (u is in its alphabet: after
  // a, where G cannot do it).
  // Normal: u in L(G) \ K̄ looks like the empty string, so no nonempty K̄ is normal
  // (normality never lets a supervisor disable an unobservable event): K = ∅.
  // Relative: C = {ε, a}; the only string of C̄ that looks like ε is ε itself, so
  // K = {ε, a} is C-observable and controllable (u can be disabled).
  const Automaton g = build("G", 4, {{0, "a", 1}, {0, "u", 2}, {2, "a", 3}}, {0, 1, 2, 3});
  const Automaton e = build("E", 2, {{0, "a", 1}, {0, "u", 0}}, {0, 1});
  const Automaton e_refuses_u = build("E", 2, {{0, "a", 1}, {1, "u", 1}}, {0, 1});
  const Alphabet a = attributes({"a", "u"}, {"a"}, {"a", "u"});
  CHECK(observed(g, e_refuses_u, a, Observation::normal).supervisor.num_states() == 0);
  const Automaton relative = observed(g, e_refuses_u, a, Observation::relative).supervisor;
  const Automaton expected = build("K", 2, {{0, "a", 1}}, {0, 1});
  CHECK(languages_equal(relative, expected).holds);
  // With u allowed nothing needs hiding: both give the whole plant.
  CHECK(languages_equal(observed(g, e, a, Observation::normal).supervisor, g).holds);
  CHECK(languages_equal(observed(g, e, a, Observation::relative).supervisor, g).holds);
}

TEST_CASE("observation synthesis: a look-alike outside C̄ matters to normality only") {
  // G: 0 -b-> 1 -a-> 2, 1 -u-> 3 -a-> 4, 0 -d-> 5, all marked; u controllable and
  // unobservable, the others observable and controllable. E: b a or d, all marked, so
  // it refuses u (which it has after b a, where G cannot do it). L(G) = {ε, b, ba, bu, bua, d}, C = K0 = {ε, b, ba, d}.
  // Normal: bu and bua leave K̄ and look like b and ba, which go: K = {ε, d}.
  // Relative: the only string of C̄ that looks like b is b itself (bu ∉ C̄), so K0 is
  // C-observable, and controllable since u can be disabled: K = K0.
  const Automaton g = build("G", 6, {{0, "b", 1}, {1, "a", 2}, {1, "u", 3}, {3, "a", 4}, {0, "d", 5}},
                            {0, 1, 2, 3, 4, 5});
  const Automaton e = build("E", 4, {{0, "b", 1}, {1, "a", 2}, {2, "u", 2}, {0, "d", 3}}, {0, 1, 2, 3});
  const Alphabet a = attributes({"a", "b", "d", "u"}, {"a", "b", "d"}, {"a", "b", "d", "u"});
  CHECK(languages_equal(observed(g, e, a, Observation::normal).supervisor,
                        build("K", 2, {{0, "d", 1}}, {0, 1}))
            .holds);
  CHECK(languages_equal(observed(g, e, a, Observation::relative).supervisor,
                        build("K0", 4, {{0, "b", 1}, {1, "a", 2}, {0, "d", 3}}, {0, 1, 2, 3}))
            .holds);
}

TEST_CASE("observation synthesis: with every event observable it is supcon") {
  std::mt19937_64 rng(11);
  for (int trial = 0; trial < 300; ++trial) {
    test::RandomAutomatonOptions o;
    o.states = 5;
    o.event_names = {"a", "b", "c"};
    o.controllable_probability = 0.5;
    Automaton g = test::random_automaton(rng, o);
    o.states = 3;
    Automaton e = test::random_automaton(rng, o);
    Alphabet alphabet = g.alphabet();
    for (EventId x = 0; x < alphabet.size(); ++x) alphabet[x].observable = true;
    const bool closed = trial % 2 == 1;
    SupconOptions options;
    options.alphabet = &alphabet;
    options.prefix_closed = closed;
    const Automaton reference = supcon(g, e, options);
    INFO("trial " << trial);
    for (Observation observation : {Observation::normal, Observation::relative})
      CHECK(languages_equal(observed(g, e, alphabet, observation, closed).supervisor, reference).holds);
  }
}

TEST_CASE("observation synthesis: random instances against the formula and the definitions") {
  std::mt19937_64 rng(2015);
  int nonempty_normal = 0, strictly_larger = 0, normal_not_c_observable = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    test::RandomAutomatonOptions o;
    o.states = 5;
    o.event_names = {"a", "b", "c", "d"};
    o.density = 0.45;
    o.marked_probability = 0.4;
    Automaton g = test::random_automaton(rng, o);
    o.states = 3;
    o.density = 0.6;
    o.marked_probability = 0.6;
    Automaton e = test::random_automaton(rng, o);
    Alphabet alphabet = g.alphabet();
    for (EventId x = 0; x < alphabet.size(); ++x) {
      alphabet[x].control = test::random_chance(rng, 0.6) ? Control::controllable : Control::uncontrollable;
      alphabet[x].observable = test::random_chance(rng, 0.6);
    }
    for (Automaton* m : {&g, &e})
      for (EventId x = 0; x < m->alphabet().size(); ++x)
        m->alphabet()[x] = alphabet[alphabet.find(m->alphabet()[x].name)];
    const bool closed = trial % 4 == 3;
    INFO("trial " << trial << (closed ? " (closed)" : ""));

    const Automaton normal = observed(g, e, alphabet, Observation::normal, closed).supervisor;
    const Automaton relative = observed(g, e, alphabet, Observation::relative, closed).supervisor;
    CHECK(languages_equal(normal, formula_normal(g, e, alphabet, closed)).holds);
    if (normal.num_states() > 0) ++nonempty_normal;

    ObservationOptions observation;
    observation.alphabet = &alphabet;
    ControllabilityOptions control;
    control.alphabet = &alphabet;
    const Automaton spec_product = synchronous_product(g, e);
    const Automaton ambient = closed ? accessible(spec_product) : trim(spec_product);
    for (const Automaton* k : {&normal, &relative}) {
      if (k->num_states() == 0) continue;
      CHECK(is_controllable({&g}, *k, control).holds);
      // Prefix-normality gives the closed condition of observability only; relative
      // observability gives both (or the closed one alone in the closed variant).
      ObservationOptions which = observation;
      which.closed_only = closed || k == &normal;
      CHECK(is_observable({&g}, *k, which).holds);
      CHECK(closed_language_included(*k, spec_product).holds);
      CHECK(marked_language_included(*k, spec_product).holds);
      if (!closed) CHECK(is_nonblocking(*k).holds);
    }
    if (normal.num_states() > 0) CHECK(is_normal({&g}, normal, observation).holds);
    std::set<std::string> observable;
    for (const Event& x : alphabet)
      if (x.observable) observable.insert(x.name);
    const auto c_observable = [&](const Automaton& k) {
      return c_observable_exact(g, ambient, k, alphabet, !closed);
    };
    if (relative.num_states() > 0) {
      const test::ObservationInstance instance{&g, &relative, {"a", "b", "c", "d"}, observable, {}};
      CHECK_FALSE(test::relative_observability_violation(instance, ambient, 6, !closed));
      CHECK(c_observable(relative));
    }
    // Supremality: the normal K is controllable, nonblocking and in C, and meets the
    // event condition of relative observability; when it meets the marking condition
    // too (or in the closed variant, which has none), the relative K contains it.
    if (normal.num_states() > 0 && c_observable(normal)) {
      CHECK(closed_language_included(normal, relative).holds);
      CHECK(marked_language_included(normal, relative).holds);
      if (!languages_equal(normal, relative).holds) ++strictly_larger;
    } else if (normal.num_states() > 0) {
      ++normal_not_c_observable;
    }
  }
  // The instances exercise every outcome.
  CHECK(nonempty_normal > 300);
  CHECK(strictly_larger > 10);
  CHECK(normal_not_c_observable > 5);
}

TEST_CASE("observation synthesis: refusals") {
  const Automaton g = build("G", 2, {{0, "a", 1}, {0, "a", 0}}, {1});
  const Automaton e = build("E", 1, {}, {0});
  const Alphabet a = attributes({"a"}, {"a"}, {"a"});
  CHECK_THROWS_AS(observed(g, e, a, Observation::normal), ModelError);
  const Automaton line = build("G", 4, {{0, "a", 1}, {1, "a", 2}, {2, "a", 3}}, {3});
  ObservationSynthesisOptions options;
  options.alphabet = &a;
  options.max_states = 2;
  CHECK_THROWS_AS(supcon_observed({&line}, {}, options), ResourceLimit);
}
