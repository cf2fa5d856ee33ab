#pragma once
// Synchronous (parallel) product of any number of automata over the union of their
// alphabets (Cassandras & Lafortune 2.3.2): shared events move every component that
// has them, private events move their owner alone. Built on the fly over reachable
// tuples only: O(m_product * k * log d) for k components of out-degree d.

#include <cstddef>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "des/automaton.h"

namespace des {

/// Whether results carry state names made of their components' names, "(idle,0)".
/// `automatic` names results of at most 100000 states: beyond that names cost more
/// than the automaton.
enum class StateNaming { automatic, always, never };

/// The union of the components' alphabets, matched by name. An event's controllability
/// is the one any component declares; declarations that contradict each other throw
/// ModelError naming the event and both components. An event is unobservable when any
/// component says so.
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

/// The accessible part of the synchronous product. Nondeterministic components give a
/// nondeterministic product. A component with no initial state gives an empty product.
Automaton synchronous_product(const std::vector<const Automaton*>& components,
                              const ProductOptions& options = {});
Automaton synchronous_product(const Automaton& a, const Automaton& b,
                              const ProductOptions& options = {});

struct ProductSize {
  std::uint64_t states = 0;
  std::uint64_t transitions = 0;
};

/// Reachable states and transitions of the product without keeping it: when the
/// components' alphabets are pairwise disjoint the product is the Cartesian product of
/// their accessible parts, counted in closed form in O(sum of sizes); otherwise the
/// product is explored (O(m_product) time and memory).
ProductSize product_size(const std::vector<const Automaton*>& components,
                         std::size_t max_states = 0);

}  // namespace des
