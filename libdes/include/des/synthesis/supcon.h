#pragma once
// Supremal controllable (and nonblocking) sublanguage of a specification with respect to
// a plant, Wonham & Ramadge 1987. Explores plant x spec on the fly (the plant alone is
// never built), then removes bad and blocking states to a fixpoint: each round is one
// backward sweep over uncontrollable edges and one coaccessibility sweep, O(n + m);
// at most n rounds, so O(n * m) in the worst case and a few rounds in practice.

#include <cstddef>
#include <string>
#include <vector>

#include "des/core/automaton.h"
#include "des/core/composition.h"

namespace des {

struct SupconOptions {
  bool prefix_closed = false;  // supremal controllable sublanguage, no nonblocking
  std::size_t max_states = 0;  // 0: unbounded; else throws ResourceLimit
  StateNaming naming = StateNaming::automatic;
  /// When set, the alphabet (with controllability) to use instead of the union of the
  /// inputs' alphabets; it must contain every input event.
  const Alphabet* alphabet = nullptr;
  std::vector<ForbiddenStates> forbidden;
};

struct SupconStats {
  std::size_t product_states = 0;       // reachable plant x spec states explored
  std::size_t product_transitions = 0;  // their transitions
  std::size_t bad_states = 0;           // uncontrollable event blocked or forbidden
  std::size_t rounds = 0;               // fixpoint rounds
};

struct SupconResult {
  Automaton supervisor;  // trim part of plant x spec that survives; no states if none
  SupconStats stats;
};

/// The maximally permissive supervisor of the composed `plants` under the composed
/// `specs` (spec components self-loop plant events they do not have, and the plant
/// self-loops spec-private events). Throws ModelError when an input is
/// nondeterministic or declarations of an event's controllability contradict.
SupconResult supcon(const std::vector<const Automaton*>& plants,
                    const std::vector<const Automaton*>& specs,
                    const SupconOptions& options = {});
Automaton supcon(const Automaton& plant, const Automaton& spec,
                 const SupconOptions& options = {});

}  // namespace des
