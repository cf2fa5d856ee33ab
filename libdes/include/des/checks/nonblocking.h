#pragma once
// Nonblocking and nonconflicting checks (Wonham, Supervisory Control of DES, 3.4): every
// reachable state can reach a marked state; components are nonconflicting when their
// synchronous product is nonblocking. Breadth-first, so the witness is a shortest
// string into a blocking state; O(n + m) after the product is built.

#include <vector>

#include "des/core/automaton.h"
#include "des/core/verdict.h"

namespace des {

Verdict is_nonblocking(const Automaton& automaton);

Verdict is_nonconflicting(const std::vector<const Automaton*>& components,
                          std::size_t max_states = 0);

}  // namespace des
