#pragma once
// Minimization of deterministic automata with partial transition functions, keeping both
// the closed and the marked language: Valmari & Lehtinen, "Efficient minimization of DFAs
// with partial transition functions" (STACS 2008), O(m log n) for m transitions, n states.

#include "des/core/automaton.h"

namespace des {

/// The minimal deterministic automaton with the same closed and marked languages as `a`,
/// without a sink state. Unreachable states are dropped; reachable blocking states are
/// kept (they carry the closed language) and merged when equivalent. States are anonymous
/// and numbered breadth-first from the initial state, following events in id order, so
/// two automata with equal languages over the same alphabet minimize to identical arrays.
/// The alphabet is a's. No initial state gives an automaton with no states. Throws
/// ModelError when `a` is nondeterministic, ResourceLimit beyond 2^32 - 1 transitions.
Automaton minimize(const Automaton& a);

}  // namespace des
