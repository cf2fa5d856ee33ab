#pragma once
// Which engine a workflow runs, explicit states or BDDs, and the policy of `auto`, so that
// every front end (the des command, the Python module) decides the same way: a check goes
// symbolic when the product of its components' state counts exceeds 2^26, O(components).

#include <cstddef>
#include <string>
#include <vector>

#include "des/core/automaton.h"
#include "des/symbolic/symbolic_options.h"

namespace des {

enum class Engine {
  explicit_states,  // "explicit"
  symbolic,         // "symbolic"
  automatic,        // "auto": by the size of the problem, see use_symbolic and the synthesis request
};

/// The choice as the front ends take it, by name: engine "explicit", "symbolic" or "auto";
/// order "given" or "force"; schedule "chaining" or "breadth-first" (the des command's
/// --engine, --bdd-order, --bdd-schedule, --bdd-reorder, --bdd-nodes).
struct EngineSettings {
  std::string engine = "explicit";
  std::string order = "force", schedule = "chaining";
  bool reorder = false;
  std::size_t max_nodes = 0;  // 0: 2^25
};

struct EngineChoice {
  Engine engine = Engine::explicit_states;
  SymbolicOptions symbolic;
};

/// The choice the settings name; InputError("engine" / "bdd_order" / "bdd_schedule", "",
/// ...) for a name outside the lists.
EngineChoice engine_choice(const EngineSettings& settings);

/// `auto` runs a check symbolically beyond this many tuples of component states (2^26).
inline constexpr double kAutoSymbolicTuples = 67108864.0;

/// Whether a check on `components` runs on the symbolic engine: as chosen, or with auto
/// beyond kAutoSymbolicTuples. When auto chose the symbolic engine, `note` (if given)
/// receives the sentence saying why, for the front end to show.
bool use_symbolic(Engine engine, const std::vector<const Automaton*>& components,
                  std::string* note = nullptr);

}  // namespace des
