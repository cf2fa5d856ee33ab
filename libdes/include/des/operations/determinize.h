#pragma once
// Determinization by the subset construction (Rabin & Scott 1959; Cassandras & Lafortune,
// 2.3.4), optionally with silent (epsilon) events. Only reachable subsets are built:
// O(2^n) subsets in the worst case, O(k log k) per subset for its k member transitions.

#include <cstddef>
#include <cstdint>
#include <vector>

#include "des/core/automaton.h"

namespace des {

/// States of a result up to this count are named "{s1,s3}" after their members when the
/// input has state names; larger results stay anonymous to bound memory.
inline constexpr std::size_t kMaxNamedSubsets = 100000;

/// The deterministic automaton of the reachable subsets of `automaton`, over the same
/// alphabet: the initial subset is the set of initial states, a subset is marked iff it
/// contains a marked state, and states are numbered in breadth-first order (events in id
/// order). Closed and marked languages are preserved. No initial state gives an automaton
/// with no states. `max_states` > 0 bounds the number of subsets (ResourceLimit beyond).
Automaton determinize(const Automaton& automaton, std::size_t max_states = 0);

/// The input states that make up each state of a subset construction's result: those of
/// result state x are states[offsets[x], offsets[x + 1]), sorted.
struct SubsetMembers {
  std::vector<std::uint64_t> offsets;
  std::vector<StateId> states;
};

/// The subset construction with the events e where silent[e] != 0 treated as epsilon
/// moves: subsets are closed under silent transitions, and the result's alphabet is the
/// input's non-silent events in their original order, attributes kept. The result
/// recognises the natural projections of the closed and marked languages onto the
/// non-silent events. `silent` has one entry per event of the input alphabet. When
/// `members` is given it receives the subsets, for a caller that decides per subset.
Automaton subset_construction(const Automaton& automaton, const std::vector<std::uint8_t>& silent,
                              std::size_t max_states = 0, SubsetMembers* members = nullptr);

}  // namespace des
