#pragma once
// Control data of a supervisor (TCT's condat): for each supervisor state, the
// controllable plant events that the supervisor disables there. O(n * |Sigma_c| log d).

#include <cstddef>
#include <vector>

#include "des/core/automaton.h"

namespace des {

struct ControlData {
  /// disabled[s]: sorted ids (in the supervisor's alphabet) of the controllable events
  /// that are defined in the supervisor's alphabet, enabled by the plant at the
  /// plant state that s tracks, and not enabled by the supervisor at s.
  std::vector<std::vector<EventId>> disabled;
};

/// Control data of `supervisor` against the synchronous product of `plants`
/// (deterministic all). Each supervisor state is paired with the plant states reached by
/// the same strings, found by a joint traversal from the initial states, so the plant is
/// never composed beyond what the supervisor visits; plant events missing from the
/// supervisor's alphabet are never disabled. Throws ModelError when a supervisor string
/// is not a plant string, and ResourceLimit when more than `max_states` (0: no bound)
/// pairs of supervisor and plant states are visited: a supervisor that is not derived
/// from the plant may pair each of its states with many plant states.
ControlData control_data(const std::vector<const Automaton*>& plants, const Automaton& supervisor,
                         std::size_t max_states = 0);

}  // namespace des
