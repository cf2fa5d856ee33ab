// The natural observer check on the small factory's machine (Wonham, Supervisory Control
// of Discrete-Event Systems; Ramadge & Wonham 1987), with verdicts derived by hand from
// the definition (Wong & Wonham 1996), and against the definition on random automata,
// each counterexample replayed.

#include <catch2/catch.hpp>

#include <random>
#include <sstream>

#include "des/brute_force_projection.h"
#include "des/build_automaton.h"
#include "des/checks/check_property.h"
#include "des/checks/natural_observer.h"
#include "des/io/automaton_json.h"
#include "des/random_automata.h"
#include "des/support/error.h"

using namespace des;
using des::test::build;
using des::test::Word;

namespace {


std::set<std::string> as_set(const std::vector<std::string>& names) {
  return {names.begin(), names.end()};
}

// Replays a counterexample: s and s' in L(G) with one projection, P(s)t promised by s'
// and not given by any continuation of s.
void require_counterexample(const Automaton& a, const std::set<std::string>& keep, bool closed,
                            const ProjectionVerdict& v) {
  const std::set<std::string> silent = des::test::erased_events(a, keep);
  REQUIRE_FALSE(v.verdict.holds);
  const Word& s = v.verdict.witness;
  REQUIRE(des::test::in_closed(a, s));
  REQUIRE(des::test::in_closed(a, v.verdict.look_alike));
  REQUIRE(des::test::projected(s, keep) == v.projection);
  REQUIRE(des::test::projected(v.verdict.look_alike, keep) == v.projection);
  Word promised = v.projection;
  promised.insert(promised.end(), v.continuation.begin(), v.continuation.end());
  const auto accepts = [&](const std::set<StateId>& states) {
    if (closed) return !states.empty();
    for (StateId x : states)
      if (a.is_marked(x)) return true;
    return false;
  };
  REQUIRE(accepts(des::test::reached(a, promised, silent)));
  std::set<StateId> future = des::test::silent_closure(a, des::test::reached(a, s), silent);
  for (const std::string& name : v.continuation) future = des::test::step(a, future, name, silent);
  REQUIRE_FALSE(accepts(future));
}

}  // namespace

TEST_CASE("observer: the machine's completions alone are an observer") {
  // Keeping b1: from every state a1, l1, m1 lead silently to b1 and to idle, so every
  // state's projected future is b1*, which is P(Lm) after every projection b1^k.
  const Automaton a = des::test::small_factory_machine();
  CHECK(is_natural_observer(a, kept_event_mask(a, {"b1"}, "keep")));
  CHECK(check_natural_observer(a, kept_event_mask(a, {"b1"}, "keep")).verdict.holds);
  CHECK_FALSE(find_observer_violation(a, kept_event_mask(a, {"b1"}, "keep"), ObserverLanguage::marked));
}

TEST_CASE("observer: starts and completions are not, after a breakdown and repair") {
  // Keeping a1, b1: s = a1 l1 m1 reaches idle with P(s) = a1, and P(s) b1 = P(a1 b1) is in
  // P(Lm), but from idle only a1 follows. The breadth-first search over pairs finds this
  // s with the look-alike a1.
  const Automaton a = des::test::small_factory_machine();
  const std::vector<std::uint8_t> kept = kept_event_mask(a, {"a1", "b1"}, "keep");
  CHECK_FALSE(is_natural_observer(a, kept));
  const ProjectionVerdict v = check_natural_observer(a, kept);
  CHECK(v.verdict.witness == Word{"a1", "l1", "m1"});
  CHECK(v.verdict.look_alike == Word{"a1"});
  CHECK(v.projection == Word{"a1"});
  CHECK(v.continuation == Word{"b1"});
  require_counterexample(a, {"a1", "b1"}, false, v);
  // Not an L-observer either: b1 cannot follow the same s.
  CHECK_FALSE(is_natural_observer(a, kept, ObserverLanguage::closed));
  // With l1 kept too, only m1 is erased, which leads to idle alone: an observer.
  CHECK(is_natural_observer(a, kept_event_mask(a, {"a1", "b1", "l1"}, "keep")));
}

TEST_CASE("observer: the empty continuation, a marked state promised silently") {
  // Keeping b1, l1: P(a1) is empty, as that of the marked idle, but from working no
  // erased string reaches a marked state: t is the empty string.
  const Automaton a = des::test::small_factory_machine();
  const ProjectionVerdict v = check_natural_observer(a, kept_event_mask(a, {"b1", "l1"}, "keep"));
  REQUIRE_FALSE(v.verdict.holds);
  CHECK(v.continuation.empty());
  require_counterexample(a, {"b1", "l1"}, false, v);
  // The closed language knows no marking: every state's future under the projection is
  // (b1 + l1)* there, so it is an L-observer.
  CHECK(is_natural_observer(a, kept_event_mask(a, {"b1", "l1"}, "keep"), ObserverLanguage::closed));
}

TEST_CASE("observer: blocking, no kept events, no states") {
  // A blocking state reached by a string whose projection a marked string shares.
  const Automaton blocking = build("B", 3, {{0, "u", 1}, {0, "v", 2}}, {1});
  CHECK_FALSE(is_natural_observer(blocking, kept_event_mask(blocking, {}, "keep")));
  CHECK(is_natural_observer(blocking, kept_event_mask(blocking, {"u", "v"}, "keep")));
  // With nothing kept, the observer property is nonblocking.
  const Automaton a = des::test::small_factory_machine();
  CHECK(is_natural_observer(a, kept_event_mask(a, {}, "keep")));
  CHECK(is_natural_observer(Automaton{}, {}));
}

TEST_CASE("observer: refusals") {
  const Automaton a = des::test::small_factory_machine();
  try {
    kept_event_mask(a, {"b1", "x"}, "--keep");
    FAIL("no error");
  } catch (const InputError& e) {
    CHECK(e.file() == "--keep");
    CHECK_THAT(e.reason(), Catch::Contains("'x'"));
  }
  const Automaton nondeterministic = build("N", 2, {{0, "a", 0}, {0, "a", 1}}, {1});
  CHECK_THROWS_AS(is_natural_observer(nondeterministic, {1}), ModelError);
  // The pair search stops at its bound.
  CHECK_THROWS_AS(find_observer_violation(a, kept_event_mask(a, {"a1", "b1"}, "keep"),
                                          ObserverLanguage::marked, 2),
                  ResourceLimit);
}

TEST_CASE("observer: check_property's report") {
  const Automaton a = des::test::small_factory_machine();
  CheckRequest request;
  request.property = Property::observer;
  request.inputs = {&a};
  request.keep = {"a1", "b1"};
  CheckResult result = check_property(request);
  nlohmann::json line = to_json(result);
  CHECK(line["property"] == "observer");
  CHECK(line["holds"] == false);
  CHECK(line["witness"] == nlohmann::json{"a1", "l1", "m1"});
  CHECK(line["look_alike"] == nlohmann::json{"a1"});
  CHECK(line["projection"] == nlohmann::json{"a1"});
  CHECK(line["continuation"] == nlohmann::json{"b1"});
  CHECK_THAT(failure_message(result), Catch::StartsWith("observer: does not hold: "));
  request.keep = {"b1"};
  CHECK(to_json(check_property(request)) == nlohmann::json{{"property", "observer"}, {"holds", true}});
  CHECK(parse_property("observer", "t") == Property::observer);
  CHECK(parse_property("occ", "t") == Property::occ);
  CHECK(parse_property("lcc", "t") == Property::lcc);
}

TEST_CASE("observer: agrees with the definition on random automata") {
  std::mt19937_64 rng(20260601);
  int observers = 0, failures = 0;
  for (int instance = 0; instance < 1000; ++instance) {
    des::test::RandomAutomatonOptions options;
    options.states = 2 + static_cast<StateId>(des::test::random_below(rng, 6));
    options.events = 2 + static_cast<EventId>(des::test::random_below(rng, 3));
    options.density = 0.35 + 0.1 * static_cast<double>(des::test::random_below(rng, 4));
    options.marked_probability = 0.4;
    const Automaton a = des::test::random_automaton(rng, options);
    std::vector<std::string> keep;
    for (const Event& e : a.alphabet())
      if (des::test::random_chance(rng, 0.5)) keep.push_back(e.name);
    const bool closed = instance % 3 == 0;
    const ObserverLanguage language = closed ? ObserverLanguage::closed : ObserverLanguage::marked;
    const std::vector<std::uint8_t> kept = kept_event_mask(a, keep, "keep");
    std::ostringstream text;
    write_automaton_json(text, a);
    INFO("instance " << instance << (closed ? " closed" : " marked") << "\n" << text.str());
    const bool expected = des::test::observer_by_definition(a, as_set(keep), closed);
    REQUIRE(is_natural_observer(a, kept, language) == expected);
    REQUIRE(find_observer_violation(a, kept, language).has_value() == !expected);
    const ProjectionVerdict v = check_natural_observer(a, kept, language);
    REQUIRE(v.verdict.holds == expected);
    if (!expected) require_counterexample(a, as_set(keep), closed, v);
    (expected ? observers : failures)++;
  }
  // Both answers are well represented.
  CHECK(observers > 150);
  CHECK(failures > 150);
}
