// The engine a workflow runs and the auto policy of the checks, see des/symbolic/engine_choice.h.

#include "des/symbolic/engine_choice.h"

#include <sstream>

#include "des/support/error.h"

namespace des {

EngineChoice engine_choice(const EngineSettings& settings) {
  EngineChoice choice;
  if (settings.engine == "symbolic")
    choice.engine = Engine::symbolic;
  else if (settings.engine == "auto")
    choice.engine = Engine::automatic;
  else if (settings.engine != "explicit")
    throw InputError("engine", "", "expected explicit, symbolic or auto, not '" + settings.engine + "'");
  SymbolicOptions& options = choice.symbolic;
  if (settings.order == "given")
    options.order = VariableOrder::given;
  else if (settings.order != "force")
    throw InputError("bdd_order", "", "expected given or force, not '" + settings.order + "'");
  if (settings.schedule == "breadth-first")
    options.schedule = ImageSchedule::breadth_first;
  else if (settings.schedule != "chaining")
    throw InputError("bdd_schedule", "",
                     "expected chaining or breadth-first, not '" + settings.schedule + "'");
  options.reorder = settings.reorder;
  options.max_nodes = settings.max_nodes;
  return choice;
}

bool use_symbolic(Engine engine, const std::vector<const Automaton*>& components,
                  std::string* note) {
  if (engine != Engine::automatic) return engine == Engine::symbolic;
  // A double: the product of many counts overflows any integer, and only its size matters.
  double tuples = 1;
  for (const Automaton* a : components) tuples *= static_cast<double>(a->num_states());
  const bool symbolic = tuples > kAutoSymbolicTuples;
  if (symbolic && note) {
    std::ostringstream text;
    text << "the symbolic engine runs: the components' state counts multiply to " << tuples
         << " > 2^26";
    *note = text.str();
  }
  return symbolic;
}

}  // namespace des
