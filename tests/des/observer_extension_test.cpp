// extend_to_observer: on the small factory's machine (Wonham, Supervisory Control of
// Discrete-Event Systems) and on random automata, the result keeps the given events, is
// an observer by the check and by the definition, and loses that without any one added
// event.

#include <catch2/catch.hpp>

#include <random>

#include "des/brute_force_projection.h"
#include "des/build_automaton.h"
#include "des/operations/observer_extension.h"
#include "des/operations/projection.h"
#include "des/random_automata.h"
#include "des/support/error.h"

using namespace des;
using des::test::build;

namespace {

Automaton machine() {
  return build("MACH1", 3, {{0, "a1", 1}, {1, "b1", 0}, {1, "l1", 2}, {2, "m1", 0}}, {0}, {"a1", "m1"});
}

// Every added event is needed: without it the projection is no observer.
void require_guarantee(const Automaton& a, const ObserverExtension& extension,
                       const std::vector<std::string>& given, ObserverLanguage language) {
  const std::vector<std::uint8_t> kept = kept_event_mask(a, extension.kept, "keep");
  REQUIRE(is_natural_observer(a, kept, language));
  REQUIRE(des::test::observer_by_definition(a, {extension.kept.begin(), extension.kept.end()},
                                            language == ObserverLanguage::closed));
  for (const std::string& name : given)
    REQUIRE(std::find(extension.kept.begin(), extension.kept.end(), name) != extension.kept.end());
  for (const std::string& name : extension.added) {
    REQUIRE(std::find(given.begin(), given.end(), name) == given.end());
    std::vector<std::uint8_t> fewer = kept;
    fewer[a.alphabet().find(name)] = 0;
    REQUIRE_FALSE(is_natural_observer(a, fewer, language));
  }
}

}  // namespace

TEST_CASE("observer extension: the machine's starts and completions need the breakdown") {
  // {a1, b1} is no observer (a1 l1 m1 b1 cannot follow); keeping l1 makes one, as the
  // check's test shows, and is the one event the counterexample's strings part at.
  const Automaton a = machine();
  ObserverExtensionRequest request;
  request.automaton = &a;
  request.keep = {"a1", "b1"};
  const ObserverExtension extension = extend_to_observer(request);
  CHECK(extension.added == std::vector<std::string>{"l1"});
  CHECK(extension.kept == std::vector<std::string>{"a1", "b1", "l1"});
  // P(Lm) = (a1 (b1 + l1))*: the minimal recogniser has two states.
  CHECK(extension.projection.num_states() == 2);
  CHECK(extension.projection.num_transitions() == 3);
  require_guarantee(a, extension, request.keep, ObserverLanguage::marked);
  const nlohmann::json line = to_json(extension);
  CHECK(line["added"] == nlohmann::json{"l1"});
  CHECK(line["states"] == 2);
  CHECK(line["language"] == "marked");
  // Already an observer: nothing added, one test.
  request.keep = {"b1"};
  const ObserverExtension unchanged = extend_to_observer(request);
  CHECK(unchanged.added.empty());
  CHECK(unchanged.tests == 1);
  request.keep = {"nope"};
  CHECK_THROWS_AS(extend_to_observer(request), InputError);
}

TEST_CASE("observer extension: random automata") {
  std::mt19937_64 rng(20260603);
  int extended = 0;
  for (int instance = 0; instance < 400; ++instance) {
    des::test::RandomAutomatonOptions options;
    options.states = 2 + static_cast<StateId>(des::test::random_below(rng, 6));
    options.events = 2 + static_cast<EventId>(des::test::random_below(rng, 3));
    options.density = 0.4 + 0.1 * static_cast<double>(des::test::random_below(rng, 4));
    const Automaton a = des::test::random_automaton(rng, options);
    ObserverExtensionRequest request;
    request.automaton = &a;
    for (const Event& e : a.alphabet())
      if (des::test::random_chance(rng, 0.4)) request.keep.push_back(e.name);
    request.language = instance % 3 == 0 ? ObserverLanguage::closed : ObserverLanguage::marked;
    INFO("instance " << instance);
    const ObserverExtension extension = extend_to_observer(request);
    require_guarantee(a, extension, request.keep, request.language);
    // The projection is the minimal one onto the kept events.
    const Automaton projection = project(a, extension.kept);
    CHECK(extension.projection.num_states() <= std::max<StateId>(projection.num_states(), 1));
    if (!extension.added.empty()) ++extended;
  }
  CHECK(extended > 60);
}
