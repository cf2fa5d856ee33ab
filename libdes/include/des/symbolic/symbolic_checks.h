#pragma once
// The controllability and nonconflict checks of des/checks/controllability.h and
// des/checks/nonblocking.h on BDDs, for products beyond memory: reachability by event-
// partitioned images, then a breadth-first search kept as BDD layers for a shortest
// witness, decoded to the components' state names. Cost follows the BDD sizes.

#include <cstddef>
#include <vector>

#include "des/checks/controllability.h"
#include "des/core/automaton.h"
#include "des/core/verdict.h"
#include "des/symbolic/symbolic_options.h"

namespace des {

/// As is_controllable (same verdict, a witness of the same, shortest length, the same
/// refusals); ControllabilityOptions::max_states does not apply.
Verdict symbolic_is_controllable(const std::vector<const Automaton*>& plants,
                                 const Automaton& supervisor,
                                 const ControllabilityOptions& options = {},
                                 const SymbolicOptions& engine = {});

/// As is_nonconflicting, for deterministic components (ModelError otherwise): whether
/// their product is nonblocking, with a shortest string into a blocking state. When
/// `peak_nodes` is given, it receives the most BDD nodes in use during the check.
Verdict symbolic_is_nonconflicting(const std::vector<const Automaton*>& components,
                                   const SymbolicOptions& engine = {},
                                   std::size_t* peak_nodes = nullptr);

}  // namespace des
