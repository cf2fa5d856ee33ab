#pragma once
// Control equivalence of two supervisors of one plant: L(G) ∩ L(S) = L(G) ∩ L(R) and
// Lm(G) ∩ Lm(S) = Lm(G) ∩ Lm(R) (Su & Wonham 2004, the property supervisor reduction
// keeps), decided by comparing the languages of G x S and G x R. O(n_GS * n_GR * |Sigma|).

#include <cstddef>
#include <vector>

#include "des/core/automaton.h"
#include "des/core/verdict.h"

namespace des {

/// Whether `reduced` controls the synchronous product of `plants` as `supervisor` does,
/// closed and marked behaviour both; each supervisor self-loops plant events missing
/// from its alphabet. Independent of how `reduced` was made: both closed-loop products
/// are built and their languages compared, so a failure comes with a shortest string
/// that one closed loop has and the other lacks. `max_states` (0: none) bounds each
/// product and the pairs compared; ResourceLimit beyond.
Verdict control_equivalent(const std::vector<const Automaton*>& plants,
                           const Automaton& supervisor, const Automaton& reduced,
                           std::size_t max_states = 0);

}  // namespace des
