#pragma once
// Natural projection of an automaton's closed and marked languages onto a subset of its
// events (Cassandras & Lafortune, 2.2.1 and 2.5.2): the other events become silent and the
// result is their epsilon-closed subset construction, O(2^n) subsets in the worst case.

#include <cstddef>
#include <string>
#include <vector>

#include "des/core/automaton.h"

namespace des {

/// The deterministic automaton of P(L(a)) and P(Lm(a)), where P erases every event not
/// named in `keep`. Its alphabet is the kept events in the order of a's alphabet, with
/// their attributes; a subset is marked iff it contains a marked state, states are
/// numbered breadth-first. Throws ModelError when `keep` names an event that a does not
/// have, ResourceLimit when `max_states` > 0 subsets would be exceeded.
Automaton project(const Automaton& a, const std::vector<std::string>& keep,
                  std::size_t max_states = 0);

}  // namespace des
