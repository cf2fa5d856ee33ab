#pragma once
// The P-supervisor of a supervised plant (Lin & Wonham 1988; Cassandras & Lafortune 2008,
// 3.7): the controller that runs on observations, i.e. the closed loop L(G || S) projected
// onto the observable events and determinised, with in each of its states the controllable
// events to disable there. O(2^(n_G n_S)) observer states in the worst case (the subset
// construction), O(k |Sigma| log d) per observer state of k closed-loop states.

#include <vector>

#include "des/checks/normality.h"
#include "des/core/automaton.h"

namespace des {

struct ObserverControl {
  /// The composed plant's events with the attributes in force (ObservationOptions'
  /// alphabet applied); the event ids of `disabled` and `ambiguous` are ids here.
  Alphabet events;
  /// The observer over the observable events: state x stands for the estimate, the set
  /// of closed-loop states (plant state, supervisor state) that the strings of L(G || S)
  /// with one projection reach, unobservable moves included. Initial state 0, no states
  /// when L(G || S) is empty; marked when the estimate holds a state marked by both.
  Automaton observer;
  /// disabled[x]: sorted ids of the controllable events that no closed-loop state of the
  /// estimate x enables while some has them enabled by the plant. The P-supervisor
  /// S_P(w) = Sigma_uc + {sigma in Sigma_c : some s in L(G || S), P(s) = w, s sigma in
  /// L(G || S)} disables exactly these after an observation w leading to x.
  std::vector<std::vector<EventId>> disabled;
  /// ambiguous[x]: sorted ids of the controllable events that some state of x enables
  /// and another has enabled by the plant but disabled by S. Each proves L(G || S) not
  /// observable: there the P-supervisor enables what S disables, so it is more permissive.
  std::vector<std::vector<EventId>> ambiguous;

  /// Whether no estimate is ambiguous: then the P-supervisor takes S's decisions, and
  /// L(S_P / G) = L(G || S) when L(G || S) is also controllable.
  bool exact() const;
};

/// The P-supervisor of `supervisor` on the synchronous product of `plants`. Observability
/// and controllability are the events' or options.alphabet's (closed_only has no effect).
/// options.max_states > 0 bounds both the closed-loop states and the observer states
/// (ResourceLimit beyond). Deterministic inputs only, every supervisor event a plant
/// event (ModelError otherwise).
ObserverControl observer_control(const std::vector<const Automaton*>& plants,
                                 const Automaton& supervisor, const ObservationOptions& options = {});

}  // namespace des
