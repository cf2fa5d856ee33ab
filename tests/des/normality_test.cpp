// is_normal on cases whose answers are derived by hand from the definition (Lin & Wonham
// 1988), and against the definition on random small
// plants and supervisors, with every witness replayed.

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

TEST_CASE("normality: an unobservable a hides whether b leaves K") {
  // Derived by hand: with a unobservable, s = b (in L(G) \ K) projects to b, as t = ab in
  // K does, so K is not normal. The first such pair reached breadth-first is (b, ab).
  const Automaton g = plant_ab_b(), k = spec_ab();
  const Alphabet a = attributes({"a", "b"}, {"b"}, {"b"});
  ObservationOptions options;
  options.alphabet = &a;
  const Verdict v = is_normal({&g}, k, options);
  CHECK_FALSE(v.holds);
  CHECK(v.witness == std::vector<std::string>{"b"});
  CHECK(v.look_alike == std::vector<std::string>{"a", "b"});
}

TEST_CASE("normality: with every event observable, every K inside L(G) is normal") {
  // P is the identity: P^-1(P(K)) ∩ L(G) = K ∩ L(G) = K.
  const Automaton g = plant_ab_b(), k = spec_ab();
  const Alphabet a = attributes({"a", "b"}, {"a", "b"}, {"b"});
  ObservationOptions options;
  options.alphabet = &a;
  CHECK(is_normal({&g}, k, options).holds);
  CHECK(is_normal({&g}, k).holds);  // the files' own attributes: all observable
}

TEST_CASE("normality: an unobservable event K never disables keeps K normal") {
  // L(G) = (u + c)*, u unobservable, c observable; K = u*. Every string of L(G) \ K
  // contains c, so its projection does, while no projection of K does: normal. No
  // string of K enables c, so observable too.
  const Automaton g = build("G", 1, {{0, "u", 0}, {0, "c", 0}}, {0});
  const Automaton k = build("K", 1, {{0, "u", 0}}, {0});
  const Alphabet a = attributes({"u", "c"}, {"c"}, {"c"});
  ObservationOptions options;
  options.alphabet = &a;
  CHECK(is_normal({&g}, k, options).holds);
  CHECK(is_observable({&g}, k, options).holds);
}

TEST_CASE("normality: with nothing observable, K is normal iff K = L(G)") {
  // P maps everything to the empty string, so K (non-empty) is normal iff K = L(G).
  const Automaton g = plant_ab_b(), k = spec_ab();
  const Alphabet a = attributes({"a", "b"}, {}, {"a", "b"});
  ObservationOptions options;
  options.alphabet = &a;
  const Verdict v = is_normal({&g}, k, options);
  CHECK_FALSE(v.holds);
  CHECK(v.witness == std::vector<std::string>{"b"});
  CHECK(v.look_alike.empty());
  CHECK(is_normal({&g}, g, options).holds);
}

TEST_CASE("normality: components compose and inputs must be deterministic") {
  // Two plant components interleave a and b; the supervisor allows a only after b
  // (K = {e, b, ba}), where it would self-loop a had it not a in its alphabet.
  const Automaton ga = build("A", 2, {{0, "a", 1}}, {1});
  const Automaton gb = build("B", 2, {{0, "b", 1}}, {1});
  const Automaton k = build("K", 3, {{0, "b", 1}, {1, "a", 2}}, {2});
  Alphabet a = attributes({"a", "b"}, {"b"}, {"a"});
  ObservationOptions options;
  options.alphabet = &a;
  // s = a (L(G) \ K) and t = e look alike.
  const Verdict v = is_normal({&ga, &gb}, k, options);
  CHECK_FALSE(v.holds);
  CHECK(v.witness == std::vector<std::string>{"a"});
  CHECK(v.look_alike.empty());
  const Automaton nondet = build("N", 2, {{0, "a", 0}, {0, "a", 1}}, {0});
  CHECK_THROWS_AS(is_normal({&nondet}, k), ModelError);
  const Automaton foreign = build("F", 1, {{0, "z", 0}}, {0});
  CHECK_THROWS_AS(is_normal({&ga}, foreign), ModelError);
  CHECK_THROWS_AS(is_normal({&ga, &gb}, k, ObservationOptions{1, &a}), ResourceLimit);
}

TEST_CASE("normality: agrees with the definition on random small instances") {
  // The reference enumerates L(G) up to kLength events. A violation it finds is a real
  // one, so the check must fail then; a violation the check reports may be longer than
  // the bound, so it is replayed against the definition instead. Together: the check
  // never misses a short violation and never reports a false one.
  constexpr std::size_t kLength = 6;
  const std::vector<std::string> events = {"a", "b", "c"};
  std::mt19937_64 rng(20261216);
  int fails = 0, holds = 0;
  for (int round = 0; round < 400; ++round) {
    const des::test::RandomObservation random = des::test::random_observation(rng, events, 0.5);
    const Automaton& g = random.g;
    const Automaton& s = random.s;
    const des::test::ObservationInstance instance = random.instance();
    const Alphabet a = attributes(events, instance.observable, instance.controllable);
    ObservationOptions options;
    options.alphabet = &a;
    const Verdict v = is_normal({&g}, s, options);
    INFO("round " << round);
    if (instance.normality_violation(kLength)) CHECK_FALSE(v.holds);
    if (v.holds) {
      ++holds;
      // Normality implies observability: s, s' in K, P(s) = P(s'), s sigma in K and
      // s' sigma in L(G) give P(s' sigma) = P(s sigma) in P(K), so s' sigma is in K.
      // Normality of the closed language says nothing of marking: the closed condition.
      options.closed_only = true;
      CHECK(is_observable({&g}, s, options).holds);
      continue;
    }
    ++fails;
    CHECK(instance.in_plant(v.witness));
    CHECK_FALSE(instance.in_k(v.witness));
    CHECK(instance.in_k(v.look_alike));
    CHECK(instance.project(v.witness) == instance.project(v.look_alike));
  }
  // Both answers occur often enough for the comparison to mean something.
  CHECK(fails > 50);
  CHECK(holds > 50);
}
