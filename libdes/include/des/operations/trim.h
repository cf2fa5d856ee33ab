#pragma once
// Accessible, coaccessible and trim parts of an automaton (Cassandras & Lafortune,
// Introduction to DES, 2.3.1). Worklist reachability, O(n + m) each.

#include <cstdint>
#include <vector>

#include "des/core/automaton.h"

namespace des {

/// reachable[s] != 0 iff s is reachable from an initial state.
std::vector<std::uint8_t> accessible_states(const Automaton& automaton);
/// coreachable[s] != 0 iff a marked state is reachable from s.
std::vector<std::uint8_t> coaccessible_states(const Automaton& automaton);

/// The sub-automaton on the states with keep[s] != 0, renumbered in increasing order;
/// state names, initial and marked states are carried over.
Automaton restrict_to(const Automaton& automaton, const std::vector<std::uint8_t>& keep);

Automaton accessible(const Automaton& automaton);
Automaton coaccessible(const Automaton& automaton);
/// Accessible and coaccessible part; empty (no states) when no marked state is reachable.
Automaton trim(const Automaton& automaton);

}  // namespace des
