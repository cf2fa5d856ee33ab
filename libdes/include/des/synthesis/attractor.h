#pragma once
// Attractor ranks toward the marked states of a closed loop whose controllable events are
// urgent: a controller acts before any uncontrollable event can occur, or chooses to wait
// for them. rank = 0 on marked states, else 1 + min(best controllable successor, worst
// uncontrollable successor); one backward worklist, O(states + transitions).

#include <cstddef>
#include <vector>

#include "des/core/automaton.h"

namespace des {

/// The rank of a state from which the marked states cannot be forced.
inline constexpr std::size_t kNoRank = static_cast<std::size_t>(-1);

/// Ranks of the states of a deterministic closed loop (ModelError otherwise): rank(s) = 0
/// when s is marked; otherwise 1 + min(C(s), U(s)), where C(s) is the least rank of s's
/// controllable successors and U(s) the greatest rank of its uncontrollable successors,
/// infinite when s has no uncontrollable transition or one of them leads to an unranked
/// state; kNoRank where that is infinite. Equivalently the least k with s in R_k, where
/// R_0 = marked and R_{k+1} adds the states with a controllable transition into R_k and
/// those with uncontrollable transitions, all into R_k. O(states + transitions).
std::vector<std::size_t> attractor_ranks(const Automaton& loop);

}  // namespace des
