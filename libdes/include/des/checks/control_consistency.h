#pragma once
// Output control consistency (Zhong & Wonham 1990, for natural projections as in Feng &
// Wonham 2008) and local control consistency (Schmidt & Breindl 2008) of the natural
// projection onto kept events. OCC: O(n + m) by search over (state, flag); LCC: O(k (n +
// m)) for k kept uncontrollable events, by backward search over the silent moves.

#include <cstdint>
#include <vector>

#include "des/checks/natural_observer.h"
#include "des/core/alphabet.h"
#include "des/core/automaton.h"

namespace des {

/// OCC: for every s sigma_1 ... sigma_k sigma in L(G) where s is empty or ends with a
/// kept event, the sigma_i are erased and sigma is kept and uncontrollable, every sigma_i
/// is uncontrollable. `controllable` has one flag per event of `a`; `a` may be
/// nondeterministic. The witness is the whole string, its projection with it.
ProjectionVerdict check_output_control_consistency(const Automaton& a,
                                                   const std::vector<std::uint8_t>& kept,
                                                   const std::vector<std::uint8_t>& controllable);

/// LCC: for every s in L(G) and kept uncontrollable sigma, if s u sigma in L(G) for some
/// u of erased events, then s v sigma in L(G) for some v of erased uncontrollable events.
/// (The definition's premise P(s) sigma in P(L(G)) follows from s u sigma in L(G).) `a`
/// deterministic (ModelError otherwise). The witness is s, the continuation u sigma.
ProjectionVerdict check_local_control_consistency(const Automaton& a,
                                                  const std::vector<std::uint8_t>& kept,
                                                  const std::vector<std::uint8_t>& controllable);

/// One flag per event of `alphabet`: whether it is controllable.
std::vector<std::uint8_t> controllable_event_mask(const Alphabet& alphabet);

}  // namespace des
