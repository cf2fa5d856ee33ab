#pragma once
// The vocabulary of composed systems that every product, synthesis and check shares: how
// composed states are named, the union of the components' alphabets, the patterns of
// composed states to avoid, and the bounds and naming of an explored product.

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include "des/core/automaton.h"

namespace des {

/// Whether results carry state names made of their components' names, "(idle,0)".
/// `automatic` names results of at most 100000 states: beyond that names cost more
/// than the automaton.
enum class StateNaming { automatic, always, never };

/// The components as the pointers every product, synthesis and check takes.
std::vector<const Automaton*> pointers(const std::vector<Automaton>& automata);

/// The union of the components' alphabets, matched by name. An event's controllability
/// is the one any component declares; declarations that contradict each other throw
/// ModelError naming the event and both components. An event is unobservable when any
/// component says so. O(total events).
Alphabet union_alphabet(const std::vector<const Automaton*>& components);

/// Composed states to avoid, as (component index, local state) pairs: a tuple is one of
/// them when it matches every pair.
using ForbiddenStates = std::vector<std::pair<std::size_t, StateId>>;

/// The name of a composed state from its components' state labels: "(idle,0)".
std::string tuple_name(const std::vector<const Automaton*>& components, const StateId* local_states);

/// Throws ModelError when a pattern names a component beyond `plants` or a state that
/// component does not have.
void require_plant_patterns(const std::vector<ForbiddenStates>& patterns,
                            const std::vector<const Automaton*>& plants);

struct ProductOptions {
  std::size_t max_states = 0;  // 0: unbounded; else throws ResourceLimit beyond it
  StateNaming naming = StateNaming::automatic;
};

}  // namespace des
