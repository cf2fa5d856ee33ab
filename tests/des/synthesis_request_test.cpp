// des synth's one entry point: auto starts over symbolically beyond 4096 explicit product
// states and says so, reduction keeps the unreduced supervisor for the statistics, and
// modular synthesis reports the nonconflict of its local supervisors.

#include <catch2/catch.hpp>

#include <string>
#include <vector>

#include "build_automaton.h"
#include "des/support/error.h"
#include "des/synthesis/synthesis_request.h"

using namespace des;

namespace {

// A cycle of n states over the controllable event a, every state marked.
Automaton cycle(const std::string& name, StateId n) {
  std::vector<std::tuple<StateId, std::string, StateId>> transitions;
  std::vector<StateId> marked;
  for (StateId s = 0; s < n; ++s) {
    transitions.emplace_back(s, "a", (s + 1) % n);
    marked.push_back(s);
  }
  return test::build(name, n, transitions, marked, {"a"});
}

}  // namespace

TEST_CASE("auto synthesis starts over symbolically beyond kAutoExplicitStates") {
  const Automaton small = cycle("G", 10), large = cycle("H", kAutoExplicitStates + 1);
  const Automaton spec = cycle("E", 1);
  SynthesisRequest request;
  request.engine.engine = Engine::automatic;
  request.plants = {&small};
  request.specs = {&spec};
  SynthesisResult result = synthesize(request);
  CHECK(result.explicit_stats);
  CHECK(result.engine_note.empty());
  CHECK(to_json(result, request)["engine"] == "explicit");
  request.plants = {&large};
  result = synthesize(request);
  CHECK(result.symbolic);
  CHECK(result.engine_note == "the product passed 4096 states: the symbolic engine takes over");
  const nlohmann::json stats = to_json(result, request);
  CHECK(stats["engine"] == "symbolic");
  CHECK(stats["states"] == kAutoExplicitStates + 1);
  CHECK(stats["plant_states"] == kAutoExplicitStates + 1);
  CHECK(stats["bdd_order"] == nlohmann::json::array({"H", "E"}));
}

TEST_CASE("a reduced supervisor's statistics keep the unreduced size") {
  const Automaton plant = cycle("G", 6), spec = cycle("E", 1);
  SynthesisRequest request;
  request.plants = {&plant};
  request.specs = {&spec};
  request.reduce = true;
  const SynthesisResult result = synthesize(request);
  const nlohmann::json stats = to_json(result, request);
  CHECK(stats["states"] == 1);  // nothing is ever disabled: one state does
  CHECK(stats["supervisor_states"] == 6);
  CHECK(stats["unreduced_states"] == 6);
}

TEST_CASE("modular synthesis reports its local supervisors and their nonconflict") {
  const Automaton g1 = cycle("G1", 2);
  const Automaton g2 = test::build("G2", 2, {{0, "b", 1}, {1, "b", 0}}, {0, 1}, {"b"});
  const Automaton e1 = cycle("E1", 1);
  const Automaton e2 = test::build("E2", 1, {{0, "b", 0}}, {0}, {"b"});
  SynthesisRequest request;
  request.plants = {&g1, &g2};
  request.specs = {&e1, &e2};
  request.modular = true;
  int made = 0;
  request.locals_made = [&] { ++made; };
  const SynthesisResult result = synthesize(request);
  CHECK(made == 1);
  REQUIRE(result.locals.size() == 2);
  const nlohmann::json stats = to_json(result, request);
  CHECK(stats["supervisors"] == 2);
  CHECK(stats["local_states"] == nlohmann::json::array({2, 2}));
  CHECK(stats["nonconflict"] == "nonconflicting");
  CHECK_FALSE(stats.contains("conflicting_subset"));
}

TEST_CASE("combinations no engine offers are refused, naming the setting at fault") {
  const Automaton plant = cycle("G", 3), spec = cycle("E", 1);
  const auto refusal = [&](auto change) {
    SynthesisRequest request;
    request.plants = {&plant};
    request.specs = {&spec};
    request.names.observation = "OBS";
    request.names.modular = "MOD";
    request.names.guards = "GUARDS";
    request.names.observable = "SEEN";
    request.names.forbidden = "FILE";
    change(request);
    try {
      synthesize(request);
    } catch (const InputError& error) {
      return error.file() + "|" + error.place() + "|" + error.reason();
    }
    return std::string("accepted");
  };
  CHECK_THAT(refusal([](SynthesisRequest& r) {
               r.observation = Observation::normal;
               r.engine.engine = Engine::symbolic;
             }),
             Catch::StartsWith("OBS||synthesis under partial observation is explicit"));
  CHECK_THAT(refusal([](SynthesisRequest& r) {
               r.observation = Observation::relative;
               r.forbidden = {{{0, 1}}};
             }),
             Catch::StartsWith("FILE|/forbidden|"));
  CHECK_THAT(refusal([](SynthesisRequest& r) { r.events.observable = std::vector<std::string>{"a"}; }),
             Catch::StartsWith("SEEN||applies to synthesis under partial observation"));
  CHECK_THAT(refusal([](SynthesisRequest& r) { r.guards = true; }), Catch::StartsWith("GUARDS||"));
  CHECK_THAT(refusal([](SynthesisRequest& r) {
               r.guards = true;
               r.modular = true;
               r.engine.engine = Engine::symbolic;
             }),
             Catch::StartsWith("MOD||local supervisors come from the explicit engine"));
  for (const auto& modular_with : {"closed", "reduce", "forbidden", "no spec"}) {
    const std::string what = modular_with;
    const std::string got = refusal([&](SynthesisRequest& r) {
      r.modular = true;
      if (what == "closed") r.closed = true;
      if (what == "reduce") r.reduce = true;
      if (what == "forbidden") r.forbidden = {{{0, 1}}};
      if (what == "no spec") r.specs.clear();
    });
    CAPTURE(what);
    CHECK_THAT(got, Catch::StartsWith(what == "forbidden" ? "FILE|/forbidden|" : "MOD||"));
  }
  CHECK(refusal([](SynthesisRequest& r) {
          r.guards = true;
          r.engine.engine = Engine::automatic;
        }) == "accepted");
}
