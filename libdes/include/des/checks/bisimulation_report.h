#pragma once
// The report of a bisimulation check (des/checks/bisimulation.h), the one JSON line of
// des bisim --json and the dict of the Python module's des.bisimilar. O(formula size).

#include <nlohmann/json.hpp>

#include "des/checks/bisimulation.h"
#include "des/core/automaton.h"

namespace des {

/// bisimilar, formula (null without one), witness (null without one), explanation (when
/// not bisimilar), states_a, states_b and blocks, in that order.
nlohmann::ordered_json to_json(const BisimulationVerdict& verdict, const Automaton& a,
                               const Automaton& b);

}  // namespace des
