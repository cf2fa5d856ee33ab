// Synchronous product over reachable tuples (Cassandras & Lafortune 2.3.2), see
// des/operations/synchronous_product.h; the exploration itself is the product explorer's.

#include "des/operations/synchronous_product.h"

#include <unordered_set>

#include "des/operations/trim.h"
#include "operations/product_explorer.h"

namespace des {

Automaton synchronous_product(const std::vector<const Automaton*>& components,
                              const ProductOptions& options) {
  detail::ExplorerOptions explore;
  explore.max_states = options.max_states;
  detail::ProductExplorer explorer(components, components.size(), union_alphabet(components),
                                   explore);
  explorer.run();
  std::string name;
  for (const Automaton* c : components) name += (name.empty() ? "" : "||") + c->name();
  return explorer.take_automaton(std::move(name), nullptr, options.naming);
}

Automaton synchronous_product(const Automaton& a, const Automaton& b,
                              const ProductOptions& options) {
  return synchronous_product(std::vector<const Automaton*>{&a, &b}, options);
}

ProductSize product_size(const std::vector<const Automaton*>& components,
                         std::size_t max_states) {
  std::unordered_set<std::string> seen;
  bool disjoint = true;
  for (const Automaton* c : components)
    for (const Event& e : c->alphabet()) disjoint &= seen.insert(e.name).second;
  if (!disjoint) {
    detail::ExplorerOptions explore;
    explore.max_states = max_states;
    detail::ProductExplorer explorer(components, components.size(), union_alphabet(components),
                                     explore);
    explorer.run();
    return {explorer.num_states(), explorer.transitions().size()};
  }
  ProductSize size{1, 0};
  for (const Automaton* c : components) {
    const std::vector<std::uint8_t> reachable = accessible_states(*c);
    std::uint64_t states = 0, transitions = 0;
    for (StateId s = 0; s < c->num_states(); ++s)
      if (reachable[s]) ++states, transitions += c->transitions_from(s).size();
    // Each component moves alone: its transitions times the others' states.
    size.transitions = size.transitions * states + transitions * size.states;
    size.states *= states;
  }
  return size;
}

}  // namespace des
