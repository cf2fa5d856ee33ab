// The engine choice both front ends take by name, and the auto policy of the checks: the
// symbolic engine beyond 2^26 tuples of component states, with a note saying why.

#include <catch2/catch.hpp>

#include <string>
#include <vector>

#include "build_automaton.h"
#include "des/support/error.h"
#include "des/symbolic/engine_choice.h"

using namespace des;

namespace {

// A cycle of n states over one event.
Automaton cycle(StateId n) {
  std::vector<std::tuple<StateId, std::string, StateId>> transitions;
  for (StateId s = 0; s < n; ++s) transitions.emplace_back(s, "a", (s + 1) % n);
  return test::build("C", n, transitions, {0});
}

}  // namespace

TEST_CASE("engine_choice reads the names of the command's flags") {
  const EngineChoice defaults = engine_choice({});
  CHECK(defaults.engine == Engine::explicit_states);
  CHECK(defaults.symbolic.order == VariableOrder::force);
  CHECK(defaults.symbolic.schedule == ImageSchedule::chaining);
  const EngineChoice chosen = engine_choice({"auto", "given", "breadth-first", true, 1024});
  CHECK(chosen.engine == Engine::automatic);
  CHECK(chosen.symbolic.order == VariableOrder::given);
  CHECK(chosen.symbolic.schedule == ImageSchedule::breadth_first);
  CHECK(chosen.symbolic.reorder);
  CHECK(chosen.symbolic.max_nodes == 1024);
  CHECK(engine_choice({"symbolic"}).engine == Engine::symbolic);
}

TEST_CASE("engine_choice names the setting it cannot read") {
  const auto source_of = [](const EngineSettings& settings) {
    try {
      engine_choice(settings);
    } catch (const InputError& e) {
      return e.file();
    }
    return std::string();
  };
  CHECK(source_of({"bdd"}) == "engine");
  CHECK(source_of({"explicit", "sideways"}) == "bdd_order");
  CHECK(source_of({"explicit", "force", "depth-first"}) == "bdd_schedule");
}

TEST_CASE("auto runs a check symbolically beyond 2^26 tuples and says why") {
  const Automaton small = cycle(8), large = cycle(8193);  // 8193^2 > 2^26 > 8192 * 8192
  std::string note;
  CHECK_FALSE(use_symbolic(Engine::automatic, {&small, &large}, &note));
  CHECK(note.empty());
  const Automaton edge = cycle(8192);
  CHECK_FALSE(use_symbolic(Engine::automatic, {&edge, &edge}, &note));
  CHECK(use_symbolic(Engine::automatic, {&large, &large}, &note));
  CHECK(note == "the symbolic engine runs: the components' state counts multiply to "
                "6.71252e+07 > 2^26");
  note.clear();
  CHECK(use_symbolic(Engine::symbolic, {&small}, &note));
  CHECK_FALSE(use_symbolic(Engine::explicit_states, {&large, &large}, &note));
  CHECK(note.empty());  // only auto's choice is news
}
