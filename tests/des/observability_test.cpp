// is_observable on cases whose answers are derived by hand from the definition (Lin &
// Wonham 1988; Cassandras & Lafortune 2008, 3.7.1), and against the definition on random
// small plants and supervisors, with every witness replayed.

#include <catch2/catch.hpp>

#include <random>

#include "des/brute_force_observation.h"
#include "des/build_automaton.h"
#include "des/checks/normality.h"
#include "des/checks/observability.h"
#include "des/random_automata.h"
#include "des/support/error.h"

using namespace des;
using des::test::attributes;
using des::test::build;
using des::test::plant_ab_b;
using des::test::spec_ab;

TEST_CASE("observability: b enabled after a, disabled after e, a unobservable") {
  // s = a and s' = e look alike (a unobservable); K enables the controllable b after s
  // (ab in K) and disables it after s' though G allows it (b in L(G) \ K): not
  // observable. The witness is s' b, the look-alike s b.
  const Automaton g = plant_ab_b(), k = spec_ab();
  const Alphabet a = attributes({"a", "b"}, {"b"}, {"b"});
  ObservationOptions options;
  options.alphabet = &a;
  const Verdict v = is_observable({&g}, k, options);
  CHECK_FALSE(v.holds);
  CHECK(v.witness == std::vector<std::string>{"b"});
  CHECK(v.look_alike == std::vector<std::string>{"a", "b"});
}

TEST_CASE("observability: the same K is observable when b cannot be disabled") {
  // With b uncontrollable the definition asks nothing (only controllable sigma count),
  // yet K is still not normal (b and ab look alike): observability is strictly weaker.
  const Automaton g = plant_ab_b(), k = spec_ab();
  const Alphabet a = attributes({"a", "b"}, {"b"}, {});
  ObservationOptions options;
  options.alphabet = &a;
  CHECK(is_observable({&g}, k, options).holds);
  CHECK_FALSE(is_normal({&g}, k, options).holds);
}

TEST_CASE("observability: observing a tells s and s' apart") {
  const Automaton g = plant_ab_b(), k = spec_ab();
  const Alphabet a = attributes({"a", "b"}, {"a", "b"}, {"a", "b"});
  ObservationOptions options;
  options.alphabet = &a;
  CHECK(is_observable({&g}, k, options).holds);
}

TEST_CASE("observability: a controllable unobservable event can be the one disabled") {
  // L(G) = closure{uc, cu}, c controllable and unobservable; K = {e, u, c}. With u
  // observable, the strings of K that look alike are e and c (projection e): c is enabled
  // after e, and after c the plant has no c, so nothing is asked there; after u, c is
  // disabled but u is the only string of K projecting to u: observable. With u hidden as
  // well, e and u look alike: c enabled after e (c in K), disabled after u though uc is
  // in L(G): not observable, witness uc, look-alike c.
  const Automaton g = build("G", 4, {{0, "u", 1}, {1, "c", 3}, {0, "c", 2}, {2, "u", 3}}, {3});
  const Automaton k = build("K", 3, {{0, "u", 1}, {0, "c", 2}}, {1, 2});
  const Alphabet a = attributes({"u", "c"}, {"u"}, {"c"});
  ObservationOptions options;
  options.alphabet = &a;
  CHECK(is_observable({&g}, k, options).holds);
  const Alphabet hidden = attributes({"u", "c"}, {}, {"c"});
  options.alphabet = &hidden;
  const Verdict v = is_observable({&g}, k, options);
  CHECK_FALSE(v.holds);
  CHECK(v.witness == std::vector<std::string>{"u", "c"});
  CHECK(v.look_alike == std::vector<std::string>{"c"});
}

TEST_CASE("observability: only the marking condition fails") {
  // L(G) = {e, a}, both marked; a unobservable and controllable; S allows a but marks
  // only its initial state, so K = Lm(G || S) = {e} within the closed behaviour {e, a}.
  // Closed condition: the only controllable event is a, and after a the plant has no a,
  // so nothing is disabled that the plant could do: it holds. Marking condition: e is in
  // K, a is in Lm(G) \ K and P(a) = P(e) = e, so a supervisor that sees nothing cannot
  // mark one and not the other: it fails, witness s' = a, look-alike s = e.
  const Automaton g = build("G", 2, {{0, "a", 1}}, {0, 1});
  const Automaton k = build("S", 2, {{0, "a", 1}}, {0});
  const std::vector<std::string> events = {"a"};
  des::test::ObservationInstance instance{&g, &k, events, {}, {"a"}};
  const Alphabet a = attributes(events, instance.observable, instance.controllable);
  ObservationOptions options;
  options.alphabet = &a;
  const Verdict v = is_observable({&g}, k, options);
  CHECK_FALSE(v.holds);
  CHECK(v.witness == std::vector<std::string>{"a"});
  CHECK(v.look_alike.empty());
  CHECK_THAT(v.explanation, Catch::StartsWith("marking condition"));
  // The witness replayed against the definition.
  CHECK(instance.project(v.witness) == instance.project(v.look_alike));
  CHECK(instance.in_lm_k(v.look_alike));
  CHECK(instance.in_k(v.witness));
  CHECK(instance.in_lm_plant(v.witness));
  CHECK_FALSE(instance.in_lm_k(v.witness));
  CHECK(instance.marking_violation(2));
  CHECK_FALSE(instance.observability_violation(2));
  options.closed_only = true;
  CHECK(is_observable({&g}, k, options).holds);
  // Observing a tells e and a apart.
  const Alphabet seen = attributes(events, {"a"}, {"a"});
  options.alphabet = &seen;
  options.closed_only = false;
  CHECK(is_observable({&g}, k, options).holds);
}

TEST_CASE("observability: agrees with the definition on random small instances") {
  // As for normality: a violation the bounded reference finds (for the closed
  // condition s, s' of at most kLength - 1 events, for the marking one of at most
  // kLength) is real, so the check must fail then; a violation the check reports is
  // replayed against the definition, however long. Both conditions by default, the
  // closed one alone with closed_only.
  constexpr std::size_t kLength = 6;
  const std::vector<std::string> events = {"a", "b", "c"};
  std::mt19937_64 rng(16122026);
  int fails = 0, holds = 0, marking_fails = 0, closed_fails = 0;
  for (int round = 0; round < 400; ++round) {
    const des::test::RandomObservation random = des::test::random_observation(rng, events, 0.6);
    const Automaton& g = random.g;
    const Automaton& s = random.s;
    const des::test::ObservationInstance instance = random.instance();
    const Alphabet a = attributes(events, instance.observable, instance.controllable);
    INFO("round " << round);
    for (const bool closed_only : {true, false}) {
      INFO("closed_only " << closed_only);
      ObservationOptions options;
      options.alphabet = &a;
      options.closed_only = closed_only;
      const Verdict v = is_observable({&g}, s, options);
      if (instance.observability_violation(kLength)) CHECK_FALSE(v.holds);
      if (!closed_only && instance.marking_violation(kLength)) CHECK_FALSE(v.holds);
      if (v.holds) {
        ++holds;
        continue;
      }
      ++fails;
      if (v.explanation.rfind("marking condition", 0) == 0) {
        // s' (witness) in Lm(G) \ K and s (look-alike) in K, both in the closed
        // behaviour, with equal projections.
        ++marking_fails;
        CHECK_FALSE(closed_only);
        CHECK(instance.project(v.witness) == instance.project(v.look_alike));
        CHECK(instance.in_lm_k(v.look_alike));
        CHECK(instance.in_k(v.witness));
        CHECK(instance.in_lm_plant(v.witness));
        CHECK_FALSE(instance.in_lm_k(v.witness));
        continue;
      }
      ++closed_fails;
      REQUIRE(!v.witness.empty());
      REQUIRE(!v.look_alike.empty());
      const std::string sigma = v.witness.back();
      CHECK(v.look_alike.back() == sigma);
      CHECK(instance.controllable.count(sigma) == 1);
      const des::test::Word s_prime(v.witness.begin(), v.witness.end() - 1);
      const des::test::Word s_plain(v.look_alike.begin(), v.look_alike.end() - 1);
      CHECK(instance.in_k(s_prime));
      CHECK(instance.in_k(s_plain));
      CHECK(instance.project(s_prime) == instance.project(s_plain));
      CHECK(instance.in_k(v.look_alike));
      CHECK(instance.in_plant(v.witness));
      CHECK_FALSE(instance.in_k(v.witness));
    }
  }
  CHECK(fails > 100);
  CHECK(holds > 100);
  CHECK(marking_fails > 20);
  CHECK(closed_fails > 50);
}
