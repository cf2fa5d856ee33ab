// observer_control, the P-supervisor: a small case worked out by hand from the definition
// (Cassandras & Lafortune 2008, 3.7), and random small instances where the plant run
// under the observer controller is compared, string by string up to a length bound,
// with the supervised language K = L(G || S).

#include <catch2/catch.hpp>

#include <random>
#include <set>

#include "des/brute_force_observation.h"
#include "des/build_automaton.h"
#include "des/checks/controllability.h"
#include "des/checks/observability.h"
#include "des/random_automata.h"
#include "des/support/error.h"
#include "des/synthesis/observer_control.h"

using namespace des;
using des::test::attributes;
using des::test::build;

namespace {

// The disabled events of each observer state, by name, for ObservationInstance::allowed_by.
std::vector<std::set<std::string>> disabled_names(const ObserverControl& control) {
  std::vector<std::set<std::string>> names(control.disabled.size());
  for (std::size_t x = 0; x < names.size(); ++x)
    for (EventId e : control.disabled[x]) names[x].insert(control.events[e].name);
  return names;
}

std::vector<std::string> names_of(const ObserverControl& control, const std::vector<EventId>& ids) {
  std::vector<std::string> names;
  for (EventId e : ids) names.push_back(control.events[e].name);
  return names;
}

}  // namespace

TEST_CASE("observer control: u unobservable, L(G) the closure of {ub, bu}") {
  // Worked out from the definitions of observability and of the P-supervisor
  // (Cassandras & Lafortune 2008, 3.7), b observable, u not:
  // - K1 = closure{bu}, u controllable: the strings of K1 with projection e are {e}, so
  //   the initial estimate is {e} and u, which G allows there, is disabled; after b the
  //   estimate is {b, bu} and b u is in K1, so nothing is disabled. Observable: exact.
  // - K2 = closure{ub}, b controllable: the initial estimate is {e, u}; b is cut after e
  //   (b in L(G) \ K2) and enabled after u (ub in K2), so an observer cannot disable it:
  //   not disabled, ambiguous, and the P-supervisor lets the plant do b (and then the
  //   uncontrollable u): L(S_P / G) = L(G), more permissive than K2.
  const Automaton g = build("G", 5, {{0, "u", 1}, {1, "b", 3}, {0, "b", 2}, {2, "u", 4}}, {3, 4});
  const Automaton k1 = build("K1", 3, {{0, "b", 1}, {1, "u", 2}}, {2});
  const Automaton k2 = build("K2", 3, {{0, "u", 1}, {1, "b", 2}}, {2});
  const std::vector<std::string> events = {"u", "b"};

  const Alphabet a1 = attributes(events, {"b"}, {"u"});
  ObservationOptions options;
  options.alphabet = &a1;
  ObserverControl control = observer_control({&g}, k1, options);
  REQUIRE(control.observer.num_states() == 2);
  CHECK(control.observer.alphabet().size() == 1);  // b alone
  CHECK(control.observer.successor(0, 0) == 1);
  CHECK(control.observer.num_transitions() == 1);
  CHECK(names_of(control, control.disabled[0]) == std::vector<std::string>{"u"});
  CHECK(control.disabled[1].empty());
  CHECK_FALSE(control.observer.is_marked(0));
  CHECK(control.observer.is_marked(1));  // bu, marked by G and K1
  CHECK(control.exact());

  const Alphabet a2 = attributes(events, {"b"}, {"b"});
  options.alphabet = &a2;
  control = observer_control({&g}, k2, options);
  REQUIRE(control.observer.num_states() == 2);
  CHECK(control.disabled[0].empty());
  CHECK(control.disabled[1].empty());
  CHECK(names_of(control, control.ambiguous[0]) == std::vector<std::string>{"b"});
  CHECK_FALSE(control.exact());
  des::test::ObservationInstance instance{&g, &k2, events, {"b"}, {"b"}};
  const auto disabled = disabled_names(control);
  for (const des::test::Word& w : instance.plant_strings(2)) CHECK(instance.allowed_by(control.observer, disabled, w));
}

TEST_CASE("observer control: with everything observable it is S's control data") {
  // P is the identity: each estimate is one closed-loop state, never ambiguous.
  const Automaton g = build("G", 4, {{0, "a", 1}, {1, "b", 2}, {0, "b", 3}}, {2, 3});
  const Automaton k = build("K", 3, {{0, "a", 1}, {1, "b", 2}}, {2});
  const Alphabet a = attributes({"a", "b"}, {"a", "b"}, {"b"});
  ObservationOptions options;
  options.alphabet = &a;
  const ObserverControl control = observer_control({&g}, k, options);
  REQUIRE(control.observer.num_states() == 3);
  CHECK(names_of(control, control.disabled[0]) == std::vector<std::string>{"b"});
  CHECK(control.disabled[1].empty());
  CHECK(control.exact());
}

TEST_CASE("observer control: bounds and inputs") {
  const Automaton g = build("G", 4, {{0, "a", 1}, {1, "b", 2}, {0, "b", 3}}, {2, 3});
  const Automaton k = build("K", 3, {{0, "a", 1}, {1, "b", 2}}, {2});
  ObservationOptions options;
  options.max_states = 1;
  CHECK_THROWS_AS(observer_control({&g}, k, options), ResourceLimit);
  const Automaton foreign = build("S", 1, {{0, "z", 0}}, {0});
  CHECK_THROWS_AS(observer_control({&g}, foreign), ModelError);
  const Automaton empty = build("E", 1, {}, {}, {}, {});  // no initial state: K is empty
  const ObserverControl none = observer_control({&g}, empty);
  CHECK(none.observer.num_states() == 0);
  CHECK(none.exact());
}

TEST_CASE("observer control: the plant under the P-supervisor on random small instances") {
  // For every instance: K is inside L(S_P / G) (S_P enables whatever some look-alike of K
  // enables), the estimates are ambiguous exactly when K is not observable (the closed
  // condition: is_observable with closed_only, and any violation the bounded reference
  // finds), every string of Lm(G || S) ends in a marked observer state, and when K is
  // controllable and observable L(S_P / G) = K (Lin & Wonham 1988), compared on all
  // plant strings up to kLength events.
  constexpr std::size_t kLength = 6;
  const std::vector<std::string> events = {"a", "b", "c"};
  std::mt19937_64 rng(21122026);
  int exact = 0, inexact = 0, equal = 0;
  for (int round = 0; round < 300; ++round) {
    const des::test::RandomObservation random = des::test::random_observation(rng, events, 0.6);
    const Automaton& g = random.g;
    const Automaton& s = random.s;
    const des::test::ObservationInstance instance = random.instance();
    const Alphabet a = attributes(events, instance.observable, instance.controllable);
    INFO("round " << round);
    ObservationOptions options;
    options.alphabet = &a;
    const ObserverControl control = observer_control({&g}, s, options);
    options.closed_only = true;
    const bool observable = is_observable({&g}, s, options).holds;
    CHECK(control.exact() == observable);
    if (instance.observability_violation(kLength)) CHECK_FALSE(control.exact());
    (control.exact() ? exact : inexact) += 1;
    ControllabilityOptions controllability;
    controllability.alphabet = &a;
    const bool controllable = is_controllable({&g}, s, controllability).holds;
    const bool same = controllable && observable;
    equal += same ? 1 : 0;
    const auto disabled = disabled_names(control);
    for (const des::test::Word& w : instance.plant_strings(kLength)) {
      INFO("string of " << w.size() << " events");
      const bool allowed = instance.allowed_by(control.observer, disabled, w);
      if (instance.in_k(w)) CHECK(allowed);
      if (same) CHECK(allowed == instance.in_k(w));
      if (instance.in_lm_k(w)) {
        StateId x = control.observer.initial_state();
        for (const std::string& e : instance.project(w))
          x = control.observer.successor(x, control.observer.alphabet().find(e));
        CHECK(control.observer.is_marked(x));
      }
    }
  }
  // Each kind occurs often enough for the comparison to mean something.
  CHECK(exact > 50);
  CHECK(inexact > 50);
  CHECK(equal > 20);
}
