#pragma once
// Synchronous (parallel) product of any number of automata over the union of their
// alphabets (Cassandras & Lafortune 2.3.2): shared events move every component that
// has them, private events move their owner alone. Built on the fly over reachable
// tuples only: O(m_product * k * log d) for k components of out-degree d.

#include <cstddef>
#include <cstdint>
#include <vector>

#include "des/core/automaton.h"
#include "des/core/composition.h"

namespace des {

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
