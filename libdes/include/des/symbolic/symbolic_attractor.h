#pragma once
// Attractor ranks (des/synthesis/attractor.h: controllable events urgent, waiting counts the worst
// uncontrollable successor) of a closed loop given as components, on BDDs: the nested
// layers R_0 = marked ⊆ R_1 ⊆ ..., each one preimage per event of the last layer added.
// O(layers * events) BDD operations; a query is O(bits * log layers).

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "des/core/automaton.h"
#include "des/symbolic/decision_diagram.h"
#include "des/symbolic/symbolic_options.h"
#include "des/symbolic/symbolic_supervisor.h"
#include "des/synthesis/attractor.h"

namespace des {

/// Attractor ranks of a closed loop given as components, as nested BDD layers.
struct SymbolicRanks {
  DecisionDiagram diagram;            // over the components' local states
  std::vector<std::uint32_t> layers;  // layers[k]: root of the set of states of rank <= k
  /// Rank of the composed state with these local states (one per component); kNoRank
  /// when unranked (or not reachable). Binary search over the nested layers:
  /// O(bits * log layers).
  std::size_t rank(const StateId* local_states) const;
  /// Of the composed initial state; nullopt when it is unranked or there is none.
  std::optional<std::size_t> initial_rank;
  std::string reachable_states = "0";  // exact decimal counts, over the states reachable
  std::string ranked_states = "0";     // from the initial state
  std::size_t bdd_nodes_peak = 0;
};

/// The closed loop is the synchronous product of deterministic components (ModelError
/// otherwise, as symbolic_supcon), marked where every component is marked; an event's
/// controllability is the components' (union_alphabet). The layers hold reachable
/// states only.
SymbolicRanks symbolic_attractor(const std::vector<const Automaton*>& components,
                                 const SymbolicOptions& options = {});

/// The closed loop of a symbolic supervisor run over `components` (those it was
/// synthesised from, same order: plants then specs; ModelError when their number or
/// sizes differ): its states (supervisor.states), each controllable event only where its
/// guard holds, the uncontrollable ones wherever the components move.
SymbolicRanks symbolic_attractor(const std::vector<const Automaton*>& components,
                                 const SymbolicSupervisor& supervisor,
                                 const SymbolicOptions& options = {});

}  // namespace des
