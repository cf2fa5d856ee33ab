#pragma once
// Control data of a supervisor (TCT's condat): for each supervisor state, the
// controllable plant events that the supervisor disables there. O(n * |Sigma_c| log d).

#include <vector>

#include "des/automaton.h"

namespace des {

struct ControlData {
  /// disabled[s]: sorted ids (in the supervisor's alphabet) of the controllable events
  /// that are defined in the supervisor's alphabet, enabled by the plant at the
  /// plant state that s tracks, and not enabled by the supervisor at s.
  std::vector<std::vector<EventId>> disabled;
};

/// Control data of `supervisor` against `plant` (deterministic both). The supervisor's
/// alphabet must contain the plant's; each supervisor state is paired with the plant
/// state reached by the same string, found by a joint traversal from the initial states.
/// Throws ModelError when a supervisor string is not a plant string.
ControlData control_data(const Automaton& plant, const Automaton& supervisor);

}  // namespace des
