#pragma once
// Controllability of a supervisor's language with respect to a plant (Ramadge & Wonham
// 1987): no string of the supervisor followed by an uncontrollable event the plant can
// execute leaves the supervisor's language. Breadth-first over plant x supervisor, so
// the witness is a shortest such string; O(m_product * k * log d).

#include <vector>

#include "des/core/automaton.h"
#include "des/core/verdict.h"

namespace des {

struct ControllabilityOptions {
  std::size_t max_states = 0;          // 0: unbounded; else throws ResourceLimit
  const Alphabet* alphabet = nullptr;  // overrides the union alphabet's controllability
};

/// Whether L(supervisor) is controllable with respect to L(composed plants). The
/// supervisor self-loops plant events missing from its alphabet. Deterministic inputs
/// only (ModelError otherwise). The witness ends with the uncontrollable event.
Verdict is_controllable(const std::vector<const Automaton*>& plants, const Automaton& supervisor,
                        const ControllabilityOptions& options = {});

}  // namespace des
