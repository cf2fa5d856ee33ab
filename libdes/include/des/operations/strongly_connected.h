#pragma once
// Strongly connected components of an automaton's transition graph (Tarjan 1972, via
// Boost.Graph's strong_components over a compressed sparse row graph). O(n + m).

#include <cstddef>
#include <vector>

#include "des/core/automaton.h"

namespace des {

struct StronglyConnectedComponents {
  /// The component of each state, numbered 0..count-1 in reverse topological order of
  /// the condensation (a component's successors have smaller numbers).
  std::vector<std::size_t> component;
  std::size_t count = 0;
};

StronglyConnectedComponents strongly_connected_components(const Automaton& automaton);

}  // namespace des
