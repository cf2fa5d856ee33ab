// OCC and LCC of a projection on the small factory's machine (Wonham, Supervisory Control
// of Discrete-Event Systems), verdicts derived by hand from the definitions (Zhong &
// Wonham 1990; Schmidt & Breindl 2008), and against the definitions on random automata.

#include <catch2/catch.hpp>

#include <random>

#include "des/brute_force_projection.h"
#include "des/build_automaton.h"
#include "des/checks/check_property.h"
#include "des/checks/control_consistency.h"
#include "des/random_automata.h"
#include "des/support/error.h"

using namespace des;
using des::test::build;
using des::test::Word;

namespace {


ProjectionVerdict occ(const Automaton& a, const std::vector<std::string>& keep) {
  return check_output_control_consistency(a, kept_event_mask(a, keep, "keep"),
                                          controllable_event_mask(a.alphabet()));
}

ProjectionVerdict lcc(const Automaton& a, const std::vector<std::string>& keep) {
  return check_local_control_consistency(a, kept_event_mask(a, keep, "keep"),
                                         controllable_event_mask(a.alphabet()));
}

}  // namespace

TEST_CASE("occ and lcc: completions alone need the controllable start") {
  // Keeping b1: the uncontrollable b1 follows the erased a1, which is controllable, so not
  // OCC (witness a1 b1); from idle no erased uncontrollable string leads to b1, so not
  // LCC either (witness the empty string, continuation a1 b1).
  const Automaton a = des::test::small_factory_machine();
  const ProjectionVerdict o = occ(a, {"b1"});
  CHECK_FALSE(o.verdict.holds);
  CHECK(o.verdict.witness == Word{"a1", "b1"});
  CHECK(o.projection == Word{"b1"});
  CHECK_THAT(o.verdict.explanation, Catch::Contains("a1"));
  const ProjectionVerdict l = lcc(a, {"b1"});
  CHECK_FALSE(l.verdict.holds);
  CHECK(l.verdict.witness.empty());
  CHECK(l.continuation == Word{"a1", "b1"});
}

TEST_CASE("occ and lcc: hold when the start is kept") {
  // Keeping a1, b1: b1 always directly follows a kept a1; l1 and m1 lead to no kept
  // uncontrollable event without a1 first.
  const Automaton a = des::test::small_factory_machine();
  CHECK(occ(a, {"a1", "b1"}).verdict.holds);
  CHECK(lcc(a, {"a1", "b1"}).verdict.holds);
}

TEST_CASE("occ and lcc: LCC is weaker") {
  // 0 -c-> 1 -x-> 2 and 0 -u-> 3 -x-> 4, c controllable, u uncontrollable, both erased,
  // x kept and uncontrollable: after c the erased path to x has a controllable event (not
  // OCC), but from 0 the uncontrollable u also leads to x (LCC).
  const Automaton a = build("W", 5, {{0, "c", 1}, {1, "x", 2}, {0, "u", 3}, {3, "x", 4}}, {2, 4}, {"c"});
  CHECK_FALSE(occ(a, {"x"}).verdict.holds);
  CHECK(lcc(a, {"x"}).verdict.holds);
}

TEST_CASE("occ and lcc: through check_property, --controllable overriding") {
  const Automaton a = des::test::small_factory_machine();
  CheckRequest request;
  request.property = Property::occ;
  request.inputs = {&a};
  request.keep = {"b1"};
  nlohmann::json line = to_json(check_property(request));
  CHECK(line["holds"] == false);
  CHECK(line["projection"] == nlohmann::json{"b1"});
  CHECK_FALSE(line.contains("continuation"));
  // With nothing controllable no erased event is.
  request.events.controllable = std::vector<std::string>{};
  CHECK(to_json(check_property(request))["holds"] == true);
  request.property = Property::lcc;
  request.events.controllable.reset();
  line = to_json(check_property(request));
  CHECK(line["holds"] == false);
  CHECK(line["continuation"] == nlohmann::json{"a1", "b1"});
  request.events.controllable = std::vector<std::string>{"zz"};
  CHECK_THROWS_AS(check_property(request), InputError);
  const Automaton nondeterministic = build("N", 2, {{0, "a", 0}, {0, "a", 1}}, {1});
  CHECK_THROWS_AS(lcc(nondeterministic, {"a"}), ModelError);
  CHECK(occ(nondeterministic, {"a"}).verdict.holds);
}

TEST_CASE("occ and lcc: agree with the definitions on random automata") {
  std::mt19937_64 rng(20260602);
  int occ_holds = 0, occ_fails = 0, lcc_holds = 0, lcc_fails = 0;
  for (int instance = 0; instance < 1000; ++instance) {
    des::test::RandomAutomatonOptions options;
    options.states = 1 + static_cast<StateId>(des::test::random_below(rng, 5));
    options.events = 2 + static_cast<EventId>(des::test::random_below(rng, 3));
    options.density = 0.3 + 0.1 * static_cast<double>(des::test::random_below(rng, 4));
    options.deterministic = instance % 4 != 0;
    const Automaton a = des::test::random_automaton(rng, options);
    std::set<std::string> keep;
    for (const Event& e : a.alphabet())
      if (des::test::random_chance(rng, 0.5)) keep.insert(e.name);
    const std::vector<std::string> kept(keep.begin(), keep.end());
    INFO("instance " << instance);
    const ProjectionVerdict o = occ(a, kept);
    REQUIRE(o.verdict.holds == des::test::occ_by_definition(a, keep));
    (o.verdict.holds ? occ_holds : occ_fails)++;
    if (!o.verdict.holds) {
      // The witness is in L(G) and ends with a kept uncontrollable event.
      REQUIRE(des::test::in_closed(a, o.verdict.witness));
      const Event& last = a.alphabet()[a.alphabet().find(o.verdict.witness.back())];
      REQUIRE(keep.count(last.name));
      REQUIRE_FALSE(last.controllable());
    }
    if (!a.is_deterministic()) continue;
    const ProjectionVerdict l = lcc(a, kept);
    REQUIRE(l.verdict.holds == des::test::lcc_by_definition(a, keep));
    (l.verdict.holds ? lcc_holds : lcc_fails)++;
    if (!l.verdict.holds) {
      Word whole = l.verdict.witness;
      whole.insert(whole.end(), l.continuation.begin(), l.continuation.end());
      REQUIRE(des::test::in_closed(a, whole));
    }
  }
  CHECK(occ_holds > 30);
  CHECK(occ_fails > 30);
  CHECK(lcc_holds > 30);
  CHECK(lcc_fails > 30);
}
