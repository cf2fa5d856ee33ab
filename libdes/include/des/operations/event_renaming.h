#pragma once
// Renaming the events of an automaton, e.g. to give each copy of a component its own
// events before composing them (the followers of a team). O(n + m).

#include <string>
#include <vector>

#include "des/core/automaton.h"

namespace des {

/// `automaton` with event e named names[e] (attributes kept): the same states, state
/// names, transitions, initial and marked states. Throws ModelError when `names` does
/// not have one name per event or repeats a name.
Automaton rename_events(const Automaton& automaton, const std::vector<std::string>& names);

}  // namespace des
